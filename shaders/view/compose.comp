#version 460
// The viewer's comparison of a custom filter mode with its hardware twin: split screen (custom
// left, hardware right, a one-pixel divider) or the amplified absolute difference.
#extension GL_GOOGLE_include_directive : require
#include "view_types.h"

layout(local_size_x = COMPOSE_GROUP_SIZE, local_size_y = COMPOSE_GROUP_SIZE) in;

layout(set = 0, binding = COMPOSE_BINDING_CUSTOM, rgba32f) uniform readonly image2D custom_image;
layout(set = 0, binding = COMPOSE_BINDING_HARDWARE, rgba32f) uniform readonly image2D hardware_image;
layout(set = 0, binding = COMPOSE_BINDING_OUT, rgba32f) uniform writeonly image2D out_image;
layout(push_constant) uniform PushBlock { ComposePush params; };

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(out_image)))) return;
  vec4 custom = imageLoad(custom_image, p);
  vec4 hardware = imageLoad(hardware_image, p);
  vec4 result;
  if (params.mode == COMPOSE_SPLIT) {
    result = p.x < int(params.split_x) ? custom : hardware;
    if (p.x == int(params.split_x)) result = vec4(1.0, 0.8, 0.0, 1.0);
  } else {
    result = vec4(abs(custom.rgb - hardware.rgb) * params.gain, 1.0);
  }
  imageStore(out_image, p, result);
}
