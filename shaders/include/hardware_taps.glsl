// Hardware taps for the hwtap-* modes: a probe is one trilinear lookup (textureLod) of the
// sampler src/render/sampler_factory.cpp sets up for them (linear, linear between levels, every
// level, no bias), at a level our formulas chose. The texel-fetch modes build the same probe from
// eight texelFetch; these let the sampler filter. CPU twins: src/filters/hardware_tap_filters.cpp.
#ifndef TEXFILTER_HARDWARE_TAPS_GLSL
#define TEXFILTER_HARDWARE_TAPS_GLSL

#include "footprint.glsl"

// One hardware trilinear probe at level lambda (already through clampLod).
vec4 hardwareTap(vec3 coord, float lambda) {
  if (TEXTURE_DIM == 1) return textureLod(texture_1d, coord.x, lambda);
  if (TEXTURE_DIM == 3) return textureLod(texture_3d, coord, lambda);
  return textureLod(texture_2d, coord.xy, lambda);
}

// probesAlongAxis with hardware probes: the mean of n probes at offsets probeOffsetAlongAxis(k, n) * axis.
vec4 hardwareTapsAlongAxis(vec3 coord, vec2 axis, int n, float lambda) {
  vec4 sum = vec4(0.0);
  for (int k = 0; k < n; ++k) sum += hardwareTap(coord + vec3(axis * probeOffsetAlongAxis(k, n), 0.0), lambda);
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
  float q = half_len / safeDivisor(spacing);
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
