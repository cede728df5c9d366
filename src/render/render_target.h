// The offscreen colour and depth targets a scene is drawn into, and their timed readback: GPU
// timestamps around the recorded draws, a copy of the colour target into a host-visible buffer,
// and the linear float image.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "vk/resources.h"

namespace tf {

class Device;

struct RenderedImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> rgba;  // linear, row 0 at the top
  double gpu_ms = 0;        // timestamps around the draw
  double wall_ms = 0;       // submit to fence

  glm::vec4 pixel(uint32_t x, uint32_t y) const {
    if (x >= width || y >= height) throw std::out_of_range("pixel outside the image");
    const float* p = &rgba[(size_t(y) * width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
};

class RenderTarget {
 public:
  static constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

  RenderTarget(const Device& device, uint32_t width, uint32_t height);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // Starts dynamic rendering into both targets, cleared (colour to `clear_color`, depth to 1),
  // with the viewport flipped so that +y is up and row 0 of the image is its top.
  void beginRendering(VkCommandBuffer cmd, const glm::vec4& clear_color) const;
  // Ends it and leaves the colour target in TRANSFER_SRC_OPTIMAL (for readback or a blit).
  void endRendering(VkCommandBuffer cmd) const;

  // Records `record` (which draws between beginRendering and endRendering) between two
  // timestamps, submits, waits and reads the colour target back. `untrusted` names the work when
  // it is a scene-declared filter's: its submission has a time limit (Device::submitAndWaitLimited).
  RenderedImage renderTimed(const std::function<void(VkCommandBuffer)>& record,
                            const std::string& untrusted = "") const;

  const Image& color() const { return color_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  const Device& device_;
  uint32_t width_;
  uint32_t height_;
  Image color_;
  Image depth_;
  Buffer readback_;
  VkQueryPool queries_ = VK_NULL_HANDLE;
};

}  // namespace tf
