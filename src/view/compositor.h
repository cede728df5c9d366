// The viewer's comparison images: captures of two draws of the renderer's colour target (a
// custom mode and its hardware twin) composed by shaders/view/compose.comp into split screen or
// the amplified difference (or one capture as it is), with text boxes (mode names, errors) drawn
// over it by the same pass.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vk/pipelines.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

// Lines of text with the top left of the first character at (x, y), drawn only where
// clip_x0 <= x < clip_x1; style COMPOSE_TEXT_LABEL or COMPOSE_TEXT_ERROR.
struct TextBox {
  int x = 0, y = 0;
  int clip_x0 = 0, clip_x1 = 1 << 30;
  std::vector<std::string> lines;
  uint32_t style = 0;
};

class Compositor {
 public:
  static constexpr const char* kShader = "view/compose.comp";

  Compositor(const Device& device, ShaderLibrary& shaders);

  // (Re)creates the images for a scene image size; a no-op when the size is unchanged.
  void resize(uint32_t width, uint32_t height);
  // Takes the pipeline from the device's cache, built if needed or if hot reload changed the shader
  // (throws ShaderCompileError when the shader does not compile).
  void prepare();
  // Lets go of the pipeline (hot reload); the next prepare() looks it up again. Not while a frame
  // is in flight.
  void dropPipeline() { pipeline_ = nullptr; }

  // Copies `source` (in TRANSFER_SRC_OPTIMAL, the renderer's colour target after recordDraw) into
  // the custom or the hardware slot.
  void recordCapture(VkCommandBuffer cmd, const Image& source, bool hardware_slot);
  // The text the next composes draw (COMPOSE_MAX_BOXES boxes at most, the rest dropped; characters
  // beyond COMPOSE_MAX_CHARS cut). Not while a frame that composes is in flight.
  void setText(const std::vector<TextBox>& boxes);
  // Composes the slots into output() (COMPOSE_SPLIT, COMPOSE_DIFFERENCE or COMPOSE_SINGLE), with the
  // text over it; output() is left in TRANSFER_SRC_OPTIMAL.
  void recordCompose(VkCommandBuffer cmd, uint32_t mode, float gain);
  const Image& output() const { return output_; }
  bool ready() const { return pipeline_ != nullptr; }
  // Why no text can be drawn (the font is missing), or empty.
  const std::string& textMissing() const { return text_missing_; }

 private:
  const Device& device_;
  ShaderLibrary& shaders_;
  uint32_t width_ = 0;
  uint32_t height_ = 0;
  Image slots_[2];  // custom, hardware
  Image output_;
  const Pipeline* pipeline_ = nullptr;  // the device's cached one
  Buffer glyphs_;                       // the atlas (glyph_atlas.h), written once
  Buffer text_;                         // a gpu::ComposeText, written by setText
  std::string text_missing_;
};

}  // namespace tf
