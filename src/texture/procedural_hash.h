// "lowbias32", the integer hash the procedural shaders use (shaders/include/procedural_patterns.glsl),
// for their CPU twins.
#pragma once

#include <cstdint>

namespace tf {

inline uint32_t hashUint(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

}  // namespace tf
