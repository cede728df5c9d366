// SIGINT/SIGTERM as a request to stop: the long-running commands (watch, view) finish their
// current step (long GPU work and decoder waits look at the flag between bounded pieces,
// core/stop_request.h), check validation and exit 0 instead of dying in the middle of a frame.
#pragma once

#include "core/stop_request.h"

namespace tf {

// Installs the handlers (without SA_RESTART, so a blocking poll() returns early).
void installStopSignalHandlers();

}  // namespace tf
