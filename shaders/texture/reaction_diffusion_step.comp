#version 460
// One explicit Euler step of the Gray-Scott reaction-diffusion system on a torus (the texture
// tiles with repeat wrapping):
//   u' = u + dt (Du lap(u) - u v^2 + F (1 - u))
//   v' = v + dt (Dv lap(v) + u v^2 - (F + k) v)
// clamped to [0, 1]. The CPU twin is reactionDiffusionStep in src/texture/reaction_diffusion.cpp
// (same operations in the same order, in float).
#extension GL_GOOGLE_include_directive : require
#include "reaction_diffusion_types.h"

layout(local_size_x = RD_GROUP_SIZE, local_size_y = RD_GROUP_SIZE, local_size_z = 1) in;

layout(push_constant) uniform Push { ReactionDiffusionPush pc; };
layout(std430, set = 0, binding = 0) readonly buffer Src { vec2 src[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Dst { vec2 dst[]; };

vec2 at(ivec2 p) {
  ivec2 size = ivec2(pc.size.xy);
  p = (p + size) % size;  // p >= -1, so p + size >= 0
  return src[p.y * size.x + p.x];
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(uvec2(p), pc.size.xy))) return;
  vec2 c = at(p);
  vec2 edges = at(p + ivec2(1, 0)) + at(p + ivec2(-1, 0)) + at(p + ivec2(0, 1)) + at(p + ivec2(0, -1));
  vec2 corners = at(p + ivec2(1, 1)) + at(p + ivec2(-1, 1)) + at(p + ivec2(1, -1)) + at(p + ivec2(-1, -1));
  vec2 lap = float(RD_EDGE_WEIGHT) * edges + float(RD_CORNER_WEIGHT) * corners - c;
  float u = c.x;
  float v = c.y;
  float uvv = u * v * v;
  float du = pc.rates.x * lap.x - uvv + pc.rates.z * (1.0 - u);
  float dv = pc.rates.y * lap.y + uvv - (pc.rates.z + pc.rates.w) * v;
  dst[p.y * int(pc.size.x) + p.x] = clamp(c + pc.step.x * vec2(du, dv), 0.0, 1.0);
}
