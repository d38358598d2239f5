#include "cli/stop_signal.hpp"

#include <csignal>

#include "cli/commands.hpp"

namespace hlpm::cli {

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_stop.store(true);
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

const std::atomic<bool>& stop_requested() { return g_stop; }

int stop_exit_code() { return g_signal == SIGTERM ? kExitTerminated : kExitInterrupted; }

}  // namespace hlpm::cli
