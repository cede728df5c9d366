// Mouse camera control for the viewer: orbit the scene camera's position around its target
// (about the camera's up axis and its right axis) and dolly towards or away from the target.
#pragma once

#include "scene/scene.h"

namespace tf {

class OrbitCamera {
 public:
  explicit OrbitCamera(const CameraDesc& camera) : camera_(camera) {}

  // Drag by (dx, dy) pixels: the scene turns with the mouse (dragging right moves the camera
  // left around the target, dragging down raises it). The elevation stays short of the poles
  // so the view never flips.
  void orbit(double dx, double dy);
  // Wheel steps: positive moves closer (each step 10% of the distance); the distance stays
  // between 2 * near and far / 2.
  void dolly(double steps);

  const CameraDesc& camera() const { return camera_; }

 private:
  CameraDesc camera_;
};

}  // namespace tf
