// Constants and push constants of the Gray-Scott reaction-diffusion shaders
// (shaders/texture/reaction_diffusion_step.comp and reaction_diffusion_color.comp), shared by C++
// (texture/reaction_diffusion.cpp, which also holds the CPU twin) and GLSL like shared_types.h.
#ifndef TEXFILTER_REACTION_DIFFUSION_TYPES_H
#define TEXFILTER_REACTION_DIFFUSION_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
namespace tf::gpu {
#endif

#define RD_GROUP_SIZE 8
// The 3x3 Laplacian of Karl Sims' Gray-Scott tutorial: centre -1, edges 0.2, corners 0.05.
// Explicit Euler with it is stable for time_step * diffusion <= 1.25 (its most negative
// eigenvalue is -1.6); the scene parser allows both up to 1.
#define RD_EDGE_WEIGHT 0.2
#define RD_CORNER_WEIGHT 0.05

// The state is one vec2 (u, v) per texel, x fastest, in two storage buffers used in turn.
struct ReactionDiffusionPush {
  uvec4 size;    // x, y: texels; z: texel encoding (TEXEL_*) of the colour pass
  vec4 rates;    // x: diffusion of u, y: diffusion of v, z: feed, w: kill
  vec4 step;     // x: time step
  vec4 color_a;  // linear colour where u - v is 1 (the unreacted substrate)
  vec4 color_b;  // linear colour where u - v is 0
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
