// The scene's textures, tables, geometry and uniforms on the device (see scene_resources.h).
#include "render/scene_resources.h"

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "render/camera.h"
#include "render/device_fit.h"
#include "render/mesh.h"
#include "shared_types.h"
#include "texture/open_image_files.h"
#include "vk/device.h"
#include "vk/shader_library.h"

namespace tf {

namespace {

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
Buffer uploadBuffer(const Device& device, const std::vector<T>& data, VkBufferUsageFlags usage,
                    const std::string& name) {
  Buffer buffer(device, data.size() * sizeof(T), usage, true, name);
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

SceneResources::SceneResources(const Device& device, ShaderLibrary& shaders, const SceneDesc& scene,
                               const ResourcePlan& plan, bool rebuild_mips)
    : device_(device), shaders_(shaders), plan_(plan) {
  buildTextures(scene, rebuild_mips);
  if (plan_.sat) buildSummedAreaTables();
  createStandIns();
  uploadGeometry(scene);
  scene_uniforms_ =
      Buffer(device, sizeof(gpu::SceneUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, "scene uniforms");
  updateSceneUniforms(scene);
}

// Only the textures an object uses are built, after the whole scene is checked against the
// device's limits: a scene past them is bad input naming its field, before anything is allocated.
void SceneResources::buildTextures(const SceneDesc& scene, bool rebuild_mips) {
  // The decoders that read the image files' headers wait in `files` to decode them below.
  OpenImageFiles files;
  checkSceneFitsDevice(scene, deviceCapacity(device_), plan_.mip_chain, plan_.sat, &files);
  TextureBuildOptions options;
  options.mip_chain = plan_.mip_chain;
  options.rebuild_mips = rebuild_mips;
  options.files = &files;
  for (const auto& object : scene.objects) {
    const std::string& name = object.texture;
    if (textures_.count(name)) continue;
    const TextureDesc& desc = scene.textures.at(name);
    try {
      textures_.emplace(name, buildTexture(device_, shaders_, desc, options, "textures." + name, &build_records_));
    } catch (const ShaderCompileError&) {
      throw;  // names its shader file and line
    } catch (const InputError& e) {
      // The image and the field are named; the scene is named too, as several scenes may share an image.
      throw InputError(scene.file.string() + ": " + e.what());
    }
  }
}

// One table per texture an object uses; buildSat rejects a 1D/3D texture, naming it.
void SceneResources::buildSummedAreaTables() {
  sat_pipelines_ = std::make_unique<SatPipelines>(device_, shaders_);
  for (const auto& [name, texture] : textures_)
    sats_.emplace(name, buildSat(*sat_pipelines_, texture, SatBuildOptions{}, &build_records_));
}

const SatTable* SceneResources::satFor(const std::string& texture) const {
  auto it = sats_.find(texture);
  return it == sats_.end() ? nullptr : &it->second;
}

void SceneResources::createStandIns() {
  const VkImageType types[3] = {VK_IMAGE_TYPE_1D, VK_IMAGE_TYPE_2D, VK_IMAGE_TYPE_3D};
  for (int d = 0; d < 3; ++d) {
    ImageDesc desc;
    desc.type = types[d];
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.name = "unused " + std::to_string(d + 1) + "D texture slot";
    stand_ins_[d].dimension = d + 1;
    stand_ins_[d].image = Image(device_, desc);
  }
  device_.submitAndWait([&](VkCommandBuffer cmd) {
    for (auto& stand_in : stand_ins_) {
      imageBarrier(cmd, {stand_in.image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
      VkClearColorValue black{};
      VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      vkCmdClearColorImage(cmd, stand_in.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
      imageBarrier(
          cmd, {stand_in.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    }
  });
}

void SceneResources::uploadGeometry(const SceneDesc& scene) {
  std::vector<gpu::ObjectData> object_data;
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (const auto& desc : scene.objects) {
    Mesh mesh = buildShapeMesh(desc);
    ObjectDraw object;
    object.vertex_offset = static_cast<int32_t>(vertices.size());
    object.first_index = static_cast<uint32_t>(indices.size());
    object.index_count = static_cast<uint32_t>(mesh.indices.size());
    object.texture = &textures_.at(desc.texture);
    vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    objects_.push_back(object);
    gpu::ObjectData data{};
    data.model = objectToWorld(desc.transform);
    data.normal_matrix = glm::mat4(normalToWorld(data.model));
    data.uv_scale = glm::vec4(desc.uv_scale, 0.0f);
    data.uv_offset = glm::vec4(reducedOffset(desc.uv_offset, scene.sampler), 0.0f);
    object_data.push_back(data);
  }
  object_data_ = uploadBuffer(device_, object_data, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "scene object data");
  vertices_ = uploadBuffer(device_, vertices, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "scene vertices");
  indices_ = uploadBuffer(device_, indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "scene indices");
}

void SceneResources::updateSceneUniforms(const SceneDesc& scene) {
  gpu::SceneUniforms uniforms{};
  uniforms.view_proj = viewProjection(scene.camera, scene.width, scene.height);
  uniforms.light_direction = glm::vec4(glm::normalize(scene.shading.light_direction), 0.0f);
  uniforms.light_color_ambient = glm::vec4(scene.shading.light_color, scene.shading.ambient);
  uniforms.lod = {scene.sampler.lod_bias, scene.sampler.min_lod, scene.sampler.max_lod, 0.0f};
  uniforms.viewport = {float(scene.width), float(scene.height), 0.0f, 0.0f};
  uniforms.border_color = borderColor(scene.sampler.border_color);
  std::memcpy(scene_uniforms_.mapped(), &uniforms, sizeof(uniforms));
}

}  // namespace tf
