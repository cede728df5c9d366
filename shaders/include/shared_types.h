// Types and constants shared by C++ and GLSL, so the two never drift apart. Only mat4, vec4,
// uvec4 and scalar members in 16-byte groups: std140, std430 and C++ layouts are then identical.
#ifndef TEXFILTER_SHARED_TYPES_H
#define TEXFILTER_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace tf::gpu {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using uint = uint32_t;
#endif

// A function both languages compile (integer_hash.h, reference_types.h): inline in C++, written in
// the subset C++ and GLSL share (scalars, functional casts, isnan/ceil/max from <cmath> and
// <algorithm>).
#ifdef __cplusplus
#define SHARED_FUNCTION inline
#else
#define SHARED_FUNCTION
#endif

// Specialization constant ids of the scene pipelines.
#define SPEC_TEXTURE_DIM 0
#define SPEC_AFFINE 1
#define SPEC_LAMBERT 2
#define SPEC_DERIVATIVES 3   // custom modes: DERIVATIVES_SCREEN or DERIVATIVES_ANALYTIC
#define SPEC_MAX_ANISO 4     // aniso-N: N; ewa: the eccentricity clamp
#define SPEC_GBUFFER_PART 5  // gbuffer.frag: 0 = (coord.xyz, object index + 1), 1 = (dx.xyz, 0),
                             // 2 = (dy.xyz, 0), the derivatives in texels of level 0
#define SPEC_WRAP_X 6        // the sampler's wrap mode per axis (WRAP_*), fixed for a scene: as
#define SPEC_WRAP_Y 7        // constants the custom modes' wrap code folds to one path (custom
#define SPEC_WRAP_Z 8        // trilinear 2.4x -> 1.7-1.9x hw-trilinear's time on lavapipe)
#define SPEC_SAT_TABLE_ENCODING 9  // sat.frag: the object's table encoding (SAT_ENCODING_*): lavapipe
                                   // runs every branch of a run-time switch, loads included (3x)

// Where custom modes take the texture-coordinate derivatives from.
#define DERIVATIVES_SCREEN 0    // dFdx/dFdy of the interpolated coordinate, like the hardware
#define DERIVATIVES_ANALYTIC 1  // the exact per-pixel Jacobian of the perspective mapping

// Wrap modes as the custom filters see them (SPEC_WRAP_*; WrapMode's values in C++).
#define WRAP_REPEAT 0
#define WRAP_MIRRORED_REPEAT 1
#define WRAP_CLAMP_TO_EDGE 2
#define WRAP_CLAMP_TO_BORDER 3

// Caps of the custom modes (documented in shaders/filters/*.frag).
#define LINE_MAX_PROBES 32
#define EWA_MAX_TEXELS 1024
#define EWA_MAX_ECCENTRICITY 16  // ewa, hwtap-ewa: the major/minor clamp (SPEC_MAX_ANISO)
// hwtap-aniso / hwtap-ewa (shaders/include/hardware_taps.glsl): the end probes of the segment
// enter once it reaches this fraction of the probe spacing past the last lattice point, their
// weight rising from 0; below it on the first lattice point a pixel takes one probe (hwtap-aniso:
// major < 1.25 minor).
#define HWTAP_END_PROBE_START 0.125
// safeLog2 (shaders/include/footprint.glsl, src/filters/footprint.cpp) clamps its argument to
// these: a zero-size or NaN footprint is magnification, an infinite one the last level.
#define SAFE_LOG2_MIN 1e-30
#define SAFE_LOG2_MAX 1e30
// safeDivisor (the same files) raises a divisor of the footprint formulas (a minor axis, a probe
// spacing) to at least this, so that a zero-size footprint divides by it instead of by 0.
#define SAFE_DIVISOR_MIN 1e-30

// Descriptor bindings of the scene pipelines (set 0, push descriptors).
#define BINDING_SCENE 0
#define BINDING_OBJECTS 1
#define BINDING_TEXTURE_1D 2
#define BINDING_TEXTURE_2D 3
#define BINDING_TEXTURE_3D 4

struct SceneUniforms {
  mat4 view_proj;
  vec4 light_direction;      // xyz: direction the light travels (normalized)
  vec4 light_color_ambient;  // rgb: light colour, a: ambient term
  vec4 lod;                  // x: bias, y: min, z: max
  vec4 viewport;             // x: width, y: height
  vec4 border_color;         // linear RGBA for WRAP_CLAMP_TO_BORDER
};

struct ObjectData {
  mat4 model;
  mat4 normal_matrix;
  vec4 uv_scale;   // xyz
  vec4 uv_offset;  // xyz
};

struct DrawPush {
  uint object_index;
  // A mode that reads a summed-area table (`sat`, a scene's mode with needs: ["sat"]): the
  // object's table's device address, low and high 32 bits. 0 for the other modes.
  uint param0;
  uint param1;
  uint param2;  // reserved, 0
};

// Procedural texture generation (shaders/texture/procedural.comp).
#define PATTERN_CHECKERBOARD 0
#define PATTERN_GRID 1
#define PATTERN_ZONE_PLATE 2
#define PATTERN_NOISE 3
#define PATTERN_RAMP 4

// Texel encodings written by compute shaders into a buffer copied to the image.
#define TEXEL_RGBA8_UNORM 0
#define TEXEL_RGBA8_SRGB 1
#define TEXEL_RGBA16_UNORM 2
#define TEXEL_RGBA16F 3
#define TEXEL_RGBA32F 4

#define PROCEDURAL_MAX_STOPS 16
#define PROCEDURAL_GROUP_SIZE 8

struct ProceduralPush {
  uvec4 size;      // x, y, z texels; w: dimension (1, 2 or 3)
  uvec4 pattern;   // x: pattern, y: cells, z: octaves, w: seed
  uvec4 encoding;  // x: texel encoding, y: number of ramp stops
  vec4 params;     // x: line width, y: zone-plate frequency
  vec4 color_a;
  vec4 color_b;
};

struct RampStopGpu {
  vec4 color;
  vec4 position;  // x
};

#ifdef __cplusplus
}  // namespace tf::gpu
#endif

#endif
