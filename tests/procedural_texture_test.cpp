// GPU-generated procedural textures against their CPU twin, texel by texel.
#include <gtest/gtest.h>

#include <cstring>

#include "core/color.h"
#include "texture/gpu_texture.h"
#include "texture/procedural_reference.h"
#include "texture/texel_format.h"
#include "vk/image_readback.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

class ProceduralTextureTest : public VulkanTest {
 protected:
  // Max difference between the GPU texels (decoded to linear) and the CPU reference, measured
  // in the encoded domain (8-bit steps for RGBA8, absolute for float).
  double maxError(const TextureDesc& desc) {
    GpuTexture texture = buildTexture(device(), shaders(), desc, {}, "textures." + desc.name, nullptr);
    auto bytes = readImageLevel(device(), texture.image, 0, bytesPerTexel(desc.format));
    auto reference = proceduralReference(desc);
    EXPECT_EQ(reference.size() * bytesPerTexel(desc.format), bytes.size());
    double worst = 0;
    for (size_t i = 0; i < reference.size(); ++i)
      for (int c = 0; c < 4; ++c) {
        double want = reference[i][c], got = 0;
        if (desc.format == TexelFormat::Rgba8) {
          got = bytes[i * 4 + c];
          if (desc.color_space == ColorSpace::Srgb && c < 3) want = linearToSrgb(want);
          want *= 255.0;
        } else {
          float f;
          std::memcpy(&f, &bytes[i * 16 + c * 4], 4);
          got = f;
        }
        worst = std::max(worst, std::abs(got - want));
      }
    return worst;
  }

  static TextureDesc desc(ProceduralPattern pattern, std::array<uint32_t, 3> size, int dim, TexelFormat format,
                          ColorSpace space = ColorSpace::Linear) {
    TextureDesc d;
    d.name = "t";
    d.dimension = dim;
    d.size = size;
    d.format = format;
    d.color_space = space;
    d.procedural.pattern = pattern;
    d.procedural.color_a = {0.9f, 0.6f, 0.3f, 1.0f};
    d.procedural.color_b = {0.05f, 0.1f, 0.2f, 1.0f};
    d.procedural.cells = 3;
    d.procedural.stops = {{0.0f, {0, 0, 0, 1}}, {0.3f, {1, 0, 0, 1}}, {1.0f, {1, 1, 1, 1}}};
    return d;
  }
};

TEST_F(ProceduralTextureTest, EightBitPatternsRoundToTheNearestStep) {
  for (auto pattern : {ProceduralPattern::Checkerboard, ProceduralPattern::GridLines, ProceduralPattern::ZonePlate,
                       ProceduralPattern::ValueNoise}) {
    SCOPED_TRACE(int(pattern));
    for (auto space : {ColorSpace::Linear, ColorSpace::Srgb})
      EXPECT_LE(maxError(desc(pattern, {67, 45, 1}, 2, TexelFormat::Rgba8, space)), 0.5 + 1e-3);
  }
}

TEST_F(ProceduralTextureTest, FloatPatternsMatchToSinglePrecision) {
  EXPECT_LT(maxError(desc(ProceduralPattern::ZonePlate, {128, 128, 1}, 2, TexelFormat::Rgba32F)), 1e-5);
  EXPECT_LT(maxError(desc(ProceduralPattern::ValueNoise, {33, 17, 9}, 3, TexelFormat::Rgba32F)), 1e-5);
  EXPECT_LT(maxError(desc(ProceduralPattern::Ramp, {100, 1, 1}, 1, TexelFormat::Rgba32F)), 1e-5);
  EXPECT_LT(maxError(desc(ProceduralPattern::Checkerboard, {9, 10, 11}, 3, TexelFormat::Rgba32F)), 1e-7);
}

TEST_F(ProceduralTextureTest, ReferenceIsNotTrivial) {
  // Guards the comparison above: the reference really varies and the noise differs by seed.
  auto a = proceduralReference(desc(ProceduralPattern::ValueNoise, {16, 16, 1}, 2, TexelFormat::Rgba32F));
  TextureDesc other = desc(ProceduralPattern::ValueNoise, {16, 16, 1}, 2, TexelFormat::Rgba32F);
  other.procedural.seed = 7;
  auto b = proceduralReference(other);
  double diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff = std::max(diff, std::abs(a[i].r - b[i].r));
  EXPECT_GT(diff, 0.1);
}

}  // namespace
}  // namespace tf::test
