// sRGB transfer functions (IEC 61966-2-1) on the CPU, the same formulas as shaders/include/color.glsl.
#pragma once

#include <algorithm>
#include <cmath>

namespace tf {

template <class T>
T srgbToLinear(T c) {
  c = std::clamp(c, T(0), T(1));
  return c <= T(0.04045) ? c / T(12.92) : std::pow((c + T(0.055)) / T(1.055), T(2.4));
}

template <class T>
T linearToSrgb(T c) {
  c = std::clamp(c, T(0), T(1));
  return c <= T(0.0031308) ? c * T(12.92) : T(1.055) * std::pow(c, T(1) / T(2.4)) - T(0.055);
}

}  // namespace tf
