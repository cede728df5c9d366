// The viewer's comparison images: captures of two draws of the renderer's colour target (a
// custom mode and its hardware twin) composed by shaders/view/compose.comp into split screen or
// the amplified difference.
#pragma once

#include <cstdint>

#include "vk/pipelines.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

class Compositor {
 public:
  static constexpr const char* kShader = "view/compose.comp";

  Compositor(const Device& device, ShaderLibrary& shaders);

  // (Re)creates the images for a scene image size; a no-op when the size is unchanged.
  void resize(uint32_t width, uint32_t height);
  // Builds the pipeline if needed (throws ShaderCompileError when the shader does not compile).
  void prepare();
  // Drops the pipeline (hot reload); the next prepare() rebuilds it. Not while a frame is in flight.
  void dropPipeline() { pipeline_ = Pipeline(); }

  // Copies `source` (in TRANSFER_SRC_OPTIMAL, the renderer's colour target after recordDraw) into
  // the custom or the hardware slot.
  void recordCapture(VkCommandBuffer cmd, const Image& source, bool hardware_slot);
  // Composes the slots into output() (COMPOSE_SPLIT or COMPOSE_DIFFERENCE), which is left in
  // TRANSFER_SRC_OPTIMAL.
  void recordCompose(VkCommandBuffer cmd, uint32_t mode, float gain);
  const Image& output() const { return output_; }

 private:
  const Device& device_;
  ShaderLibrary& shaders_;
  uint32_t width_ = 0;
  uint32_t height_ = 0;
  Image slots_[2];  // custom, hardware
  Image output_;
  Pipeline pipeline_;
};

}  // namespace tf
