// The camera's view and projection matrices (Vulkan clip space, depth 0..1; the renderer flips
// y with a negative viewport height so meshes keep counter-clockwise front faces).
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tf {

glm::mat4 viewMatrix(const CameraDesc& camera);
glm::mat4 projectionMatrix(const CameraDesc& camera, float aspect);
inline glm::mat4 viewProjection(const CameraDesc& camera, uint32_t width, uint32_t height) {
  return projectionMatrix(camera, float(width) / float(height)) * viewMatrix(camera);
}

}  // namespace tf
