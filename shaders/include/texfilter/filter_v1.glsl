// texfilter's filter-author interface, version 1 (docs/writing-a-filter.md). A filter mode that a
// scene declares in `filter_modes` is one fragment shader that includes this file and defines
//
//     vec4 filterTexture(Footprint f)
//
// returning the filtered texture value (linear RGBA) for the pixel whose footprint is `f`; this
// file's main() calls it and shades the result (the scene's unlit or Lambert shading, the value
// acting as the reflection coefficient). What a filter may use, all of it stable within v1:
//   Footprint f        f.coord (normalized texture coordinate), f.dx, f.dy (its screen
//                      derivatives in texels of level 0: per 2x2 quad like the hardware, or the
//                      exact per-pixel Jacobian when the scene says "derivatives": "analytic")
//   exactFootprint()   the same footprint with the exact Jacobian whatever the scene says
//   TEXTURE_DIM        1, 2 or 3 (a constant); levelCount(), levelSize(level) (ivec3 texels)
//   fetchTexel(ivec3 texel, int level)      one texel, the scene's wrap modes and border applied
//   nearestTexel(vec3 coord, int level), linearTexel(vec3 coord, int level)
//   mipLinear(vec3 coord, float lod)        trilinear between the levels around `lod`
//   clampLod(float lod)                      the scene's lod_bias, min_lod, max_lod and the chain
//   lodFromLongerEdge(f), lodFromShorterEdge(f), safeLog2(x), nearestLevel(lod)
//   footprintEllipse(f) -> Ellipse {major_dir (unit vec2), major, minor (singular values, texels)}
//   probesAlongAxis(vec3 coord, vec2 axis, int n, float lod)
//   satMean(ivec2 lo, ivec2 hi)   mean of level 0 over texels [lo, hi) (needs "sat"; clamped to
//                                 the texture, no wrapping)
// Levels other than 0 exist only when the mode declares "needs": ["mip_chain"]. A filter must
// not declare main(), inputs, outputs, descriptors, push constants or specialization constants
// of its own, and must terminate: the program stops a draw that runs past its time limit.
#ifndef TEXFILTER_FILTER_V1_GLSL
#define TEXFILTER_FILTER_V1_GLSL

#define TEXFILTER_FILTER_API_VERSION 1

#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "footprint.glsl"
#include "sat_lookup.glsl"

// What the filter defines.
vec4 filterTexture(Footprint f);

Footprint exactFootprint() { return pixelFootprintFrom(true); }

vec4 satMean(ivec2 lo, ivec2 hi) {
  SatTableRef table = SatTableRef(uvec2(draw.param0, draw.param1));  // the renderer's table of this object
  ivec2 size = levelSize(0).xy;
  uvec2 a = uvec2(clamp(min(lo, hi), ivec2(0), size));
  uvec2 b = uvec2(clamp(max(lo, hi), ivec2(0), size));
  return satBoxMean(table, a, b);
}

void main() { out_color = shade(filterTexture(pixelFootprint())); }

#endif
