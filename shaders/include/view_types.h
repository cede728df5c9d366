// Constants and push constants of the viewer's compositor (shaders/view/compose.comp), shared
// by C++ (src/view/compositor.cpp) and GLSL.
#ifndef TEXFILTER_VIEW_TYPES_H
#define TEXFILTER_VIEW_TYPES_H

#ifdef __cplusplus
#include <cstdint>
namespace tf::gpu {
using uint = uint32_t;
#endif

#define COMPOSE_BINDING_CUSTOM 0
#define COMPOSE_BINDING_HARDWARE 1
#define COMPOSE_BINDING_OUT 2
#define COMPOSE_GROUP_SIZE 8

#define COMPOSE_SPLIT 0       // custom left of split_x, hardware right, a divider at split_x
#define COMPOSE_DIFFERENCE 1  // |custom - hardware| * gain per colour channel, opaque
#define COMPOSE_SINGLE 2      // the custom slot as it is (one mode, for its label)

// Text drawn over the composed image: a glyph atlas (coverage 0..1 per pixel of each printable
// ASCII character's cell) and up to COMPOSE_MAX_BOXES boxes of characters on a dark background.
#define COMPOSE_BINDING_GLYPHS 3
#define COMPOSE_BINDING_TEXT 4
#define COMPOSE_GLYPH_WIDTH 7
#define COMPOSE_GLYPH_HEIGHT 12
#define COMPOSE_GLYPH_FIRST 32  // ' '
#define COMPOSE_GLYPH_COUNT 95  // ' ' to '~'
#define COMPOSE_MAX_BOXES 4
#define COMPOSE_MAX_CHARS 2048
#define COMPOSE_TEXT_LABEL 0  // a mode name: white on the image darkened to a fifth
#define COMPOSE_TEXT_ERROR 1  // a failed reload: white on opaque dark red (linear 0.25, 0, 0)

// `rows` lines of `columns` characters (chars[first_char + row * columns + column]) with the top
// left of the first at (x, y), drawn only where clip_x0 <= x < clip_x1.
struct ComposeTextBox {
  int x;
  int y;
  int clip_x0;
  int clip_x1;
  uint columns;
  uint rows;
  uint first_char;
  uint style;
};

struct ComposeText {
  uint box_count;
  uint pad1;
  uint pad2;
  uint pad3;
  ComposeTextBox boxes[COMPOSE_MAX_BOXES];
  uint chars[COMPOSE_MAX_CHARS];
};

struct ComposePush {
  uint mode;
  uint split_x;
  float gain;
  uint pad0;
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
