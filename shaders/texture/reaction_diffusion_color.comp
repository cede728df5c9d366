#version 460
// Turns the final reaction-diffusion state into texels: colour = mix(color_b, color_a, u - v),
// written in the image format's encoding into the buffer that is copied into the texture (then
// mip-mapped and filtered like any texture). CPU twin: reactionDiffusionReference.
#extension GL_GOOGLE_include_directive : require
#include "reaction_diffusion_types.h"
#include "texel_encoding.glsl"

layout(local_size_x = RD_GROUP_SIZE, local_size_y = RD_GROUP_SIZE, local_size_z = 1) in;

layout(push_constant) uniform Push { ReactionDiffusionPush pc; };
layout(std430, set = 0, binding = 0) readonly buffer State { vec2 state[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Texels { uint texels[]; };

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(p, pc.size.xy))) return;
  uint index = p.y * pc.size.x + p.x;
  vec2 s = state[index];
  vec4 color = mix(pc.color_b, pc.color_a, clamp(s.x - s.y, 0.0, 1.0));
  uvec4 words;
  uint count = encodeTexel(color, pc.size.z, words);
  for (uint k = 0u; k < count; ++k) texels[index * count + k] = words[k];
}
