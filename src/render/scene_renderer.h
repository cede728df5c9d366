// Renders a scene offscreen on the device with one filter mode (or evaluation shader) at a time:
// the scene's resources (render/scene_resources.h: only what its modes need), draws of every
// object recorded through the device's pipeline cache (here), and the timed readback
// (render/render_target.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "render/render_target.h"
#include "render/scene_resources.h"
#include "scene/filter_registry.h"
#include "scene/scene.h"
#include "shared_types.h"
#include "vk/pipeline_cache.h"
#include "vk/pipelines.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

// The specialization constants of one pass besides the scene's own (texture dimension,
// interpolation, shading, derivatives, wrap), each from its own field; a shader reads those it
// declares (shaders/include/shared_types.h).
struct PassConstants {
  uint32_t max_anisotropy = 0;  // SPEC_MAX_ANISO: aniso-N's N, ewa's eccentricity clamp
  uint32_t gbuffer_part = 0;    // SPEC_GBUFFER_PART: the part eval/gbuffer.frag writes (0, 1, 2)
  uint32_t sat_encoding = 0;    // SPEC_SAT_TABLE_ENCODING: set per object from its table (sat.frag)
  auto operator<=>(const PassConstants&) const = default;
};

// A pass's push constants: a shader's own block (a struct shared with GLSL whose first member is
// uint object_index, which scene.vert reads and the renderer sets per object), or DrawPush.
class PassPush {
 public:
  // Vulkan's guaranteed maxPushConstantsSize: every block fits, held without an allocation.
  static constexpr size_t kMaxBytes = 128;

  PassPush() : PassPush(gpu::DrawPush{}) {}
  template <class Block>
  explicit PassPush(const Block& block) : size_(sizeof(Block)) {
    static_assert(std::is_trivially_copyable_v<Block> && std::is_standard_layout_v<Block>);
    static_assert(offsetof(Block, object_index) == 0 && sizeof(Block::object_index) == sizeof(uint32_t));
    static_assert(sizeof(Block) <= kMaxBytes);
    std::memcpy(bytes_.data(), &block, sizeof(Block));
  }
  // The block as drawn for object `index`.
  PassPush forObject(uint32_t index) const {
    PassPush drawn = *this;
    std::memcpy(drawn.bytes_.data(), &index, sizeof(index));
    return drawn;
  }
  const std::byte* data() const { return bytes_.data(); }
  size_t size() const { return size_; }

 private:
  std::array<std::byte, kMaxBytes> bytes_{};
  size_t size_ = 0;
};

class SceneRenderer {
 public:
  // `modes` are all the modes this renderer will be asked for; resources are built for them.
  // rebuild_mips: build mip chains on the device even for files that store their own levels.
  SceneRenderer(const Device& device, ShaderLibrary& shaders, const SceneDesc& scene,
                const std::vector<FilterMode>& modes, bool rebuild_mips = false);

  // Renders, waits, reads the image back; times the draw with GPU timestamps.
  RenderedImage render(const FilterMode& mode);

  // Builds what `mode` needs (pipelines, sampler) ahead of recordDraw, outside any pass.
  void prepare(const FilterMode& mode);
  // Records the draw of every object into the renderer's colour target; afterwards the target
  // is in TRANSFER_SRC_OPTIMAL (for readback or a blit to a window). Call prepare() first.
  void recordDraw(VkCommandBuffer cmd, const FilterMode& mode);
  const Image& colorTarget() const { return target_.color(); }

  // Draws every object with any scene fragment shader (a ShaderLibrary path such as
  // "eval/reference.frag" or "eval/gbuffer.frag") and reads the image back, timed like render().
  // `push` is the shader's push block; `background` replaces the scene's clear colour for this
  // pass (the G-buffer marks uncovered pixels with w = 0). The evaluation passes
  // (eval/gbuffer_pass.h, eval/reference.h) are built on this.
  RenderedImage renderShader(const std::string& fragment, const PassConstants& constants, const PassPush& push = {},
                             const std::optional<glm::vec4>& background = std::nullopt);
  // One draw of several shaders into the same image: each sub-pass draws every object with its
  // fragment shader and constants within its scissor (the whole target when none), in order, the
  // depth buffer shared (the reference's two pipelines, each discarding the other's pixels).
  struct ShaderPass {
    std::string fragment;
    PassConstants constants;
    std::optional<VkRect2D> scissor;
  };
  RenderedImage renderShader(const std::vector<ShaderPass>& passes, const PassPush& push = {},
                             const std::optional<glm::vec4>& background = std::nullopt);

  // Interactive changes (viewer): camera, interpolation, LOD bias. Not while a draw is in flight.
  void setCamera(const CameraDesc& camera);
  void setInterpolation(Interpolation interpolation) { scene_.interpolation = interpolation; }
  // Clamped to the device's maxSamplerLodBias, like the scene's own bias (with a warning).
  void setLodBias(float bias);

  const std::vector<BuildRecord>& buildRecords() const { return resources_.buildRecords(); }
  // The texture object `index` is drawn with.
  const GpuTexture& objectTexture(size_t index) const { return *resources_.objects().at(index).texture; }
  // The summed-area table of `texture` (a scene texture name); nullptr unless a mode needs SATs.
  const SatTable* satFor(const std::string& texture) const { return resources_.satFor(texture); }
  const SceneDesc& scene() const { return scene_; }
  const Device& device() const { return device_; }
  ShaderLibrary& shaders() const { return shaders_; }

  // Forgets this renderer's pipelines built from any of `shaders` (ShaderLibrary paths); they are
  // looked up in the device's cache again on next use, where hot reload rebuilt them. Returns how
  // many.
  size_t dropPipelinesUsing(const std::set<std::string>& shaders);
  // The shaders of the pipelines built so far.
  std::set<std::string> pipelineShaders() const;

 private:
  static SceneDesc checkedScene(const Device& device, const SceneDesc& scene, const std::vector<FilterMode>& modes);
  // fragment shader, texture dimension, affine, lambert, derivative source, the pass's constants
  using PipelineKey = std::tuple<std::string, int, bool, bool, uint32_t, PassConstants>;

  const Pipeline& pipelineFor(const std::string& fragment_shader, int dimension, const PassConstants& constants);
  // The constants an object is drawn with: the pass's, with its table's encoding for the sat shader.
  PassConstants objectConstants(const std::string& fragment, const ObjectDraw& object, PassConstants constants) const;
  // The object's summed-area table; InputError when the renderer built none for its texture.
  const SatTable& satOf(const ObjectDraw& object) const;
  const Sampler& samplerFor(const FilterMode& mode);
  void recordPass(VkCommandBuffer cmd, const std::string& fragment, const PassConstants& constants,
                  const Sampler& sampler, const PassPush& push, const glm::vec4& clear_color);
  // The objects' draws of recordPass, inside a pass begun by the caller.
  void recordObjects(VkCommandBuffer cmd, const std::string& fragment, const PassConstants& constants,
                     const Sampler& sampler, const PassPush& push);
  void updateSceneUniforms() { resources_.updateSceneUniforms(scene_); }
  float clampedLodBias(float bias) const;

  const Device& device_;
  ShaderLibrary& shaders_;
  SceneDesc scene_;  // as drawn: the lod bias clamped, the viewer's camera and interpolation
  SceneResources resources_;
  RenderTarget target_;
  std::map<PipelineKey, PipelineCache::Entry*> pipelines_;  // this renderer's entries of the device's cache
  std::map<std::string, Sampler> samplers_;
  std::set<std::string> sat_fragments_;  // the fragment shaders of modes that read a SAT
};

}  // namespace tf
