// How many vkAllocateMemory calls Buffer and Image (vk/resources.h, the only callers) made in this
// process so far. A device may allow as few as 4096 allocations at once
// (maxMemoryAllocationCount), so a scene's count must not grow with its object count; tests
// compare it across scenes.
#pragma once

#include <cstdint>

namespace tf {

uint64_t deviceMemoryAllocationCount();

}  // namespace tf
