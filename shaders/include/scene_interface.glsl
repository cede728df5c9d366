// The resources and specialization constants every scene pipeline shares (see shared_types.h).
#ifndef TEXFILTER_SCENE_INTERFACE_GLSL
#define TEXFILTER_SCENE_INTERFACE_GLSL

#include "shared_types.h"

layout(constant_id = SPEC_TEXTURE_DIM) const int TEXTURE_DIM = 2;
layout(constant_id = SPEC_AFFINE) const bool AFFINE = false;
layout(constant_id = SPEC_LAMBERT) const bool LAMBERT = false;
layout(constant_id = SPEC_WRAP_X) const uint WRAP_X = WRAP_REPEAT;
layout(constant_id = SPEC_WRAP_Y) const uint WRAP_Y = WRAP_REPEAT;
layout(constant_id = SPEC_WRAP_Z) const uint WRAP_Z = WRAP_REPEAT;

layout(std140, set = 0, binding = BINDING_SCENE) uniform SceneBlock { SceneUniforms scene; };
layout(std430, set = 0, binding = BINDING_OBJECTS) readonly buffer ObjectBlock { ObjectData objects[]; };
// A pass with push constants of its own defines SCENE_PUSH_TYPE (a struct whose first member is
// uint object_index) before including this; the filter modes take DrawPush.
#ifndef SCENE_PUSH_TYPE
#define SCENE_PUSH_TYPE DrawPush
#endif
layout(push_constant) uniform PushBlock { SCENE_PUSH_TYPE draw; };

#endif
