// Orbit and dolly as rotations and scalings of the target-to-camera offset.
#include "view/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtx/rotate_vector.hpp>

namespace tf {

namespace {
constexpr double kRadiansPerPixel = 0.005;
constexpr float kPoleMargin = 0.02f;  // radians kept between the offset and the up axis
}  // namespace

void OrbitCamera::orbit(double dx, double dy) {
  glm::vec3 up = glm::normalize(camera_.up);
  glm::vec3 offset = camera_.position - camera_.target;
  float distance = glm::length(offset);
  if (distance <= 0.0f) return;
  offset = glm::rotate(offset, float(-dx * kRadiansPerPixel), up);
  // Elevation: the angle from the up axis, clamped away from both poles.
  float polar = std::acos(std::clamp(glm::dot(offset / distance, up), -1.0f, 1.0f));
  float wanted = std::clamp(polar - float(dy * kRadiansPerPixel), kPoleMargin, float(M_PI) - kPoleMargin);
  glm::vec3 right = glm::cross(offset, up);
  if (glm::length(right) > 1e-6f) offset = glm::rotate(offset, polar - wanted, glm::normalize(right));
  camera_.position = camera_.target + offset;
}

void OrbitCamera::dolly(double steps) {
  glm::vec3 offset = camera_.position - camera_.target;
  float distance = glm::length(offset);
  if (distance <= 0.0f) return;
  float wanted = distance * float(std::pow(0.9, steps));
  wanted = std::clamp(wanted, 2.0f * camera_.near_plane, std::max(2.0f * camera_.near_plane, 0.5f * camera_.far_plane));
  camera_.position = camera_.target + offset * (wanted / distance);
}

}  // namespace tf
