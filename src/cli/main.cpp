#include "cli/commands.hpp"

int main(int argc, char** argv) { return hlpm::cli::main(argc, argv); }
