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
