// A flag set from the signal handler.
#include "cli/stop_signal.h"

#include <csignal>

namespace tf {

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onStopSignal(int) { g_stop = 1; }
}  // namespace

void installStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stopRequested() { return g_stop != 0; }

}  // namespace tf
