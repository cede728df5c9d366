#version 460
// The viewer's comparison of a custom filter mode with its hardware twin: split screen (custom
// left, hardware right, a one-pixel divider), the amplified absolute difference, or one mode as it
// is; then the text boxes (mode names, a failed reload's error) drawn over it from a glyph atlas.
#extension GL_GOOGLE_include_directive : require
#include "view_types.h"

layout(local_size_x = COMPOSE_GROUP_SIZE, local_size_y = COMPOSE_GROUP_SIZE) in;

layout(set = 0, binding = COMPOSE_BINDING_CUSTOM, rgba32f) uniform readonly image2D custom_image;
layout(set = 0, binding = COMPOSE_BINDING_HARDWARE, rgba32f) uniform readonly image2D hardware_image;
layout(set = 0, binding = COMPOSE_BINDING_OUT, rgba32f) uniform writeonly image2D out_image;
layout(set = 0, binding = COMPOSE_BINDING_GLYPHS, std430) readonly buffer GlyphBlock { float coverage[]; };
layout(set = 0, binding = COMPOSE_BINDING_TEXT, std430) readonly buffer TextBlock { ComposeText text; };
layout(push_constant) uniform PushBlock { ComposePush params; };

const int kPadX = 2, kPadY = 1;  // the box reaches this far around its characters

vec3 drawText(ivec2 p, vec3 colour) {
  for (uint b = 0; b < min(text.box_count, uint(COMPOSE_MAX_BOXES)); ++b) {
    ComposeTextBox box = text.boxes[b];
    ivec2 size = ivec2(box.columns * COMPOSE_GLYPH_WIDTH, box.rows * COMPOSE_GLYPH_HEIGHT);
    ivec2 local = p - ivec2(box.x, box.y);
    if (p.x < box.clip_x0 || p.x >= box.clip_x1) continue;
    if (any(lessThan(local, ivec2(-kPadX, -kPadY))) || any(greaterThanEqual(local, size + ivec2(kPadX, kPadY))))
      continue;
    bool error = box.style == COMPOSE_TEXT_ERROR;
    colour = error ? vec3(0.25, 0.0, 0.0) : colour * 0.2;
    if (any(lessThan(local, ivec2(0))) || any(greaterThanEqual(local, size))) continue;
    ivec2 cell = local / ivec2(COMPOSE_GLYPH_WIDTH, COMPOSE_GLYPH_HEIGHT);
    ivec2 in_cell = local - cell * ivec2(COMPOSE_GLYPH_WIDTH, COMPOSE_GLYPH_HEIGHT);
    uint index = box.first_char + uint(cell.y) * box.columns + uint(cell.x);
    if (index >= COMPOSE_MAX_CHARS) continue;
    uint c = text.chars[index];
    if (c < COMPOSE_GLYPH_FIRST || c >= COMPOSE_GLYPH_FIRST + COMPOSE_GLYPH_COUNT) c = uint(63);  // '?'
    float ink = coverage[((c - COMPOSE_GLYPH_FIRST) * COMPOSE_GLYPH_HEIGHT + uint(in_cell.y)) * COMPOSE_GLYPH_WIDTH +
                         uint(in_cell.x)];
    colour = mix(colour, vec3(1.0), ink);
  }
  return colour;
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(out_image)))) return;
  vec4 custom = imageLoad(custom_image, p);
  vec4 hardware = imageLoad(hardware_image, p);
  vec4 result;
  if (params.mode == COMPOSE_SPLIT) {
    result = p.x < int(params.split_x) ? custom : hardware;
    if (p.x == int(params.split_x)) result = vec4(1.0, 0.8, 0.0, 1.0);
  } else if (params.mode == COMPOSE_DIFFERENCE) {
    result = vec4(abs(custom.rgb - hardware.rgb) * params.gain, 1.0);
  } else {
    result = custom;
  }
  imageStore(out_image, p, vec4(drawText(p, result.rgb), result.a));
}
