// The fragment side of every scene pipeline: inputs, the output, the texture coordinate in the
// chosen interpolation, the scene's textures, and shading with the texture as reflection
// coefficient. Every scene fragment shader includes this file (directly, or through
// texel_access.glsl, footprint.glsl or hardware_taps.glsl) and defines main(), which writes
// out_color: a filter mode (shaders/filters/*.frag, and a scene's own modes through
// texfilter/filter_v1.glsl) writes shade() of the pixel's filtered value, the evaluation passes
// (shaders/eval/*.frag) their own values.
#ifndef TEXFILTER_FRAGMENT_COMMON_GLSL
#define TEXFILTER_FRAGMENT_COMMON_GLSL

#include "scene_interface.glsl"

layout(location = 0) in vec3 v_coord;
layout(location = 1) in vec4 v_coord_times_w;
layout(location = 2) in vec3 v_normal;

layout(location = 0) out vec4 out_color;

layout(set = 0, binding = BINDING_TEXTURE_1D) uniform sampler1D texture_1d;
layout(set = 0, binding = BINDING_TEXTURE_2D) uniform sampler2D texture_2d;
layout(set = 0, binding = BINDING_TEXTURE_3D) uniform sampler3D texture_3d;

vec3 textureCoord() { return AFFINE ? v_coord_times_w.xyz / v_coord_times_w.w : v_coord; }

// unlit: the filtered value is the pixel. lambert: it is the diffuse reflection coefficient
// under one directional light plus ambient.
vec4 shade(vec4 albedo) {
  if (!LAMBERT) return albedo;
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, -scene.light_direction.xyz), 0.0);
  vec3 light = scene.light_color_ambient.rgb * diffuse + vec3(scene.light_color_ambient.a);
  return vec4(albedo.rgb * light, albedo.a);
}

#endif
