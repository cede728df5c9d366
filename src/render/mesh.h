// Object-space triangle meshes for the scene's shapes, and the object-to-world transforms.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tf {

struct Vertex {
  glm::vec3 position;  // object space
  glm::vec3 normal;    // object space, unit length, pointing outwards
  glm::vec2 uv;        // in [0,1]; uv_scale / uv_offset are applied by the vertex shader
};

// Triangle list, counter-clockwise seen from outside (front faces), right-handed.
struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
};

// UV conventions (v = 0 is texel row 0, the top row of an image; nothing is mirrored
// when a face is seen from outside/front with its "up" direction up):
//   Quad     XY square at z=0, front +Z: u grows with +x, v grows with -y (v=0 at y=+1).
//   Plane    XZ square at y=0, front +Y: the quad rotated -90 deg about X, so u grows with +x
//            and v grows with +z (v=0 at the far edge z=-1, v=1 at z=+1 nearest a viewer on +Z).
//   Cube     each face full [0,1]^2; side faces have +Y up, the top face has -Z up (like Plane),
//            the bottom face has +Z up.
//   Sphere   u = longitude / 2pi, growing to the right seen from outside (u=0/1 seam at -Z,
//            u=0.5 faces +Z); v = 0 at the north pole (+Y) to 1 at the south pole.
//   Cylinder u as for Sphere; v = 0 at y=+1 to 1 at y=-1; side only, no caps.
Mesh buildShapeMesh(const ObjectDesc& object);

// T * Rz * Ry * Rx * S (rotate_degrees applied X first, then Y, then Z).
glm::mat4 objectToWorld(const TransformDesc& t);

// Inverse-transpose of the upper 3x3 (renormalise the result after transforming).
glm::mat3 normalToWorld(const glm::mat4& objectToWorld);

}  // namespace tf
