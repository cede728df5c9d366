// What a scene's draws read, built once per renderer: the textures its objects use (with mip
// chains and summed-area tables where its filter modes need them), 1x1 stand-ins for the texture
// slots a pipeline's dimension leaves unused, every object's geometry in one vertex and one index
// buffer, the per-object data and the scene uniforms.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene/filter_registry.h"
#include "scene/scene.h"
#include "texture/gpu_texture.h"
#include "texture/sat_builder.h"
#include "vk/resources.h"

namespace tf {

class Device;
class ShaderLibrary;

// What a set of filter modes needs built for the scene's textures.
struct ResourcePlan {
  bool mip_chain = false;
  bool sat = false;
};
ResourcePlan planResources(const std::vector<FilterMode>& modes);

// One object's draw: its range of the shared geometry buffers and its texture.
struct ObjectDraw {
  int32_t vertex_offset = 0;  // into vertices() (vertexOffset of the draw)
  uint32_t first_index = 0;   // into indices()
  uint32_t index_count = 0;
  const GpuTexture* texture = nullptr;
};

class SceneResources {
 public:
  // Checks the scene against the device's limits first (bad input names its field), then builds.
  // rebuild_mips: build mip chains on the device even for files that store their own levels.
  SceneResources(const Device& device, ShaderLibrary& shaders, const SceneDesc& scene, const ResourcePlan& plan,
                 bool rebuild_mips);
  SceneResources(const SceneResources&) = delete;
  SceneResources& operator=(const SceneResources&) = delete;

  const ResourcePlan& plan() const { return plan_; }
  const std::vector<ObjectDraw>& objects() const { return objects_; }
  // The summed-area table of `texture` (a scene texture name); nullptr unless the plan has SATs.
  const SatTable* satFor(const std::string& texture) const;
  // The 1x1 texture bound to the slot of `dimension` (1, 2, 3) when an object's texture is not.
  const GpuTexture& standIn(int dimension) const { return stand_ins_[dimension - 1]; }
  const Buffer& vertices() const { return vertices_; }
  const Buffer& indices() const { return indices_; }
  const Buffer& objectData() const { return object_data_; }
  const Buffer& sceneUniforms() const { return scene_uniforms_; }
  // Writes the camera, shading, level-of-detail and border state of `scene` to the uniforms.
  void updateSceneUniforms(const SceneDesc& scene);
  const std::vector<BuildRecord>& buildRecords() const { return build_records_; }

 private:
  void buildTextures(const SceneDesc& scene, bool rebuild_mips);
  void buildSummedAreaTables();
  void createStandIns();
  void uploadGeometry(const SceneDesc& scene);

  const Device& device_;
  ShaderLibrary& shaders_;
  ResourcePlan plan_;
  std::map<std::string, GpuTexture> textures_;
  std::unique_ptr<SatPipelines> sat_pipelines_;
  std::map<std::string, SatTable> sats_;  // plan_.sat: one per texture in textures_
  GpuTexture stand_ins_[3];
  std::vector<ObjectDraw> objects_;
  // Every object's vertices and indices in one buffer each: two allocations whatever the number
  // of objects (maxMemoryAllocationCount may be as low as 4096, the scene's object limit).
  Buffer vertices_;
  Buffer indices_;
  Buffer object_data_;
  Buffer scene_uniforms_;
  std::vector<BuildRecord> build_records_;
};

}  // namespace tf
