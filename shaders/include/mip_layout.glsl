// What mip_downsample.comp and copy_floor.comp share: the two buffer bindings, the push
// constants, the packing of texels into uvec4s, and which destination uvec4 an invocation writes.
#ifndef TEXFILTER_MIP_LAYOUT_GLSL
#define TEXFILTER_MIP_LAYOUT_GLSL

// 64 x 1 workgroups (a row segment of 64 uvec4s; y and z come from the dispatch): on lavapipe
// they stream through memory better than 8 x 8 ones.
layout(local_size_x = MIP_GROUP_SIZE, local_size_y = 1, local_size_z = 1) in;

layout(constant_id = SPEC_MIP_ENCODING) const uint kEncoding = TEXEL_RGBA8_UNORM;
// Taps per axis: 1 (the source is one texel long), 2 (even length) or 3 (odd length).
layout(constant_id = SPEC_MIP_TAPS_X) const uint kTapsX = 2u;
layout(constant_id = SPEC_MIP_TAPS_Y) const uint kTapsY = 2u;
layout(constant_id = SPEC_MIP_TAPS_Z) const uint kTapsZ = 1u;
// Rows of one uvec4 (a level at most 4, 2 or 1 texels wide): the invocations of a workgroup run
// down the rows instead of along them, so a tall narrow level is not one workgroup per row.
layout(constant_id = SPEC_MIP_COLUMN) const bool kColumn = false;
// Texels per uvec4: 4 (8-bit), 2 (16-bit, half) or 1 (float).
const uint kTexelsPerVec = kEncoding == TEXEL_RGBA32F ? 1u
                           : (kEncoding == TEXEL_RGBA16F || kEncoding == TEXEL_RGBA16_UNORM) ? 2u : 4u;

layout(push_constant) uniform Push { MipPush pc; };
// The source level through a uniform texel buffer (R32G32B32A32_UINT): lavapipe fetches it with
// vector gathers, where a storage buffer load is a loop over the lanes (about twice as slow).
layout(set = 0, binding = MIP_BINDING_SRC) uniform utextureBuffer src;
layout(std430, set = 0, binding = MIP_BINDING_DST) writeonly buffer Dst { uvec4 dst[]; };

// The destination uvec4 (column `chunk` of row `y` of slice `z`) this invocation writes; false
// for invocations past the level.
bool mipInvocation(out uint chunk, out uint y, out uint z) {
  chunk = kColumn ? 0u : gl_GlobalInvocationID.x;
  y = (kColumn ? gl_GlobalInvocationID.x : gl_GlobalInvocationID.y) + pc.band.x;
  z = gl_GlobalInvocationID.z + pc.band.y;
  return chunk < uint(pc.addressing.y) && y < pc.dst_size.y && z < pc.dst_size.z;
}

// uvec4 `v` of source row `y` of slice `z`. Only the padding outputs of a row's last uvec4 read
// past the row's end (the next row, or zeros past the view), and nothing reads them.
uvec4 srcVec(uint z, uint y, int v) {
  return texelFetch(src, pc.addressing.z + int(z * pc.src_size.y + y) * pc.addressing.x + v);
}

int dstIndex(uint z, uint y, uint chunk) {
  return pc.addressing.w + int(z * pc.dst_size.y + y) * pc.addressing.y + int(chunk);
}

#endif
