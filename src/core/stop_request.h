// A request to stop long work early (SIGINT/SIGTERM under watch and view, cli/stop_signal.h):
// long GPU loops (reaction-diffusion steps, reference bands) and waits on a texture decoder look at
// it between bounded pieces of work and throw StopRequested, so the command ends within about a
// second instead of after the whole simulation.
#pragma once

#include <stdexcept>

namespace tf {

// Sets the flag; async-signal-safe (called from the signal handler).
void requestStop();
bool stopRequested();

// Thrown where work was abandoned because a stop was requested; main exits 0 on it, as watch and
// view promise for SIGINT/SIGTERM.
class StopRequested : public std::runtime_error {
 public:
  StopRequested() : std::runtime_error("stopped on request (SIGINT/SIGTERM)") {}
};

// Throws StopRequested when a stop was requested.
void throwIfStopRequested();

}  // namespace tf
