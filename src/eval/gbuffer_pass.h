// The G-buffer pass (shaders/eval/gbuffer.frag): per pixel the texture coordinate and its
// derivatives exactly as the custom modes see them, for the CPU twins and the CPU peers.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "render/scene_renderer.h"

namespace tf {

// Per pixel: the texture coordinate and its derivatives (in texels of level 0) exactly as the
// custom modes see them, and which object covers the pixel; RGBA float each, row 0 at the top.
struct GBuffer {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> coord;  // xyz, w = object index + 1 (0: background)
  std::vector<float> dx;     // xyz
  std::vector<float> dy;     // xyz
  int object(uint32_t x, uint32_t y) const { return int(coord[(size_t(y) * width + x) * 4 + 3]) - 1; }
  glm::vec3 at(const std::vector<float>& v, uint32_t x, uint32_t y) const {
    const float* p = &v[(size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2]};
  }
};

// Renders the scene's three G-buffer parts (SPEC_GBUFFER_PART 0, 1, 2) on the device.
GBuffer renderGBuffer(SceneRenderer& renderer);

}  // namespace tf
