// What mip_downsample.comp and copy_floor.comp share: the two buffer bindings, the push
// constants, the packing of texels into uvec4s, and which destination uvec4 an invocation writes.
#ifndef TEXFILTER_MIP_LAYOUT_GLSL
#define TEXFILTER_MIP_LAYOUT_GLSL

layout(local_size_x_id = SPEC_MIP_GROUP_X, local_size_y_id = SPEC_MIP_GROUP_Y, local_size_z = 1) in;

layout(constant_id = SPEC_MIP_ENCODING) const uint kEncoding = TEXEL_RGBA8_UNORM;
layout(constant_id = SPEC_MIP_ODD_X) const bool kOddX = false;
// Texels per uvec4: 4 (8-bit), 2 (16-bit, half) or 1 (float).
const uint kTexelsPerVec = kEncoding == TEXEL_RGBA32F ? 1u
                           : (kEncoding == TEXEL_RGBA16F || kEncoding == TEXEL_RGBA16_UNORM) ? 2u : 4u;

layout(push_constant) uniform Push { MipPush pc; };
layout(std430, set = 0, binding = MIP_BINDING_SRC) readonly buffer Src { uvec4 src[]; };
layout(std430, set = 0, binding = MIP_BINDING_DST) writeonly buffer Dst { uvec4 dst[]; };

// The destination uvec4 (column `chunk` of row `y` of slice `z`) this invocation writes; false
// for invocations past the level.
bool mipInvocation(out uint chunk, out uint y, out uint z) {
  chunk = gl_GlobalInvocationID.x;
  y = gl_GlobalInvocationID.y + pc.band.x;
  z = gl_GlobalInvocationID.z + pc.band.y;
  return chunk < uint(pc.addressing.y) && y < pc.dst_size.y && z < pc.dst_size.z;
}

// Index of uvec4 `v` of source row `y` of slice `z`; v is clamped to the row, so the padding
// outputs of the last uvec4 read only the row they belong to.
int srcIndex(uint z, uint y, int v) {
  return pc.addressing.z + int(z * pc.src_size.y + y) * pc.addressing.x + min(v, pc.addressing.x - 1);
}

int dstIndex(uint z, uint y, uint chunk) {
  return pc.addressing.w + int(z * pc.dst_size.y + y) * pc.addressing.y + int(chunk);
}

#endif
