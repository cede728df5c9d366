// Unit tests for render/mesh: shape geometry, winding, normals, uv layout and transforms.
#include "render/mesh.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

namespace tf {
namespace {

constexpr float kEps = 1e-5f;

ObjectDesc shape(ShapeType type, int segments = 32, int rings = 16) {
  ObjectDesc o;
  o.shape = type;
  o.segments = segments;
  o.rings = rings;
  return o;
}

struct Case {
  std::string name;
  ObjectDesc object;
};

std::vector<Case> allShapes() {
  return {{"plane", shape(ShapeType::Plane)},
          {"quad", shape(ShapeType::Quad)},
          {"cube", shape(ShapeType::Cube)},
          {"sphere", shape(ShapeType::Sphere)},
          {"sphere_min", shape(ShapeType::Sphere, 3, 2)},
          {"sphere_odd", shape(ShapeType::Sphere, 7, 5)},
          {"cylinder", shape(ShapeType::Cylinder)},
          {"cylinder_min", shape(ShapeType::Cylinder, 3)}};
}

float surfaceArea(const Mesh& m) {
  float area = 0;
  for (size_t i = 0; i < m.indices.size(); i += 3) {
    const glm::vec3 a = m.vertices[m.indices[i]].position, b = m.vertices[m.indices[i + 1]].position,
                    c = m.vertices[m.indices[i + 2]].position;
    area += 0.5f * glm::length(glm::cross(b - a, c - a));
  }
  return area;
}

TEST(Mesh, IndicesNormalsUvs) {
  for (const Case& c : allShapes()) {
    SCOPED_TRACE(c.name);
    const Mesh m = buildShapeMesh(c.object);
    ASSERT_FALSE(m.indices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
    for (const Vertex& v : m.vertices) {
      EXPECT_NEAR(glm::length(v.normal), 1.0f, kEps);
      EXPECT_GE(v.uv.x, 0.0f);
      EXPECT_LE(v.uv.x, 1.0f);
      EXPECT_GE(v.uv.y, 0.0f);
      EXPECT_LE(v.uv.y, 1.0f);
    }
  }
}

// CCW geometric normal agrees with the vertex normals; no degenerate triangles; and the
// uv mapping is not mirrored: with u to the right and v downwards seen from the front,
// dP/du x dP/dv points into the surface.
TEST(Mesh, WindingAndOrientation) {
  for (const Case& c : allShapes()) {
    SCOPED_TRACE(c.name);
    const Mesh m = buildShapeMesh(c.object);
    for (size_t i = 0; i < m.indices.size(); i += 3) {
      const Vertex &a = m.vertices[m.indices[i]], &b = m.vertices[m.indices[i + 1]], &d = m.vertices[m.indices[i + 2]];
      const glm::vec3 e1 = b.position - a.position, e2 = d.position - a.position;
      const glm::vec3 n = glm::cross(e1, e2);
      ASSERT_GT(glm::length(n), 1e-6f) << "degenerate triangle " << i / 3;
      for (const Vertex* v : {&a, &b, &d}) EXPECT_GT(glm::dot(n, v->normal), 0.0f) << "triangle " << i / 3;
      // Solve e = dPdu * du + dPdv * dv for the two edges.
      const glm::vec2 t1 = b.uv - a.uv, t2 = d.uv - a.uv;
      const float det = t1.x * t2.y - t2.x * t1.y;
      ASSERT_NE(det, 0.0f) << "degenerate uv triangle " << i / 3;
      const glm::vec3 dPdu = (e1 * t2.y - e2 * t1.y) / det, dPdv = (e2 * t1.x - e1 * t2.x) / det;
      EXPECT_LT(glm::dot(glm::cross(dPdu, dPdv), n), 0.0f) << "mirrored uv in triangle " << i / 3;
    }
  }
}

TEST(Mesh, PlaneAndQuadLayout) {
  const Mesh plane = buildShapeMesh(shape(ShapeType::Plane));
  EXPECT_EQ(plane.vertices.size(), 4u);
  EXPECT_EQ(plane.indices.size(), 6u);
  EXPECT_NEAR(surfaceArea(plane), 4.0f, kEps);
  for (const Vertex& v : plane.vertices) {
    EXPECT_EQ(v.position.y, 0.0f);
    EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
    EXPECT_NEAR(v.uv.x, (v.position.x + 1) / 2, kEps);  // u grows with +x
    EXPECT_NEAR(v.uv.y, (v.position.z + 1) / 2, kEps);  // v grows with +z (v=0 at the far edge)
  }
  const Mesh quad = buildShapeMesh(shape(ShapeType::Quad));
  EXPECT_EQ(quad.vertices.size(), 4u);
  EXPECT_EQ(quad.indices.size(), 6u);
  EXPECT_NEAR(surfaceArea(quad), 4.0f, kEps);
  bool foundTopLeft = false;
  for (const Vertex& v : quad.vertices) {
    EXPECT_EQ(v.position.z, 0.0f);
    EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
    EXPECT_NEAR(v.uv.x, (v.position.x + 1) / 2, kEps);
    EXPECT_NEAR(v.uv.y, (1 - v.position.y) / 2, kEps);
    if (v.position == glm::vec3(-1, 1, 0)) {
      foundTopLeft = true;
      EXPECT_EQ(v.uv, glm::vec2(0, 0));
    }
  }
  EXPECT_TRUE(foundTopLeft);
}

TEST(Mesh, Cube) {
  const Mesh m = buildShapeMesh(shape(ShapeType::Cube));
  EXPECT_EQ(m.vertices.size(), 24u);
  EXPECT_EQ(m.indices.size(), 36u);
  EXPECT_NEAR(surfaceArea(m), 24.0f, 1e-4f);
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::dot(v.position, v.normal), 1.0f, kEps);  // on the face with that normal
    EXPECT_NEAR(std::max({std::abs(v.position.x), std::abs(v.position.y), std::abs(v.position.z)}), 1.0f, kEps);
  }
  for (size_t f = 0; f < 6; ++f) {  // each face covers the full [0,1]^2
    glm::vec2 lo(1), hi(0);
    for (size_t k = 0; k < 4; ++k) {
      lo = glm::min(lo, m.vertices[f * 4 + k].uv);
      hi = glm::max(hi, m.vertices[f * 4 + k].uv);
    }
    EXPECT_EQ(lo, glm::vec2(0));
    EXPECT_EQ(hi, glm::vec2(1));
  }
}

TEST(Mesh, Sphere) {
  const int segs = 12, rings = 6;
  const Mesh m = buildShapeMesh(shape(ShapeType::Sphere, segs, rings));
  EXPECT_EQ(m.indices.size() / 3, size_t(2 * segs + 2 * segs * (rings - 2)));
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(v.position), 1.0f, kEps);
    EXPECT_NEAR(glm::dot(v.position, v.normal), 1.0f, kEps);
    EXPECT_NEAR(v.uv.y, std::acos(std::clamp(v.position.y, -1.0f, 1.0f)) / glm::pi<float>(), 1e-4f);
  }
  bool seam = false;
  for (const Vertex& a : m.vertices)
    for (const Vertex& b : m.vertices)
      if (a.uv.x == 0.0f && b.uv.x == 1.0f && glm::length(a.position - b.position) < kEps) seam = true;
  EXPECT_TRUE(seam);
  const float exact = 4 * glm::pi<float>();
  EXPECT_GT(surfaceArea(m), 0.8f * exact);  // inscribed polyhedron: a bit less than 4 pi
  EXPECT_LT(surfaceArea(m), exact);
}

TEST(Mesh, Cylinder) {
  const Mesh m = buildShapeMesh(shape(ShapeType::Cylinder, 16));
  for (const Vertex& v : m.vertices) {
    EXPECT_NEAR(glm::length(glm::vec2(v.position.x, v.position.z)), 1.0f, kEps);
    EXPECT_NEAR(std::abs(v.position.y), 1.0f, kEps);
    EXPECT_NEAR(v.normal.y, 0.0f, kEps);
    EXPECT_NEAR(v.uv.y, (1 - v.position.y) / 2, kEps);
  }
  EXPECT_EQ(m.indices.size(), size_t(16 * 6));
}

void expectNear(glm::vec3 a, glm::vec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-5f);
  EXPECT_NEAR(a.y, b.y, 1e-5f);
  EXPECT_NEAR(a.z, b.z, 1e-5f);
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1)); }

TEST(Mesh, ObjectToWorld) {
  TransformDesc t;
  expectNear(apply(objectToWorld(t), {1, 2, 3}), {1, 2, 3});
  t.rotate_degrees = {0, 90, 0};
  expectNear(apply(objectToWorld(t), {1, 0, 0}), {0, 0, -1});  // +X -> -Z
  t.rotate_degrees = {90, 0, 0};
  expectNear(apply(objectToWorld(t), {0, 1, 0}), {0, 0, 1});  // +Y -> +Z
  t.rotate_degrees = {0, 0, 90};
  expectNear(apply(objectToWorld(t), {1, 0, 0}), {0, 1, 0});  // +X -> +Y
  // X first, then Y: +Y -(X 90)-> +Z -(Y 90)-> +X.
  t.rotate_degrees = {90, 90, 0};
  expectNear(apply(objectToWorld(t), {0, 1, 0}), {1, 0, 0});
  // Scale, then rotate, then translate.
  t.rotate_degrees = {0, 90, 0};
  t.scale = {2, 3, 4};
  t.translate = {10, 20, 30};
  expectNear(apply(objectToWorld(t), {1, 0, 0}), {10, 20, 28});
  expectNear(apply(objectToWorld(t), {0, 1, 0}), {10, 23, 30});
  expectNear(apply(objectToWorld(t), {0, 0, 1}), {14, 20, 30});
}

TEST(Mesh, NormalToWorld) {
  TransformDesc t;
  t.scale = {3, 0.5f, 1};
  t.rotate_degrees = {30, 45, 10};
  t.translate = {1, 2, 3};
  const glm::mat4 m = objectToWorld(t);
  const glm::mat3 nm = normalToWorld(m);
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));  // normal of the plane x + y = 0
  const glm::vec3 tangents[] = {{1, -1, 0}, {0, 0, 1}, {2, -2, 5}};
  const glm::vec3 wn = glm::normalize(nm * n);
  for (const glm::vec3 tan : tangents) {
    const glm::vec3 wt = glm::mat3(m) * tan;
    EXPECT_NEAR(glm::dot(wn, glm::normalize(wt)), 0.0f, 1e-5f);
  }
  // Outward normals stay outward on a scaled sphere.
  for (const Vertex& v : buildShapeMesh(shape(ShapeType::Sphere, 8, 4)).vertices)
    EXPECT_GT(glm::dot(nm * v.normal, glm::mat3(m) * v.position), 0.0f);
}

}  // namespace
}  // namespace tf
