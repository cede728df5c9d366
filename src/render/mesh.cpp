// Builds the object-space meshes of the scene shapes (plane, quad, cube, sphere, cylinder).
#include "render/mesh.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace tf {
namespace {

// A square face centred at `center` spanning center +- right +- up, with normal right x up.
// u grows along `right`, v grows along -`up` (v=0 at the top edge); CCW seen from the front.
void addFace(Mesh& m, glm::vec3 center, glm::vec3 right, glm::vec3 up) {
  const glm::vec3 n = glm::normalize(glm::cross(right, up));
  const auto base = static_cast<uint32_t>(m.vertices.size());
  const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // CCW in (right, up)
  for (const glm::vec2 c : corners)
    m.vertices.push_back({center + c.x * right + c.y * up, n, {(c.x + 1) / 2, (1 - c.y) / 2}});
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

// Point on the unit circle around Y at longitude fraction u: seam (u=0) at -Z, and u grows
// to the right seen from outside (u=0.25 at -X, 0.5 at +Z, 0.75 at +X).
glm::vec3 around(float u) {
  const float phi = u * glm::two_pi<float>();
  return {-std::sin(phi), 0.0f, -std::cos(phi)};
}

// Quads between vertex rows r and r+1 (each `cols` wide, columns left to right, rows top
// to bottom seen from outside), split into two CCW triangles.
void addGrid(Mesh& m, uint32_t first, uint32_t rows, uint32_t cols) {
  for (uint32_t r = 0; r + 1 < rows; ++r)
    for (uint32_t c = 0; c + 1 < cols; ++c) {
      const uint32_t a = first + r * cols + c, b = a + cols, d = a + 1, e = b + 1;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
    }
}

Mesh sphere(int segments_in, int rings_in) {
  const auto segs = static_cast<uint32_t>(std::max(3, segments_in));
  const auto rings = static_cast<uint32_t>(std::max(2, rings_in));
  Mesh m;
  // North pole: one vertex per segment, u at the segment centre.
  for (uint32_t j = 0; j < segs; ++j) m.vertices.push_back({{0, 1, 0}, {0, 1, 0}, {(j + 0.5f) / segs, 0.0f}});
  // Interior rows 1..rings-1, segs+1 columns (seam duplicated).
  const auto firstRow = static_cast<uint32_t>(m.vertices.size());
  for (uint32_t i = 1; i < rings; ++i) {
    const float v = static_cast<float>(i) / rings, theta = v * glm::pi<float>();
    for (uint32_t j = 0; j <= segs; ++j) {
      const float u = static_cast<float>(j) / segs;
      const glm::vec3 p = around(u) * std::sin(theta) + glm::vec3(0, std::cos(theta), 0);
      m.vertices.push_back({p, glm::normalize(p), {u, v}});
    }
  }
  const uint32_t cols = segs + 1, lastRow = firstRow + (rings - 2) * cols;
  // South pole.
  const auto south = static_cast<uint32_t>(m.vertices.size());
  for (uint32_t j = 0; j < segs; ++j) m.vertices.push_back({{0, -1, 0}, {0, -1, 0}, {(j + 0.5f) / segs, 1.0f}});
  for (uint32_t j = 0; j < segs; ++j)  // north fan
    m.indices.insert(m.indices.end(), {j, firstRow + j, firstRow + j + 1});
  addGrid(m, firstRow, rings - 1, cols);
  for (uint32_t j = 0; j < segs; ++j)  // south fan
    m.indices.insert(m.indices.end(), {lastRow + j, south + j, lastRow + j + 1});
  return m;
}

Mesh cylinder(int segments_in) {
  const auto segs = static_cast<uint32_t>(std::max(3, segments_in));
  Mesh m;
  for (int row = 0; row < 2; ++row)  // top (y=1, v=0) then bottom (y=-1, v=1)
    for (uint32_t j = 0; j <= segs; ++j) {
      const float u = static_cast<float>(j) / segs;
      const glm::vec3 n = around(u);
      m.vertices.push_back({n + glm::vec3(0, row == 0 ? 1 : -1, 0), n, {u, float(row)}});
    }
  addGrid(m, 0, 2, segs + 1);
  return m;
}

}  // namespace

Mesh buildShapeMesh(const ObjectDesc& object) {
  const glm::vec3 X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
  Mesh m;
  switch (object.shape) {
    case ShapeType::Plane: addFace(m, {0, 0, 0}, X, -Z); break;
    case ShapeType::Quad: addFace(m, {0, 0, 0}, X, Y); break;
    case ShapeType::Cube:
      addFace(m, X, -Z, Y);
      addFace(m, -X, Z, Y);
      addFace(m, Y, X, -Z);
      addFace(m, -Y, X, Z);
      addFace(m, Z, X, Y);
      addFace(m, -Z, -X, Y);
      break;
    case ShapeType::Sphere: m = sphere(object.segments, object.rings); break;
    case ShapeType::Cylinder: m = cylinder(object.segments); break;
  }
  return m;
}

glm::mat4 objectToWorld(const TransformDesc& t) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), t.translate);
  m = glm::rotate(m, glm::radians(t.rotate_degrees.z), {0, 0, 1});
  m = glm::rotate(m, glm::radians(t.rotate_degrees.y), {0, 1, 0});
  m = glm::rotate(m, glm::radians(t.rotate_degrees.x), {1, 0, 0});
  return glm::scale(m, t.scale);
}

glm::mat3 normalToWorld(const glm::mat4& objectToWorld) {
  return glm::transpose(glm::inverse(glm::mat3(objectToWorld)));
}

}  // namespace tf
