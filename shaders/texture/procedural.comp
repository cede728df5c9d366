#version 460
// Generates a procedural 1D/2D/3D texture on the device: one invocation per texel, written in
// the image format's encoding into a buffer that is then copied into the image.
#extension GL_GOOGLE_include_directive : require
#include "shared_types.h"
#include "procedural_patterns.glsl"
#include "texel_encoding.glsl"

layout(local_size_x = PROCEDURAL_GROUP_SIZE, local_size_y = PROCEDURAL_GROUP_SIZE, local_size_z = 1) in;

layout(push_constant) uniform Push { ProceduralPush pc; };
layout(std430, set = 0, binding = 0) writeonly buffer Texels { uint texels[]; };
layout(std430, set = 0, binding = 1) readonly buffer Stops { RampStopGpu stops[]; };

vec4 rampColor(float x) {
  uint n = pc.encoding.y;
  if (x <= stops[0].position.x) return stops[0].color;
  for (uint i = 1u; i < n; ++i) {
    float p0 = stops[i - 1u].position.x;
    float p1 = stops[i].position.x;
    if (x <= p1) {
      float t = p1 > p0 ? (x - p0) / (p1 - p0) : 1.0;
      return mix(stops[i - 1u].color, stops[i].color, t);
    }
  }
  return stops[n - 1u].color;
}

vec4 patternColor(uvec3 texel) {
  uvec3 size = pc.size.xyz;
  vec3 p = (vec3(texel) + 0.5) / vec3(size);
  uint pattern = pc.pattern.x;
  uint cells = pc.pattern.y;
  if (pattern == PATTERN_CHECKERBOARD) {
    // Integer cell index: exact at cell boundaries, no float rounding.
    uvec3 cell = (texel * cells) / size;
    uint parity = (cell.x + cell.y + cell.z) & 1u;
    return parity == 0u ? pc.color_a : pc.color_b;
  }
  if (pattern == PATTERN_GRID) {
    vec2 f = fract(p.xy * float(cells));
    vec2 d = min(f, 1.0 - f);
    bool line = min(d.x, d.y) < 0.5 * pc.params.x;
    return line ? pc.color_a : pc.color_b;
  }
  if (pattern == PATTERN_ZONE_PLATE) {
    // phase = k r^2 (r in texels from the centre); the local frequency k r / pi reaches
    // `frequency` * Nyquist (0.5 cycles per texel) at the edge, r = width / 2.
    vec2 r = vec2(texel.xy) + 0.5 - 0.5 * vec2(size.xy);
    float k = 3.14159265358979 * pc.params.y / float(size.x);
    float v = 0.5 + 0.5 * cos(k * dot(r, r));
    return mix(pc.color_b, pc.color_a, v);
  }
  if (pattern == PATTERN_NOISE) {
    float v = valueNoise(p, pc.size.w, cells, pc.pattern.z, pc.pattern.w);
    return mix(pc.color_b, pc.color_a, v);
  }
  return rampColor(p.x);
}

void main() {
  uvec3 size = pc.size.xyz;
  uvec3 texel = gl_GlobalInvocationID;
  if (any(greaterThanEqual(texel, size))) return;
  uvec4 words;
  uint count = encodeTexel(patternColor(texel), pc.encoding.x, words);
  uint index = (texel.z * size.y + texel.y) * size.x + texel.x;
  for (uint k = 0u; k < count; ++k) texels[index * count + k] = words[k];
}
