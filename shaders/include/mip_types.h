// Constants and push constants of the mip chain shaders (shaders/texture/mip_downsample.comp and
// copy_floor.comp), shared by C++ (texture/mip_chain.cpp) and GLSL like shared_types.h.
#ifndef TEXFILTER_MIP_TYPES_H
#define TEXFILTER_MIP_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
namespace tf::gpu {
using ivec4 = glm::ivec4;
#endif

// The chain is built in a buffer, one dispatch per level, and copied into the image afterwards:
// on lavapipe a uvec4 fetched from a uniform texel buffer and stored to a storage buffer moves
// 4 RGBA8 texels for about what texelFetch and imageStore on an image view cost for one. Rows are
// padded to whole uvec4s (4 RGBA8, 2 RGBA16/RGBA16F or 1 RGBA32F texels); each invocation writes
// one uvec4 of the destination row from the one, two or three uvec4s above it in each source row
// it reads. Every tap count is a specialization constant, so a level's filter compiles to
// straight-line code.
#define SPEC_MIP_ENCODING 0  // TEXEL_* (shared_types.h)
#define SPEC_MIP_TAPS_X 1    // taps along x: 1 (source width 1), 2 (even width), 3 (odd width)
#define SPEC_MIP_TAPS_Y 2    // ... along y
#define SPEC_MIP_TAPS_Z 3    // ... along z
#define SPEC_MIP_COLUMN 4    // the destination rows are one uvec4 long: invocations run along y
#define MIP_BINDING_SRC 0
#define MIP_BINDING_DST 1
#define MIP_GROUP_SIZE 64  // workgroups of 64 x 1 x 1 invocations

struct MipPush {
  uvec4 src_size;  // xyz: extent of the level read, in texels
  uvec4 dst_size;  // xyz: extent of the level written
  ivec4 addressing;  // x, y: row pitch of the source and destination levels in uvec4s; z, w: index
                     // of the level's first uvec4 in the source and destination bindings (negative
                     // when a band's binding starts after it)
  uvec4 band;      // x, y: first destination row and slice of this dispatch
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
