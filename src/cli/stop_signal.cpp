// The handlers that set core/stop_request.h's flag.
#include "cli/stop_signal.h"

#include <csignal>

namespace tf {

namespace {
void onStopSignal(int) { requestStop(); }
}  // namespace

void installStopSignalHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace tf
