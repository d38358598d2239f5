#pragma once
#include <atomic>

namespace hlpm::cli {

// SIGINT and SIGTERM ask a long command (run, study) to stop after its current step; it then
// closes its outputs and exits 130 or 143.
void install_stop_handlers();
const std::atomic<bool>& stop_requested();
// The exit code for the signal that asked the stop.
int stop_exit_code();

}  // namespace hlpm::cli
