// Constants and push constants of the mip chain shaders (shaders/texture/mip_downsample_*.comp),
// shared by C++ (texture/mip_chain.cpp) and GLSL like shared_types.h.
#ifndef TEXFILTER_MIP_TYPES_H
#define TEXFILTER_MIP_TYPES_H

#include "shared_types.h"

#ifdef __cplusplus
namespace tf::gpu {
#endif

// One dispatch per level. The shaders read and write every format through a UINT view and
// convert themselves, so the rounding is theirs, not the driver's; the texel encoding (TEXEL_*)
// is a spec constant.
#define SPEC_MIP_ENCODING 0
#define MIP_BINDING_SRC 0
#define MIP_BINDING_DST 1
#define MIP_GROUP_SIZE_1D 64
#define MIP_GROUP_SIZE_2D 8

struct MipPush {
  uvec4 src_size;  // xyz: extent of the level read
  uvec4 dst_size;  // xyz: extent of the level written
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
