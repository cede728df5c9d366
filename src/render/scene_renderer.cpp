// Offscreen scene rendering with dynamic rendering into an RGBA32F target.
#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>

#include "core/errors.h"
#include "render/camera.h"
#include "render/device_fit.h"
#include "render/sampler_factory.h"
#include "sat_types.h"
#include "shared_types.h"
#include "texture/open_image_files.h"
#include "vk/device.h"
#include "vk/shader_library.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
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

glm::vec4 borderColor(BorderColor color) {
  switch (color) {
    case BorderColor::TransparentBlack: return {0, 0, 0, 0};
    case BorderColor::OpaqueBlack: return {0, 0, 0, 1};
    case BorderColor::OpaqueWhite: return {1, 1, 1, 1};
  }
  return {0, 0, 0, 1};
}

// Keeps texture coordinates near the origin before wrapping: an offset of 1e5 periods would
// leave fp32 coordinates with a few bits of fraction. Periodic wraps lose nothing by reducing
// the offset by whole periods (1 for repeat, 2 for mirrored repeat), done here in double.
glm::vec3 reducedOffset(glm::vec3 offset, const SamplerDesc& sampler) {
  for (int axis = 0; axis < 3; ++axis) {
    double period = sampler.wrap[axis] == WrapMode::Repeat           ? 1.0
                    : sampler.wrap[axis] == WrapMode::MirroredRepeat ? 2.0
                                                                     : 0.0;
    if (period > 0) {
      double o = offset[axis];
      offset[axis] = float(o - std::floor(o / period) * period);
    }
  }
  return offset;
}

template <class T>
Buffer uploadBuffer(const Device& device, const std::vector<T>& data, VkBufferUsageFlags usage) {
  Buffer buffer(device, data.size() * sizeof(T), usage, true);
  std::memcpy(buffer.mapped(), data.data(), data.size() * sizeof(T));
  return buffer;
}

}  // namespace

ResourcePlan planResources(const std::vector<FilterMode>& modes) {
  ResourcePlan plan;
  for (const auto& mode : modes) {
    plan.mip_chain = plan.mip_chain || mode.needsMipChain();
    plan.sat = plan.sat || mode.needsSat();
  }
  return plan;
}

SceneRenderer::SceneRenderer(const Device& device, ShaderLibrary& shaders, const SceneDesc& scene,
                             const std::vector<FilterMode>& modes, bool rebuild_mips)
    : device_(device), shaders_(shaders), scene_(scene), plan_(planResources(modes)) {
  if (float clamped = clampedLodBias(scene_.sampler.lod_bias); clamped != scene_.sampler.lod_bias) {
    std::cerr << "texfilter: warning: " << scene_.file.string() << ": sampler.lod_bias " << scene_.sampler.lod_bias
              << " is beyond this device's maxSamplerLodBias (" << device_.properties().limits.maxSamplerLodBias
              << "); using " << clamped << "\n";
    scene_.sampler.lod_bias = clamped;
  }
  for (const auto& mode : modes)
    if (mode.twoDimensionalOnly())
      for (const auto& object : scene_.objects)
        if (scene_.textures.at(object.texture).dimension != 2)
          throw InputError(scene_.file.string() + ": filters: '" + mode.name +
                           "' filters 2D textures only, but texture '" + object.texture + "' is " +
                           std::to_string(scene_.textures.at(object.texture).dimension) + "D");
  for (const auto& mode : modes)
    if (mode.traits().sampler.anisotropic && !device.features().samplerAnisotropy)
      throw DeviceError(device.name() + " does not support samplerAnisotropy, needed by " + mode.name +
                        "; lavapipe (apt-get install mesa-vulkan-drivers) supports it");
  // Before anything is allocated: a scene past the device's limits is bad input naming its field.
  // The decoders that read the image files' headers wait in `files` to decode them below.
  OpenImageFiles files;
  checkSceneFitsDevice(scene_, deviceCapacity(device), plan_.mip_chain, plan_.sat, &files);
  // Only the textures an object uses are built.
  TextureBuildOptions options;
  options.mip_chain = plan_.mip_chain;
  options.rebuild_mips = rebuild_mips;
  options.files = &files;
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    const std::string& name = scene_.objects[i].texture;
    if (textures_.count(name)) continue;
    const TextureDesc& desc = scene_.textures.at(name);
    try {
      textures_.emplace(name, buildTexture(device, shaders, desc, options, "textures." + name, &build_records_));
    } catch (const ShaderCompileError&) {
      throw;  // names its shader file and line
    } catch (const InputError& e) {
      // The image and the field are named; the scene is named too, as several scenes may share an image.
      throw InputError(scene_.file.string() + ": " + e.what());
    }
  }
  if (plan_.sat) buildSummedAreaTables();
  createDummyTextures();

  std::vector<gpu::ObjectData> object_data;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (const auto& object : scene_.objects) {
    Mesh mesh = buildShapeMesh(object);
    ObjectBuffers buffers;
    buffers.vertex_offset = static_cast<int32_t>(vertices.size());
    buffers.first_index = static_cast<uint32_t>(indices.size());
    buffers.index_count = static_cast<uint32_t>(mesh.indices.size());
    vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    buffers.texture = &textures_.at(object.texture);
    objects_.push_back(std::move(buffers));
    gpu::ObjectData data{};
    data.model = objectToWorld(object.transform);
    data.normal_matrix = glm::mat4(normalToWorld(data.model));
    data.uv_scale = glm::vec4(object.uv_scale, 0.0f);
    data.uv_offset = glm::vec4(reducedOffset(object.uv_offset, scene_.sampler), 0.0f);
    object_data.push_back(data);
  }
  object_data_ = uploadBuffer(device, object_data, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  vertices_ = uploadBuffer(device, vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  indices_ = uploadBuffer(device, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);

  scene_uniforms_ =
      Buffer(device, sizeof(gpu::SceneUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, "scene uniforms");
  updateSceneUniforms();

  createTargets();
  VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  query_info.queryCount = 2;
  VK_CHECK(vkCreateQueryPool(device.device(), &query_info, nullptr, &queries_));
}

SceneRenderer::~SceneRenderer() {
  if (queries_) vkDestroyQueryPool(device_.device(), queries_, nullptr);
}

void SceneRenderer::updateSceneUniforms() {
  gpu::SceneUniforms uniforms{};
  uniforms.view_proj = viewProjection(scene_.camera, scene_.width, scene_.height);
  uniforms.light_direction = glm::vec4(glm::normalize(scene_.shading.light_direction), 0.0f);
  uniforms.light_color_ambient = glm::vec4(scene_.shading.light_color, scene_.shading.ambient);
  uniforms.lod = {scene_.sampler.lod_bias, scene_.sampler.min_lod, scene_.sampler.max_lod, 0.0f};
  uniforms.viewport = {float(scene_.width), float(scene_.height), 0.0f, 0.0f};
  uniforms.border_color = borderColor(scene_.sampler.border_color);
  std::memcpy(scene_uniforms_.mapped(), &uniforms, sizeof(uniforms));
}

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

// One table per texture an object uses; buildSat rejects a 1D/3D texture, naming it.
void SceneRenderer::buildSummedAreaTables() {
  sat_pipelines_ = std::make_unique<SatPipelines>(device_, shaders_);
  for (const auto& [name, texture] : textures_)
    sats_.emplace(name, buildSat(*sat_pipelines_, texture, SatBuildOptions{}, &build_records_));
}

const SatTable* SceneRenderer::satFor(const std::string& texture) const {
  auto it = sats_.find(texture);
  return it == sats_.end() ? nullptr : &it->second;
}

void SceneRenderer::createDummyTextures() {
  // 1x1 images bound to the texture slots a pipeline's dimension does not use.
  const VkImageType types[3] = {VK_IMAGE_TYPE_1D, VK_IMAGE_TYPE_2D, VK_IMAGE_TYPE_3D};
  for (int d = 0; d < 3; ++d) {
    ImageDesc desc;
    desc.type = types[d];
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    dummy_[d].dimension = d + 1;
    dummy_[d].image = Image(device_, desc);
  }
  device_.submitAndWait([&](VkCommandBuffer cmd) {
    for (auto& dummy : dummy_) {
      imageBarrier(cmd, {dummy.image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
      VkClearColorValue black{};
      VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      vkCmdClearColorImage(cmd, dummy.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
      imageBarrier(
          cmd, {dummy.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    }
  });
}

void SceneRenderer::createTargets() {
  ImageDesc color;
  color.format = kColorFormat;
  color.extent = {scene_.width, scene_.height, 1};
  color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  color.name = "scene colour target";
  color_ = Image(device_, color);
  ImageDesc depth;
  depth.format = kDepthFormat;
  depth.extent = color.extent;
  depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  depth.name = "scene depth target";
  depth_ = Image(device_, depth);
  readback_ = Buffer(device_, VkDeviceSize(scene_.width) * scene_.height * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                     "scene readback");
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
  desc.color_format = kColorFormat;
  desc.depth_format = kDepthFormat;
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
  if (mode.needsMipChain() && !plan_.mip_chain)
    throw InputError("filter mode '" + mode.name + "' needs a mip chain that this renderer did not build");
  const std::string fragment = fragmentShaderFor(mode);
  if (mode.needsSat()) sat_fragments_.insert(fragment);
  samplerFor(mode);
  for (const auto& object : objects_)
    pipelineFor(fragment, object.texture->dimension,
                objectConstants(fragment, object, constantsOf(mode, scene_.sampler)));
}

const SatTable& SceneRenderer::satOf(const ObjectBuffers& object) const {
  const SatTable* sat = satFor(object.texture->name);
  if (!sat) throw InputError("texture '" + object.texture->name + "' has no summed-area table");
  return *sat;
}

PassConstants SceneRenderer::objectConstants(const std::string& fragment, const ObjectBuffers& object,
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
  imageBarrier(cmd, {color_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
  imageBarrier(cmd, {depth_.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                     VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, 0,
                     1, VK_IMAGE_ASPECT_DEPTH_BIT});
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = color_.view();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  std::memcpy(color.clearValue.color.float32, &clear_color, sizeof(float) * 4);
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = depth_.view();
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {scene_.width, scene_.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;

  vkCmdBeginRendering(cmd, &rendering);
  VkViewport viewport{0, float(scene_.height), float(scene_.width), -float(scene_.height), 0, 1};
  VkRect2D scissor{{0, 0}, {scene_.width, scene_.height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  VkDescriptorBufferInfo scene_info{scene_uniforms_.handle(), 0, VK_WHOLE_SIZE};
  VkDescriptorBufferInfo object_info{object_data_.handle(), 0, VK_WHOLE_SIZE};
  for (uint32_t i = 0; i < objects_.size(); ++i) {
    const ObjectBuffers& object = objects_[i];
    const Pipeline& pipeline =
        pipelineFor(fragment, object.texture->dimension, objectConstants(fragment, object, constants));
    pipeline.bind(cmd);
    VkDescriptorImageInfo images[3];
    for (int d = 0; d < 3; ++d) {
      const GpuTexture& t = object.texture->dimension == d + 1 ? *object.texture : dummy_[d];
      images[d] = {sampler.handle(), t.image.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    }
    pipeline.pushDescriptors(cmd,
                             {writeBuffer(BINDING_SCENE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &scene_info),
                              writeBuffer(BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &object_info),
                              writeImage(BINDING_TEXTURE_1D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[0]),
                              writeImage(BINDING_TEXTURE_2D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[1]),
                              writeImage(BINDING_TEXTURE_3D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &images[2])});
    std::vector<std::byte> block = push.forObject(i);
    if (sat_fragments_.count(fragment)) {
      // The `sat` mode reads this object's table by device address (DrawPush param0, param1).
      const VkDeviceAddress address = satOf(object).address();
      gpu::DrawPush draw{i, uint32_t(address), uint32_t(address >> 32), 0};
      block = PassPush(draw).forObject(i);
    }
    pipeline.pushConstants(cmd, block.data(), uint32_t(block.size()));
    VkDeviceSize offset = 0;
    VkBuffer vertex_buffer = vertices_.handle();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &offset);
    vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, object.index_count, 1, object.first_index, object.vertex_offset, 0);
  }
  vkCmdEndRendering(cmd);
  imageBarrier(cmd, {color_.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                     VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
}

RenderedImage SceneRenderer::render(const FilterMode& mode) {
  prepare(mode);
  // A scene's own filter is untrusted code: its draw has a time limit.
  const std::string untrusted = mode.traits().declared_by_scene ? "the draw of filter mode '" + mode.name + "'" : "";
  return renderPass([&](VkCommandBuffer cmd) { recordDraw(cmd, mode); }, untrusted);
}

RenderedImage SceneRenderer::renderPass(const std::function<void(VkCommandBuffer)>& record,
                                        const std::string& untrusted) {
  RenderedImage result;
  result.width = scene_.width;
  result.height = scene_.height;
  result.wall_ms =
      1e3 * device_.submitAndWaitLimited(
                [&](VkCommandBuffer cmd) {
                  vkCmdResetQueryPool(cmd, queries_, 0, 2);
                  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, queries_, 0);
                  record(cmd);
                  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, queries_, 1);
                  VkBufferImageCopy region{};
                  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                  region.imageExtent = {scene_.width, scene_.height, 1};
                  vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(),
                                         1, &region);
                  bufferBarrier(cmd, readback_.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
                },
                untrusted);
  uint64_t stamps[2] = {0, 0};
  VK_CHECK(vkGetQueryPoolResults(device_.device(), queries_, 0, 2, sizeof(stamps), stamps, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  result.gpu_ms = double(stamps[1] - stamps[0]) * device_.properties().limits.timestampPeriod * 1e-6;
  result.rgba.resize(size_t(scene_.width) * scene_.height * 4);
  std::memcpy(result.rgba.data(), readback_.mapped(), result.rgba.size() * sizeof(float));
  return result;
}

RenderedImage SceneRenderer::renderShader(const std::string& fragment, const PassConstants& constants,
                                          const PassPush& push, const std::optional<glm::vec4>& background) {
  const Sampler& sampler = samplerFor(*parseFilterMode("nearest"));  // the shader fetches texels itself
  for (const auto& object : objects_)
    pipelineFor(fragment, object.texture->dimension, objectConstants(fragment, object, constants));
  const glm::vec4 clear_color = background.value_or(scene_.background);
  return renderPass([&](VkCommandBuffer cmd) { recordPass(cmd, fragment, constants, sampler, push, clear_color); });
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
