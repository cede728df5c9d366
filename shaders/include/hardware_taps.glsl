// Hardware taps for the hwtap-* modes: a probe is one trilinear lookup (textureLod) of the
// sampler src/render/sampler_factory.cpp sets up for them (linear, linear between levels, every
// level, no bias), at a level our formulas chose. The texel-fetch modes build the same probe from
// eight texelFetch; these let the sampler filter. CPU twins: src/filters/hardware_tap_filters.cpp.
#ifndef TEXFILTER_HARDWARE_TAPS_GLSL
#define TEXFILTER_HARDWARE_TAPS_GLSL

#include "footprint.glsl"

// The length of an isotropic gradient (in texels of level 0) whose level of detail on lavapipe is
// lambda: lavapipe's level is 0.5 * log2~(rho^2), log2~ piecewise linear (exponent + mantissa - 1;
// README), so rho^2 = 2^e (1 + f) for 2 lambda = e + f. A driver with an exact log2 takes a level
// at most 0.043 above lambda from it (log2(1 + f) >= f), inside the Vulkan bound.
float gradientForLevel(float lambda) {
  float t = 2.0 * lambda;
  float e = floor(t);
  return sqrt(exp2(e) * (1.0 + t - e));
}

// One hardware trilinear probe at level lambda (already through clampLod). With the per-quad
// screen derivatives lambda is the same across the 2x2 quad, and it goes to the sampler as an
// isotropic gradient (textureGrad): lavapipe then takes one level per quad, where textureLod's
// per-pixel level makes it filter each pixel's level apart (4x slower on extreme_minification,
// README). With exact per-pixel derivatives the level differs within a quad: textureLod.
vec4 hardwareTap(vec3 coord, float lambda) {
  if (DERIVATIVES == DERIVATIVES_ANALYTIC && !AFFINE) {
    if (TEXTURE_DIM == 1) return textureLod(texture_1d, coord.x, lambda);
    if (TEXTURE_DIM == 3) return textureLod(texture_3d, coord, lambda);
    return textureLod(texture_2d, coord.xy, lambda);
  }
  vec3 g = gradientForLevel(lambda) / vec3(levelSize(0));
  if (TEXTURE_DIM == 1) return textureGrad(texture_1d, coord.x, g.x, 0.0);
  if (TEXTURE_DIM == 3) return textureGrad(texture_3d, coord, vec3(g.x, 0.0, 0.0), vec3(0.0, g.y, 0.0));
  return textureGrad(texture_2d, coord.xy, vec2(g.x, 0.0), vec2(0.0, g.y));
}

// probesAlongAxis with hardware probes: the mean of n probes at offsets ((k + 0.5)/n - 0.5) * axis.
vec4 hardwareTapsAlongAxis(vec3 coord, vec2 axis, int n, float lambda) {
  vec4 sum = vec4(0.0);
  for (int k = 0; k < n; ++k) {
    float t = (float(k) + 0.5) / float(n) - 0.5;
    sum += hardwareTap(coord + vec3(axis * t, 0.0), lambda);
  }
  return sum / float(n);
}

// Weighted probes that stand for a box from -(half_len + spacing/2) to +(half_len + spacing/2)
// texels (of level 0) along `dir` (normalized units per texel of level 0) around coord, each
// probe one `spacing` wide: lattice probes at d = k * spacing for |k| <= K = floor(half_len /
// spacing), weight w(d); the box's leftover at each end, phi * spacing long (phi = half_len /
// spacing - K), one more probe at its middle, d = +-(K + (1 + phi) / 2) * spacing, with weight
// psi(phi) * w(d), psi = max(0, phi - HWTAP_END_PROBE_START) / (1 - HWTAP_END_PROBE_START).
// Every position and weight is continuous in half_len: an end probe enters with weight 0 and
// becomes the next lattice point when phi reaches 1, so the count changes without a seam. A
// segment of length below HWTAP_END_PROBE_START * spacing is one probe. w(d) = exp(-falloff d^2),
// 1 for a box. K is capped at max_k.
vec4 hardwareTapsOnSegment(vec3 coord, vec2 dir, float half_len, float spacing, float falloff, float lambda,
                           int max_k) {
  float q = half_len / max(spacing, 1e-30);
  int k_max = int(min(floor(q), float(max_k)));
  float phi = clamp(q - float(k_max), 0.0, 1.0);
  float psi = max(phi - HWTAP_END_PROBE_START, 0.0) / (1.0 - HWTAP_END_PROBE_START);
  vec4 sum = vec4(0.0);
  float weights = 0.0;
  for (int k = -k_max; k <= k_max; ++k) {
    float d = float(k) * spacing;
    float w = exp(-falloff * d * d);
    sum += w * hardwareTap(coord + vec3(dir * d, 0.0), lambda);
    weights += w;
  }
  if (psi > 0.0) {
    float d = (float(k_max) + 0.5 * (1.0 + phi)) * spacing;
    float w = psi * exp(-falloff * d * d);
    sum += w * (hardwareTap(coord + vec3(dir * d, 0.0), lambda) + hardwareTap(coord - vec3(dir * d, 0.0), lambda));
    weights += 2.0 * w;
  }
  return sum / weights;
}

#endif
