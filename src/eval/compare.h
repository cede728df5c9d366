// `texfilter compare`: each custom mode next to its hardware twin on the device, with the
// conformance-style bound for nearest/bilinear/mip-nearest/trilinear and a fuzzy PSNR bound for
// anisotropic pairs (lavapipe's anisotropic filter is an elliptical average on one mip level, a
// different algorithm).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eval/image_metrics.h"
#include "render/scene_renderer.h"
#include "scene/filter_registry.h"

namespace tf {

class Device;
class ShaderLibrary;

struct PairResult {
  std::string custom;
  std::string hardware;
  ImageMetrics metrics;  // hardware against custom
  uint64_t outside = 0;  // pixels outside the bound (exact criterion)
  double outside_fraction = 0;
  uint64_t unbounded = 0;  // pixels whose G-buffer coordinate is not finite
  bool fuzzy = false;
  bool pass = false;
  std::string criterion;  // what the pass/fail is judged by
};

struct ComparedImages {
  const RenderedImage& custom;
  const RenderedImage& hardware;
  const PairResult& result;
};

// The custom modes compared for a scene: those of its filter list that have a hardware twin,
// and the custom twins of the hardware modes it lists (each pair once, in list order); none
// when it lists neither (only sat, line or ewa).
std::vector<FilterMode> comparedModes(const SceneDesc& scene);

// Renders and compares; `on_images` receives each pair's images (for writing).
std::vector<PairResult> compareScene(const Device& device, ShaderLibrary& shaders, SceneDesc scene,
                                     const std::vector<FilterMode>& custom_modes,
                                     const std::function<void(const ComparedImages&)>& on_images);

}  // namespace tf
