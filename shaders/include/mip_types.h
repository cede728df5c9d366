// Constants and push constants of the mip chain shaders (shaders/texture/mip_downsample.comp and
// copy_floor.comp), shared by C++ (texture/mip_chain.cpp) and GLSL like shared_types.h.
#ifndef TEXFILTER_MIP_TYPES_H
#define TEXFILTER_MIP_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
namespace tf::gpu {
using ivec4 = glm::ivec4;
#endif

// The chain is built in a storage buffer, one dispatch per level, and copied into the image
// afterwards: on lavapipe uvec4 buffer loads and stores cost about a tenth of texelFetch and
// imageStore per texel. Rows are padded to whole uvec4s (4 RGBA8, 2 RGBA16/RGBA16F or 1 RGBA32F
// texels); each invocation writes one uvec4 of the destination row from the two (three for an
// odd width) uvec4s below it in each source row it reads.
#define SPEC_MIP_ENCODING 0  // TEXEL_* (shared_types.h)
#define SPEC_MIP_ODD_X 1     // the source width is odd (3-tap box along x)
#define SPEC_MIP_GROUP_X 2   // workgroup size
#define SPEC_MIP_GROUP_Y 3
#define MIP_BINDING_SRC 0
#define MIP_BINDING_DST 1
#define MIP_GROUP_1D 64  // 1D: 64 x 1
#define MIP_GROUP_2D 8   // 2D and 3D: 8 x 8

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
