// Draw recording for the scene renderer: pipelines through the device cache, samplers, one
// indexed draw per object (see scene_renderer.h).
#include "render/scene_renderer.h"

#include <algorithm>
#include <cstring>
#include <iostream>

#include "core/errors.h"
#include "render/declared_filter_check.h"
#include "render/mesh.h"
#include "render/sampler_factory.h"
#include "sat_types.h"
#include "shared_types.h"
#include "vk/device.h"
#include "vk/shader_library.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

constexpr const char* kVertexShader = "scene.vert";

// The mode's fragment shader, as the shader library names it.
std::string fragmentShaderFor(const FilterMode& mode) { return mode.traits().fragment_shader.generic_string(); }

// A filter mode's pass constants: SPEC_MAX_ANISO is N for a mode that takes one, else ewa's limit.
PassConstants constantsOf(const FilterMode& mode, const SamplerDesc& sampler) {
  PassConstants constants;
  constants.max_anisotropy = mode.traits().takes_anisotropy ? uint32_t(mode.anisotropy(sampler.max_anisotropy))
                                                            : uint32_t(EWA_MAX_ECCENTRICITY);
  return constants;
}

uint32_t wrapId(WrapMode wrap) { return uint32_t(wrap); }  // WRAP_*

}  // namespace

// The scene as drawn: the lod bias within the device's range (with a warning), after the checks
// that need the modes and the device's features and come before anything is built.
SceneDesc SceneRenderer::checkedScene(const Device& device, const SceneDesc& scene,
                                      const std::vector<FilterMode>& modes) {
  SceneDesc checked = scene;
  const float limit = device.properties().limits.maxSamplerLodBias;
  if (float clamped = std::clamp(scene.sampler.lod_bias, -limit, limit); clamped != scene.sampler.lod_bias) {
    std::cerr << "texfilter: warning: " << scene.file.string() << ": sampler.lod_bias " << scene.sampler.lod_bias
              << " is beyond this device's maxSamplerLodBias (" << limit << "); using " << clamped << "\n";
    checked.sampler.lod_bias = clamped;
  }
  for (const auto& mode : modes)
    if (mode.twoDimensionalOnly())
      for (const auto& object : scene.objects)
        if (scene.textures.at(object.texture).dimension != 2)
          throw InputError(scene.file.string() + ": filters: '" + mode.name +
                           "' filters 2D textures only, but texture '" + object.texture + "' is " +
                           std::to_string(scene.textures.at(object.texture).dimension) + "D");
  for (const auto& mode : modes)
    if (mode.traits().sampler.anisotropic && !device.features().samplerAnisotropy)
      throw DeviceError(device.name() + " lacks samplerAnisotropy, which filter mode '" + mode.name +
                        "' needs; pick another device with --device ('texfilter devices' lists them)");
  return checked;
}

SceneRenderer::SceneRenderer(const Device& device, ShaderLibrary& shaders, const SceneDesc& scene,
                             const std::vector<FilterMode>& modes, bool rebuild_mips)
    : device_(device),
      shaders_(shaders),
      scene_(checkedScene(device, scene, modes)),
      resources_(device, shaders, scene_, planResources(modes), rebuild_mips),
      target_(device, scene_.width, scene_.height) {}

void SceneRenderer::setCamera(const CameraDesc& camera) {
  scene_.camera = camera;
  updateSceneUniforms();
}

// Vulkan requires |mipLodBias| <= maxSamplerLodBias (VUID-VkSamplerCreateInfo-mipLodBias-01069)
// and clamps the bias to that range in its level-of-detail formula anyway; the custom modes,
// which read the bias from the scene uniforms, get the same clamped value as their twins.
float SceneRenderer::clampedLodBias(float bias) const {
  const float limit = device_.properties().limits.maxSamplerLodBias;
  return std::clamp(bias, -limit, limit);
}

void SceneRenderer::setLodBias(float bias) {
  scene_.sampler.lod_bias = clampedLodBias(bias);
  samplers_.clear();
  updateSceneUniforms();
}

const Pipeline& SceneRenderer::pipelineFor(const std::string& fragment_shader, int dimension,
                                           const PassConstants& constants) {
  bool affine = scene_.interpolation == Interpolation::Affine;
  bool lambert = scene_.shading.model == ShadingModel::Lambert;
  uint32_t derivatives = uint32_t(scene_.derivatives);  // DERIVATIVES_*
  PipelineKey key{fragment_shader, dimension, affine, lambert, derivatives, constants};
  auto it = pipelines_.find(key);
  if (it != pipelines_.end()) return device_.pipelines().get(shaders_, *it->second);

  GraphicsPipelineDesc desc;
  desc.spec_constants = {{SPEC_TEXTURE_DIM, uint32_t(dimension)},
                         {SPEC_AFFINE, affine},
                         {SPEC_LAMBERT, lambert},
                         {SPEC_DERIVATIVES, derivatives},
                         {SPEC_MAX_ANISO, constants.max_anisotropy},
                         {SPEC_GBUFFER_PART, constants.gbuffer_part},
                         {SPEC_WRAP_X, wrapId(scene_.sampler.wrap[0])},
                         {SPEC_WRAP_Y, wrapId(scene_.sampler.wrap[1])},
                         {SPEC_WRAP_Z, wrapId(scene_.sampler.wrap[2])},
                         {SPEC_SAT_TABLE_ENCODING, constants.sat_encoding}};
  desc.vertex_input.stride = sizeof(Vertex);
  desc.vertex_input.attributes = {{VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                                  {VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                                  {VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)}};
  desc.color_format = RenderTarget::kColorFormat;
  desc.depth_format = RenderTarget::kDepthFormat;
  desc.vertex_name = kVertexShader;
  desc.fragment_name = fragment_shader;
  PipelineCache& cache = device_.pipelines();
  PipelineCache::Entry& entry = cache.entry(shaders_, graphicsKey(shaders_, desc));
  pipelines_.emplace(key, &entry);
  return cache.get(shaders_, entry);
}

const Sampler& SceneRenderer::samplerFor(const FilterMode& mode) {
  auto it = samplers_.find(mode.name);
  if (it == samplers_.end())
    it = samplers_.emplace(mode.name, Sampler(device_, samplerInfoFor(mode, scene_.sampler))).first;
  return it->second;
}

void SceneRenderer::prepare(const FilterMode& mode) {
  if (mode.needsMipChain() && !resources_.plan().mip_chain)
    throw InputError("filter mode '" + mode.name + "' needs a mip chain that this renderer did not build");
  const std::string fragment = fragmentShaderFor(mode);
  // Checked on every prepare: after a hot reload the same name holds the edited module.
  if (mode.traits().declared_by_scene) checkDeclaredFilterModule(shaders_.get(fragment).spirv, mode);
  if (mode.needsSat()) sat_fragments_.insert(fragment);
  samplerFor(mode);
  for (const auto& object : resources_.objects())
    pipelineFor(fragment, object.texture->dimension,
                objectConstants(fragment, object, constantsOf(mode, scene_.sampler)));
}

const SatTable& SceneRenderer::satOf(const ObjectDraw& object) const {
  const SatTable* sat = satFor(object.texture->name);
  if (!sat) throw InputError("texture '" + object.texture->name + "' has no summed-area table");
  return *sat;
}

PassConstants SceneRenderer::objectConstants(const std::string& fragment, const ObjectDraw& object,
                                             PassConstants constants) const {
  if (sat_fragments_.count(fragment)) constants.sat_encoding = uint32_t(satOf(object).encoding);
  return constants;
}

void SceneRenderer::recordDraw(VkCommandBuffer cmd, const FilterMode& mode) {
  recordPass(cmd, fragmentShaderFor(mode), constantsOf(mode, scene_.sampler), samplerFor(mode), PassPush{},
             scene_.background);
}

void SceneRenderer::recordPass(VkCommandBuffer cmd, const std::string& fragment, const PassConstants& constants,
                               const Sampler& sampler, const PassPush& push, const glm::vec4& clear_color) {
  target_.beginRendering(cmd, clear_color);
  recordObjects(cmd, fragment, constants, sampler, push);
  target_.endRendering(cmd);
}

void SceneRenderer::recordObjects(VkCommandBuffer cmd, const std::string& fragment, const PassConstants& constants,
                                  const Sampler& sampler, const PassPush& push) {
  VkDescriptorBufferInfo scene_info{resources_.sceneUniforms().handle(), 0, VK_WHOLE_SIZE};
  VkDescriptorBufferInfo object_info{resources_.objectData().handle(), 0, VK_WHOLE_SIZE};
  const std::vector<ObjectDraw>& objects = resources_.objects();
  for (uint32_t i = 0; i < objects.size(); ++i) {
    const ObjectDraw& object = objects[i];
    const Pipeline& pipeline =
        pipelineFor(fragment, object.texture->dimension, objectConstants(fragment, object, constants));
    pipeline.bind(cmd);
    VkDescriptorImageInfo images[3];
    for (int d = 0; d < 3; ++d) {
      const GpuTexture& t = object.texture->dimension == d + 1 ? *object.texture : resources_.standIn(d + 1);
      images[d] = {sampler.handle(), t.image.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    }
    pipeline.pushDescriptors(cmd,
                             {writeBuffer(BINDING_SCENE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &scene_info),
                              writeBuffer(BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &object_info),
                              writeImage(BINDING_TEXTURE_1D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[0]),
                              writeImage(BINDING_TEXTURE_2D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[1]),
                              writeImage(BINDING_TEXTURE_3D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[2])});
    PassPush block = push.forObject(i);
    if (sat_fragments_.count(fragment)) {
      // The `sat` mode reads this object's table by device address (DrawPush param0, param1).
      const VkDeviceAddress address = satOf(object).address();
      gpu::DrawPush draw{i, uint32_t(address), uint32_t(address >> 32), 0};
      block = PassPush(draw);
    }
    pipeline.pushConstants(cmd, block.data(), uint32_t(block.size()));
    VkDeviceSize offset = 0;
    VkBuffer vertex_buffer = resources_.vertices().handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &offset);
    vkCmdBindIndexBuffer(cmd, resources_.indices().handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, object.index_count, 1, object.first_index, object.vertex_offset, 0);
  }
}

RenderedImage SceneRenderer::render(const FilterMode& mode) {
  prepare(mode);
  // A scene's own filter is untrusted code: its draw has a time limit.
  const std::string untrusted = mode.traits().declared_by_scene ? "the draw of filter mode '" + mode.name + "'" : "";
  return target_.renderTimed([&](VkCommandBuffer cmd) { recordDraw(cmd, mode); }, untrusted);
}

RenderedImage SceneRenderer::renderShader(const std::string& fragment, const PassConstants& constants,
                                          const PassPush& push, const std::optional<glm::vec4>& background) {
  return renderShader(std::vector<ShaderPass>{{fragment, constants, std::nullopt}}, push, background);
}

RenderedImage SceneRenderer::renderShader(const std::vector<ShaderPass>& passes, const PassPush& push,
                                          const std::optional<glm::vec4>& background) {
  const Sampler& sampler = samplerFor(*parseFilterMode("nearest"));  // the shader fetches texels itself
  for (const ShaderPass& pass : passes)
    for (const auto& object : resources_.objects())
      pipelineFor(pass.fragment, object.texture->dimension, objectConstants(pass.fragment, object, pass.constants));
  const glm::vec4 clear_color = background.value_or(scene_.background);
  const VkRect2D whole{{0, 0}, {target_.width(), target_.height()}};
  return target_.renderTimed([&](VkCommandBuffer cmd) {
    target_.beginRendering(cmd, clear_color);
    for (const ShaderPass& pass : passes) {
      const VkRect2D scissor = pass.scissor.value_or(whole);
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      recordObjects(cmd, pass.fragment, pass.constants, sampler, push);
    }
    target_.endRendering(cmd);
  });
}

size_t SceneRenderer::dropPipelinesUsing(const std::set<std::string>& shaders) {
  size_t dropped = 0;
  bool vertex_changed = shaders.count(kVertexShader) != 0;
  for (auto it = pipelines_.begin(); it != pipelines_.end();) {
    if (vertex_changed || shaders.count(std::get<0>(it->first))) {
      it = pipelines_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

std::set<std::string> SceneRenderer::pipelineShaders() const {
  std::set<std::string> result;
  for (const auto& [key, pipeline] : pipelines_) result.insert(std::get<0>(key));
  if (!result.empty()) result.insert(kVertexShader);
  return result;
}

}  // namespace tf
