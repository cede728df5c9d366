#version 460
// Transforms a scene object's vertices and passes its texture coordinate twice: for
// perspective-correct interpolation and for screen-linear (affine) interpolation, so one
// pipeline shows the lecture's comparison. 3D textures use object-space position.
#extension GL_GOOGLE_include_directive : require
#include "scene_interface.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec3 v_coord;
layout(location = 1) out vec4 v_coord_times_w;  // (coord * w, w): affine = xyz / w, see below
layout(location = 2) out vec3 v_normal;

void main() {
  ObjectData object = objects[draw.object_index];
  vec3 coord = TEXTURE_DIM == 3 ? in_position : vec3(in_uv, 0.0);
  coord = coord * object.uv_scale.xyz + object.uv_offset.xyz;
  v_coord = coord;
  v_normal = mat3(object.normal_matrix) * in_normal;
  gl_Position = scene.view_proj * (object.model * vec4(in_position, 1.0));
  // Screen-linear (affine) interpolation without `noperspective`: perspective-correct
  // interpolation of coord*w divided by that of w is exactly the screen-linear interpolation of
  // coord, and it stays finite for triangles clipped at the near plane, where lavapipe's
  // noperspective attributes come out NaN.
  v_coord_times_w = vec4(coord * gl_Position.w, gl_Position.w);
}
