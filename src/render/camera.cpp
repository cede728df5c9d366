// Camera matrices from the scene's camera description.
#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace tf {

glm::mat4 viewMatrix(const CameraDesc& camera) { return glm::lookAt(camera.position, camera.target, camera.up); }

glm::mat4 projectionMatrix(const CameraDesc& camera, float aspect) {
  return glm::perspective(glm::radians(camera.fov_y_degrees), aspect, camera.near_plane, camera.far_plane);
}

}  // namespace tf
