// The SPIR-V reflector (vk/spirv_reflect) against the bindings, descriptor types and push
// constant sizes the tree's shaders declare, read from the build's SPIR-V through the shader
// library; and its errors for modules it cannot turn into a push-descriptor layout.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include <unistd.h>

#include "core/errors.h"
#include "mip_types.h"
#include "reference_types.h"
#include "sat_types.h"
#include "shared_types.h"
#include "view_types.h"
#include "vk/shader_library.h"
#include "vk/spirv_reflect.h"

namespace tf::test {
namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;

class SpirvReflectTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { shaders_ = std::make_unique<ShaderLibrary>(defaultShaderDir()); }
  static void TearDownTestSuite() { shaders_.reset(); }
  static PipelineLayoutDesc reflect(const std::string& shader) {
    return reflectLayout(shaders_->get(shader).spirv, shader);
  }
  static inline std::unique_ptr<ShaderLibrary> shaders_;
};

TEST_F(SpirvReflectTest, SceneVertexAndFilterFragmentMergeTheirStages) {
  const PipelineLayoutDesc vert = reflect("scene.vert");
  const PipelineLayoutDesc frag = reflect("filters/hardware.frag");
  const PipelineLayoutDesc merged = mergeLayouts(vert, frag, "scene.vert + filters/hardware.frag");
  // The object block is a storage buffer (std430 `buffer`), the scene block a uniform buffer.
  const std::vector<DescriptorBinding> expected = {
      {BINDING_SCENE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kVertex | kFragment, 1},
      {BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kVertex | kFragment, 1},
      {BINDING_TEXTURE_1D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment, 1},
      {BINDING_TEXTURE_2D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment, 1},
      {BINDING_TEXTURE_3D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment, 1}};
  EXPECT_EQ(merged.bindings, expected);
  EXPECT_EQ(merged.push_constant_size, sizeof(gpu::DrawPush));
  EXPECT_EQ(merged.push_constant_stages, kVertex | kFragment);
  EXPECT_EQ(vert.bindings.size(), 2u);  // the vertex stage declares no textures
}

// The reference pass declares its own push block (SCENE_PUSH_TYPE): the layout covers it, in both
// stages, as scene.vert reads its first member.
TEST_F(SpirvReflectTest, ReferencePassPushesItsOwnBlock) {
  for (const char* fragment : {"eval/reference.frag", "eval/reference_rows.frag"}) {
    SCOPED_TRACE(fragment);
    const PipelineLayoutDesc merged =
        mergeLayouts(reflect("scene.vert"), reflect(fragment), std::string("scene.vert + ") + fragment);
    EXPECT_EQ(reflect(fragment).push_constant_size, sizeof(gpu::ReferencePush));
    EXPECT_EQ(merged.push_constant_size, sizeof(gpu::ReferencePush));
    EXPECT_GT(sizeof(gpu::ReferencePush), sizeof(gpu::DrawPush));
    EXPECT_EQ(merged.push_constant_stages, kVertex | kFragment);
  }
}

TEST_F(SpirvReflectTest, MipDownsampleReadsATexelBufferAndWritesAStorageBuffer) {
  const PipelineLayoutDesc layout = reflect("texture/mip_downsample.comp");
  const std::vector<DescriptorBinding> expected = {
      {MIP_BINDING_SRC, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kCompute, 1},
      {MIP_BINDING_DST, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kCompute, 1}};
  EXPECT_EQ(layout.bindings, expected);
  EXPECT_EQ(layout.push_constant_size, sizeof(gpu::MipPush));
  EXPECT_EQ(layout.push_constant_stages, kCompute);
}

TEST_F(SpirvReflectTest, ComposeHasStorageImagesAndStorageBuffers) {
  const PipelineLayoutDesc layout = reflect("view/compose.comp");
  const std::vector<DescriptorBinding> expected = {
      {COMPOSE_BINDING_CUSTOM, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kCompute, 1},
      {COMPOSE_BINDING_HARDWARE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kCompute, 1},
      {COMPOSE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, kCompute, 1},
      {COMPOSE_BINDING_GLYPHS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kCompute, 1},
      {COMPOSE_BINDING_TEXT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kCompute, 1}};
  EXPECT_EQ(layout.bindings, expected);
  EXPECT_EQ(layout.push_constant_size, sizeof(gpu::ComposePush));
}

TEST_F(SpirvReflectTest, SatRowsSamplesATextureAndPushesBufferAddresses) {
  const PipelineLayoutDesc layout = reflect("texture/sat_rows.comp");
  const std::vector<DescriptorBinding> expected = {{0, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, kCompute, 1}};
  EXPECT_EQ(layout.bindings, expected);
  // The push block holds buffer addresses as (low, high) word pairs.
  EXPECT_EQ(layout.push_constant_size, sizeof(gpu::SatBuildPush));
}

TEST_F(SpirvReflectTest, ProceduralWritesAndReadsStorageBuffers) {
  const PipelineLayoutDesc layout = reflect("texture/procedural.comp");
  const std::vector<DescriptorBinding> expected = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kCompute, 1},
                                                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kCompute, 1}};
  EXPECT_EQ(layout.bindings, expected);
  EXPECT_EQ(layout.push_constant_size, sizeof(gpu::ProceduralPush));
}

TEST_F(SpirvReflectTest, RejectsWordsThatAreNotSpirv) {
  EXPECT_THROW(reflectLayout({1, 2, 3, 4, 5, 6}, "junk.comp"), InputError);
  std::vector<uint32_t> truncated = shaders_->get("view/compose.comp").spirv;
  truncated.resize(truncated.size() / 2);
  truncated.push_back(0xffff0000u | 59);  // an OpVariable claiming 65535 words
  EXPECT_THROW(reflectLayout(truncated, "view/compose.comp"), InputError);
}

// A shader of its own: descriptor arrays, a matrix in the push block, a second set.
class SpirvReflectCompiledTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("texfilter_reflect_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_ / "include");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::vector<uint32_t> compile(const std::string& name, const std::string& source) {
    std::ofstream(dir_ / name) << source;
    return ShaderCompiler(dir_).compile(name).spirv;
  }
  std::filesystem::path dir_;
};

TEST_F(SpirvReflectCompiledTest, ArraysMatricesAndUniformBlocks) {
  const auto spirv = compile("a.frag", R"(#version 460
layout(set = 0, binding = 1) uniform sampler2D combined[2];
layout(set = 0, binding = 2) uniform texture2D textures[4];
layout(set = 0, binding = 3) uniform sampler shared_sampler;
layout(set = 0, binding = 5, rgba8) uniform writeonly imageBuffer texels;
layout(set = 0, binding = 6) uniform samplerBuffer lookup;
layout(std140, set = 0, binding = 7) uniform Params { vec4 tint; } params;
layout(push_constant) uniform Push { vec4 a; mat4 m; float tail[3]; } pc;
layout(location = 0) out vec4 color;
void main() {
  imageStore(texels, 0, vec4(1));
  color = texture(sampler2D(textures[1], shared_sampler), vec2(0)) * texture(combined[1], vec2(0)) *
          texelFetch(lookup, 0) * params.tint * pc.m[0] * pc.tail[2];
}
)");
  const PipelineLayoutDesc layout = reflectLayout(spirv, "a.frag");
  const std::vector<DescriptorBinding> expected = {{1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kFragment, 2},
                                                   {2, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, kFragment, 4},
                                                   {3, VK_DESCRIPTOR_TYPE_SAMPLER, kFragment, 1},
                                                   {5, VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER, kFragment, 1},
                                                   {6, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, kFragment, 1},
                                                   {7, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kFragment, 1}};
  EXPECT_EQ(layout.bindings, expected);
  // std430 push block: vec4 at 0, mat4 at 16 (64 bytes), float[3] at 80 with stride 4.
  EXPECT_EQ(layout.push_constant_size, 92u);
}

TEST_F(SpirvReflectCompiledTest, RejectsASecondDescriptorSetNamingTheShader) {
  const auto spirv = compile("b.comp", R"(#version 460
layout(local_size_x = 1) in;
layout(std430, set = 1, binding = 0) buffer B { uint v[]; };
void main() { v[0] = 1; }
)");
  try {
    reflectLayout(spirv, "b.comp");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.comp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("set 1"), std::string::npos) << e.what();
  }
}

TEST_F(SpirvReflectCompiledTest, MergeRejectsABindingOfTwoTypes) {
  const auto a = compile("c.comp", R"(#version 460
layout(local_size_x = 1) in;
layout(std430, set = 0, binding = 0) buffer B { uint v[]; };
void main() { v[0] = 1; }
)");
  const auto b = compile("d.comp", R"(#version 460
layout(local_size_x = 1) in;
layout(std140, set = 0, binding = 0) uniform U { uvec4 u; };
layout(std430, set = 0, binding = 1) buffer B { uint v[]; };
void main() { v[0] = u.x; }
)");
  EXPECT_THROW(mergeLayouts(reflectLayout(a, "c.comp"), reflectLayout(b, "d.comp"), "c + d"), InputError);
}

}  // namespace
}  // namespace tf::test
