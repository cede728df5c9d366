// The stop flag: a sig_atomic_t the signal handler sets.
#include "core/stop_request.h"

#include <csignal>

namespace tf {

namespace {
volatile std::sig_atomic_t g_stop = 0;
}  // namespace

void requestStop() { g_stop = 1; }

bool stopRequested() { return g_stop != 0; }

void throwIfStopRequested() {
  if (g_stop != 0) throw StopRequested();
}

}  // namespace tf
