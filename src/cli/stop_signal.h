// SIGINT/SIGTERM as a request to stop: the long-running commands (watch, view) finish their
// current step, check validation and exit 0 instead of dying in the middle of a frame.
#pragma once

namespace tf {

// Installs the handlers (without SA_RESTART, so a blocking poll() returns early).
void installStopSignalHandlers();
bool stopRequested();

}  // namespace tf
