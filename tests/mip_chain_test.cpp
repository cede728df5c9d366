// The compute-shader mip chain (texture/mip_chain) against its fp64 CPU twin
// (texture/mip_reference), level by level: odd and non-power-of-two sizes in 1D, 2D and 3D, sRGB
// and linear 8-bit, 16-bit, half and float, levels split into bands; energy conservation,
// saturated texels, a file's own MIP levels, and `texfilter mips`.
//
// Bounds met (measured on lavapipe, Mesa 22.3.6, and asserted below): 8- and 16-bit levels within
// 1 code unit of the reference after encoding; RGBA16F within 1 ulp (of half); RGBA32F within
// kFloatUlps ulp (of float). The reference rounds every level to the storage format before the
// next is made from it, as the device does, so the bounds are per level, not accumulated.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "core/errors.h"
#include "core/half_float.h"
#include "test_util.h"
#include "texture/gpu_texture.h"
#include "texture/mip_reference.h"
#include "texture/texel_format.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

constexpr int64_t kUnormUnits = 1;  // 8- and 16-bit: code units
constexpr int64_t kHalfUlps = 1;
constexpr int64_t kFloatUlps = 4;

TexelImage randomImage(uint32_t w, uint32_t h, uint32_t d, TexelFormat format, uint32_t seed) {
  TexelImage image;
  image.width = w;
  image.height = h;
  image.depth = d;
  image.format = format;
  const size_t channels = size_t(w) * h * d * 4;
  image.bytes.resize(channels * bytesPerTexel(format) / 4);
  std::mt19937 rng(seed);
  if (format == TexelFormat::Rgba8 || format == TexelFormat::Rgba16) {
    for (auto& b : image.bytes) b = uint8_t(rng());
  } else {
    // Above 1, but not negative: with signs mixed, sums that cancel to near 0 make ulps meaningless
    // (MixedSignFloatsStayWithinAnAbsoluteBound covers them).
    std::uniform_real_distribution<float> value(0.0f, 8.0f);
    for (size_t i = 0; i < channels; ++i) {
      float f = value(rng);
      if (format == TexelFormat::Rgba32F) {
        std::memcpy(&image.bytes[i * 4], &f, 4);
      } else {
        uint16_t hf = floatToHalf(f);
        std::memcpy(&image.bytes[i * 2], &hf, 2);
      }
    }
  }
  return image;
}

TexelImage solidImage(uint32_t w, uint32_t h, uint32_t d, TexelFormat format, const std::vector<uint8_t>& texel) {
  TexelImage image;
  image.width = w;
  image.height = h;
  image.depth = d;
  image.format = format;
  for (size_t i = 0; i < size_t(w) * h * d; ++i) image.bytes.insert(image.bytes.end(), texel.begin(), texel.end());
  return image;
}

template <class T>
std::vector<uint8_t> texelBytes(const std::array<T, 4>& v) {
  std::vector<uint8_t> bytes(sizeof(T) * 4);
  std::memcpy(bytes.data(), v.data(), bytes.size());
  return bytes;
}

// Monotonic integer of a float's bits (ulp distance = difference), +0 and -0 alike.
int64_t orderedFloat(uint32_t bits) { return bits & 0x80000000u ? -int64_t(bits & 0x7fffffffu) : int64_t(bits); }
int64_t orderedHalf(uint16_t bits) { return bits & 0x8000u ? -int64_t(bits & 0x7fffu) : int64_t(bits); }

// Largest difference of one channel: code units for 8/16-bit, ulps for half and float.
int64_t maxDifference(const TexelImage& a, const TexelImage& b) {
  EXPECT_EQ(a.bytes.size(), b.bytes.size());
  int64_t worst = 0;
  const size_t channels = std::min(a.bytes.size(), b.bytes.size()) / (bytesPerTexel(a.format) / 4);
  for (size_t i = 0; i < channels; ++i) {
    int64_t x = 0, y = 0;
    switch (a.format) {
      case TexelFormat::Rgba8:
        x = a.bytes[i];
        y = b.bytes[i];
        break;
      case TexelFormat::Rgba16:
      case TexelFormat::Rgba16F: {
        uint16_t u, v;
        std::memcpy(&u, &a.bytes[i * 2], 2);
        std::memcpy(&v, &b.bytes[i * 2], 2);
        x = a.format == TexelFormat::Rgba16 ? u : orderedHalf(u);
        y = a.format == TexelFormat::Rgba16 ? v : orderedHalf(v);
        break;
      }
      case TexelFormat::Rgba32F: {
        uint32_t u, v;
        std::memcpy(&u, &a.bytes[i * 4], 4);
        std::memcpy(&v, &b.bytes[i * 4], 4);
        x = orderedFloat(u);
        y = orderedFloat(v);
        break;
      }
    }
    worst = std::max(worst, std::abs(x - y));
  }
  return worst;
}

int64_t boundFor(TexelFormat format) {
  switch (format) {
    case TexelFormat::Rgba16F: return kHalfUlps;
    case TexelFormat::Rgba32F: return kFloatUlps;
    default: return kUnormUnits;
  }
}

std::string describe(const TexelImage& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" + std::to_string(image.depth) + " " +
         texelFormatName(image.format);
}

class MipChainTest : public VulkanTest {
 protected:
  // Every level of the chain the device builds from `level0`, read back.
  static std::vector<TexelImage> readLevels(const GpuTexture& texture) { return readBackLevels(device(), texture); }

  static std::vector<TexelImage> gpuChain(const TexelImage& level0, ColorSpace color_space, int dimension) {
    HostTexture host;
    host.name = "test";
    host.dimension = dimension;
    host.color_space = color_space;
    host.levels = {level0};
    TextureBuildOptions options;
    options.mip_chain = true;
    GpuTexture texture = uploadTexture(device(), shaders(), host, options, nullptr);
    return readLevels(texture);
  }

  // Builds the chain on the device and compares every level with the reference; returns the
  // largest difference seen (code units or ulps).
  static int64_t checkChain(const TexelImage& level0, ColorSpace color_space, int dimension) {
    SCOPED_TRACE(describe(level0) + (color_space == ColorSpace::Srgb ? " sRGB" : " linear"));
    auto gpu = gpuChain(level0, color_space, dimension);
    auto reference = referenceMipChain(level0, color_space);
    EXPECT_EQ(gpu.size(), reference.size());
    int64_t worst = 0;
    for (size_t l = 0; l < std::min(gpu.size(), reference.size()); ++l) {
      EXPECT_EQ(gpu[l].width, reference[l].width) << "level " << l;
      EXPECT_EQ(gpu[l].height, reference[l].height) << "level " << l;
      EXPECT_EQ(gpu[l].depth, reference[l].depth) << "level " << l;
      int64_t diff = maxDifference(gpu[l], reference[l]);
      EXPECT_LE(diff, boundFor(level0.format)) << "level " << l << " of " << gpu.size();
      worst = std::max(worst, diff);
    }
    return worst;
  }
};

struct Size2D {
  uint32_t w, h;
};

TEST_F(MipChainTest, Rgba8OddAndNonPowerOfTwoSizesMatchTheReference) {
  const Size2D sizes[] = {{1, 1},     {2, 1},    {3, 3},    {5, 7},   {255, 256},
                          {257, 257}, {1000, 3}, {4097, 1}, {1, 129}, {256, 128}};
  int64_t worst = 0;
  uint32_t seed = 1;
  for (const Size2D& s : sizes)
    for (ColorSpace cs : {ColorSpace::Srgb, ColorSpace::Linear})
      worst = std::max(worst, checkChain(randomImage(s.w, s.h, 1, TexelFormat::Rgba8, seed++), cs, 2));
  std::cout << "RGBA8 2D: largest difference from the reference " << worst << " code unit(s)\n";
}

TEST_F(MipChainTest, Rgba8Srgb4096x4096MatchesTheReference) {
  int64_t worst = checkChain(randomImage(4096, 4096, 1, TexelFormat::Rgba8, 4096), ColorSpace::Srgb, 2);
  std::cout << "RGBA8 sRGB 4096x4096: largest difference " << worst << " code unit(s)\n";
}

// Level 0 here is 4099 x 2051 x 16 bytes = 134.5 MB, more than lavapipe's maxStorageBufferRange
// (128 MiB): the first levels are built in bands of rows, each with bindings of its own.
TEST_F(MipChainTest, LevelsLargerThanOneBufferBindingAreBuiltInBands) {
  ASSERT_GT(4099ull * 2051 * 16, uint64_t(device().properties().limits.maxStorageBufferRange));
  int64_t worst = checkChain(randomImage(4099, 2051, 1, TexelFormat::Rgba32F, 99), ColorSpace::Linear, 2);
  std::cout << "RGBA32F 4099x2051 in bands: largest difference " << worst << " ulp\n";
}

TEST_F(MipChainTest, OneDimensionalTexturesMatchTheReference) {
  for (uint32_t n : {1u, 2u, 3u, 1000u, 16384u}) {
    checkChain(randomImage(n, 1, 1, TexelFormat::Rgba8, n), ColorSpace::Srgb, 1);
    checkChain(randomImage(n, 1, 1, TexelFormat::Rgba32F, n + 1), ColorSpace::Linear, 1);
  }
}

TEST_F(MipChainTest, ThreeDimensionalTexturesMatchTheReference) {
  struct Size3D {
    uint32_t w, h, d;
  };
  const Size3D sizes[] = {{17, 9, 5}, {64, 64, 64}, {1, 1, 7}, {3, 2, 33}};
  int64_t worst8 = 0, worst16f = 0;
  uint32_t seed = 100;
  for (const Size3D& s : sizes) {
    worst8 =
        std::max(worst8, checkChain(randomImage(s.w, s.h, s.d, TexelFormat::Rgba8, seed++), ColorSpace::Linear, 3));
    worst8 = std::max(worst8, checkChain(randomImage(s.w, s.h, s.d, TexelFormat::Rgba8, seed++), ColorSpace::Srgb, 3));
  }
  worst16f = checkChain(randomImage(17, 9, 5, TexelFormat::Rgba16F, seed++), ColorSpace::Linear, 3);
  std::cout << "3D: largest difference RGBA8 " << worst8 << " code unit(s), RGBA16F " << worst16f << " ulp\n";
}

TEST_F(MipChainTest, SixteenBitAndFloatFormatsMatchTheReference) {
  const Size2D sizes[] = {{257, 257}, {5, 7}, {1000, 3}, {256, 256}};
  for (TexelFormat format : {TexelFormat::Rgba16, TexelFormat::Rgba16F, TexelFormat::Rgba32F}) {
    int64_t worst = 0;
    uint32_t seed = 7;
    for (const Size2D& s : sizes)
      worst = std::max(worst, checkChain(randomImage(s.w, s.h, 1, format, seed++), ColorSpace::Linear, 2));
    if (format == TexelFormat::Rgba32F)
      worst = std::max(worst, checkChain(randomImage(17, 9, 5, format, seed++), ColorSpace::Linear, 3));
    std::cout << texelFormatName(format) << ": largest difference " << worst
              << (format == TexelFormat::Rgba16 ? " code unit(s)\n" : " ulp\n");
  }
}

TEST_F(MipChainTest, MixedSignFloatsStayWithinAnAbsoluteBound) {
  TexelImage level0 = randomImage(257, 129, 1, TexelFormat::Rgba32F, 11);
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> value(-8.0f, 8.0f);
  for (size_t i = 0; i < level0.bytes.size(); i += 4) {
    float f = value(rng);
    std::memcpy(&level0.bytes[i], &f, 4);
  }
  auto gpu = gpuChain(level0, ColorSpace::Linear, 2);
  auto reference = referenceMipChain(level0, ColorSpace::Linear);
  ASSERT_EQ(gpu.size(), reference.size());
  const double bound = kFloatUlps * std::ldexp(1.0, 3 - 23);  // kFloatUlps ulps of the largest input, 8
  for (size_t l = 1; l < gpu.size(); ++l) {
    double worst = 0;
    for (size_t t = 0; t < size_t(gpu[l].width) * gpu[l].height; ++t)
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(linearChannel(gpu[l], t, c, ColorSpace::Linear) -
                                         linearChannel(reference[l], t, c, ColorSpace::Linear)));
    EXPECT_LE(worst, bound) << "level " << l;
  }
}

// Sum over a level of linear value times texel area (in level-0 texels): the same on every level.
double levelEnergy(const TexelImage& level, const TexelImage& level0, ColorSpace cs, int channel) {
  double sum = 0;
  const size_t texels = size_t(level.width) * level.height * level.depth;
  for (size_t t = 0; t < texels; ++t) sum += linearChannel(level, t, channel, cs);
  return sum * double(level0.width) * level0.height * level0.depth / double(texels);
}

TEST_F(MipChainTest, SingleWhiteTexelKeepsItsEnergyOnEveryLevel) {
  struct Case {
    uint32_t w, h, d;
    int dimension;
    uint32_t x, y, z;
  };
  const Case cases[] = {
      {37, 23, 1, 2, 17, 5, 0}, {64, 64, 1, 2, 63, 0, 0}, {17, 9, 5, 3, 16, 8, 4}, {1001, 1, 1, 1, 500, 0, 0}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::to_string(c.w) + "x" + std::to_string(c.h) + "x" + std::to_string(c.d));
    const size_t white = (size_t(c.z) * c.h + c.y) * c.w + c.x;
    // Float: exact up to float rounding.
    TexelImage f = solidImage(c.w, c.h, c.d, TexelFormat::Rgba32F, texelBytes<float>({0, 0, 0, 1}));
    std::memcpy(&f.bytes[white * 16], texelBytes<float>({1, 1, 1, 1}).data(), 16);
    auto chain = gpuChain(f, ColorSpace::Linear, c.dimension);
    for (size_t l = 0; l < chain.size(); ++l)
      EXPECT_NEAR(levelEnergy(chain[l], f, ColorSpace::Linear, 0), 1.0, 1e-5) << "RGBA32F level " << l;
    // 8-bit linear: rounding a level moves its energy by at most texels(l) * area(l) / 2 / 255 =
    // (level-0 texels) / 510.
    TexelImage b = solidImage(c.w, c.h, c.d, TexelFormat::Rgba8, {0, 0, 0, 255});
    std::memcpy(&b.bytes[white * 4], std::vector<uint8_t>{255, 255, 255, 255}.data(), 4);
    auto chain8 = gpuChain(b, ColorSpace::Linear, c.dimension);
    // Filtering moves none of it, and each level is built from the rounded one above, so level l
    // is within l times that of level 0.
    const double per_level = double(c.w) * c.h * c.d / 510.0;
    for (size_t l = 0; l < chain8.size(); ++l)
      EXPECT_NEAR(levelEnergy(chain8[l], b, ColorSpace::Linear, 0), 1.0, double(l) * per_level) << "RGBA8 level " << l;
  }
}

TEST_F(MipChainTest, SaturatedTexelsStaySaturated) {
  struct Case {
    TexelFormat format;
    ColorSpace cs;
    std::vector<uint8_t> texel;
  };
  const Case cases[] = {
      {TexelFormat::Rgba8, ColorSpace::Srgb, {255, 255, 255, 255}},
      {TexelFormat::Rgba8, ColorSpace::Linear, {255, 255, 255, 255}},
      {TexelFormat::Rgba16, ColorSpace::Linear, texelBytes<uint16_t>({65535, 65535, 65535, 65535})},
      {TexelFormat::Rgba16F, ColorSpace::Linear, texelBytes<uint16_t>({0x7bff, 0x7bff, 0x7bff, 0x7bff})},  // 65504
  };
  for (const Case& c : cases) {
    for (auto [w, h, d, dim] : {std::array<uint32_t, 4>{257, 255, 1, 2}, {17, 9, 5, 3}, {4097, 1, 1, 1}}) {
      TexelImage level0 = solidImage(w, h, d, c.format, c.texel);
      SCOPED_TRACE(describe(level0));
      auto chain = gpuChain(level0, c.cs, int(dim));
      for (size_t l = 0; l < chain.size(); ++l)
        EXPECT_EQ(chain[l].bytes, solidImage(chain[l].width, chain[l].height, chain[l].depth, c.format, c.texel).bytes)
            << "level " << l;
    }
  }
}

// The reference's own weights, on numbers small enough to check by hand.
TEST(MipReference, PolyphaseBoxWeights) {
  auto row = [](std::vector<float> values) {
    TexelImage image;
    image.width = uint32_t(values.size());
    image.height = 1;
    image.format = TexelFormat::Rgba32F;
    for (float v : values) {
      auto bytes = texelBytes<float>({v, v, v, v});
      image.bytes.insert(image.bytes.end(), bytes.begin(), bytes.end());
    }
    return image;
  };
  auto value = [](const TexelImage& image, size_t i) { return linearChannel(image, i, 0, ColorSpace::Linear); };
  TexelImage three = referenceDownsample(row({3, 6, 9}), ColorSpace::Linear);  // (3 + 6 + 9) / 3
  ASSERT_EQ(three.width, 1u);
  EXPECT_DOUBLE_EQ(value(three, 0), 6.0);
  TexelImage five = referenceDownsample(row({5, 10, 15, 20, 25}), ColorSpace::Linear);  // 2/5 2/5 1/5, 1/5 2/5 2/5
  ASSERT_EQ(five.width, 2u);
  EXPECT_NEAR(value(five, 0), (2 * 5 + 2 * 10 + 1 * 15) / 5.0, 1e-6);
  EXPECT_NEAR(value(five, 1), (1 * 15 + 2 * 20 + 2 * 25) / 5.0, 1e-6);
  TexelImage two = referenceDownsample(row({1, 4}), ColorSpace::Linear);
  EXPECT_DOUBLE_EQ(value(two, 0), 2.5);
}

// A TIFF with pre-made levels, each a different solid colour (written as maketx does: a tiled
// "Plain Texture" whose subimages are the MIP levels).
void writeLevelsFile(const std::filesystem::path& path, uint32_t w, uint32_t h, const std::vector<Size2D>& sizes,
                     const std::vector<std::array<uint8_t, 4>>& colours) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out);
  for (size_t l = 0; l < sizes.size(); ++l) {
    OIIO::ImageSpec spec(int(sizes[l].w), int(sizes[l].h), 4, OIIO::TypeDesc::UINT8);
    spec.tile_width = spec.tile_height = 64;
    spec.attribute("textureformat", "Plain Texture");
    auto mode = l == 0
                    ? OIIO::ImageOutput::Create
                    : (out->supports("mipmap") ? OIIO::ImageOutput::AppendMIPLevel : OIIO::ImageOutput::AppendSubimage);
    ASSERT_TRUE(out->open(path.string(), spec, mode)) << out->geterror();
    std::vector<uint8_t> pixels;
    for (size_t i = 0; i < size_t(sizes[l].w) * sizes[l].h; ++i)
      pixels.insert(pixels.end(), colours[l].begin(), colours[l].end());
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data())) << out->geterror();
  }
  ASSERT_TRUE(out->close());
  (void)w;
  (void)h;
}

std::vector<Size2D> chainSizes(uint32_t w, uint32_t h, size_t count) {
  std::vector<Size2D> sizes;
  for (size_t l = 0; l < count; ++l) sizes.push_back({std::max(1u, w >> l), std::max(1u, h >> l)});
  return sizes;
}

std::array<uint8_t, 4> levelColour(size_t l) {
  return {uint8_t(40 * l % 256), uint8_t(255 - 30 * l), uint8_t(l % 2 ? 200 : 10), 255};
}

class MipFileTest : public MipChainTest {
 protected:
  GpuTexture build(const std::filesystem::path& path, bool rebuild) {
    TextureDesc desc;
    desc.name = "levels";
    desc.source = TextureSource::File;
    desc.color_space = ColorSpace::Linear;
    desc.path = path;
    TextureBuildOptions options;
    options.mip_chain = true;
    options.rebuild_mips = rebuild;
    records_.clear();
    return buildTexture(device(), shaders(), desc, options, "textures.levels", &records_);
  }
  TempDir dir_;
  std::vector<BuildRecord> records_;
};

TEST_F(MipFileTest, StoredLevelsAreUsedAsTheyAreUnlessRebuilt) {
  const auto path = dir_ / "levels.tif";
  std::vector<std::array<uint8_t, 4>> colours;
  for (size_t l = 0; l < 7; ++l) colours.push_back(levelColour(l));
  writeLevelsFile(path, 64, 32, chainSizes(64, 32, 7), colours);

  auto stored = readLevels(build(path, false));
  ASSERT_EQ(stored.size(), 7u);
  for (size_t l = 0; l < stored.size(); ++l)
    EXPECT_EQ(stored[l].bytes, solidImage(stored[l].width, stored[l].height, 1, TexelFormat::Rgba8,
                                          {colours[l].begin(), colours[l].end()})
                                   .bytes)
        << "level " << l << " is not the file's colour";
  ASSERT_FALSE(records_.empty());
  EXPECT_NE(records_.back().what.find("7 levels from the file"), std::string::npos) << records_.back().what;

  auto rebuilt = readLevels(build(path, true));
  ASSERT_EQ(rebuilt.size(), 7u);
  for (size_t l = 0; l < rebuilt.size(); ++l)  // a solid level 0 stays that colour all the way down
    EXPECT_EQ(rebuilt[l].bytes, solidImage(rebuilt[l].width, rebuilt[l].height, 1, TexelFormat::Rgba8,
                                           {colours[0].begin(), colours[0].end()})
                                    .bytes)
        << "rebuilt level " << l;
  EXPECT_NE(records_.back().what.find("compute shaders: levels 1..6"), std::string::npos) << records_.back().what;
}

// An uncompressed A8R8G8B8 DDS with a full MIP chain (as DirectX tools write it; OpenImageIO has
// no DDS writer, so the header is built here).
void writeLevelsDds(const std::filesystem::path& path, uint32_t w, uint32_t h,
                    const std::vector<std::array<uint8_t, 4>>& colours) {
  std::vector<uint32_t> header(32, 0u);            // "DDS " then the 124-byte DDS_HEADER
  header[0] = 0x20534444u;                         // "DDS "
  header[1] = 124;                                 // dwSize
  header[2] = 0x1 | 0x2 | 0x4 | 0x1000 | 0x20000;  // CAPS | HEIGHT | WIDTH | PIXELFORMAT | MIPMAPCOUNT
  header[3] = h;
  header[4] = w;
  header[5] = w * 4;                     // pitch
  header[7] = uint32_t(colours.size());  // dwMipMapCount
  header[19] = 32;                       // DDS_PIXELFORMAT.dwSize
  header[20] = 0x40 | 0x1;               // RGB | ALPHAPIXELS
  header[22] = 32;                       // bits per pixel
  header[23] = 0x00ff0000u;              // R mask
  header[24] = 0x0000ff00u;              // G
  header[25] = 0x000000ffu;              // B
  header[26] = 0xff000000u;              // A
  header[27] = 0x1000 | 0x400000 | 0x8;  // dwCaps: TEXTURE | MIPMAP | COMPLEX
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(header.data()), std::streamsize(header.size() * 4));
  for (size_t l = 0; l < colours.size(); ++l) {
    const uint32_t lw = std::max(1u, w >> l), lh = std::max(1u, h >> l);
    const auto& c = colours[l];
    const char bgra[4] = {char(c[2]), char(c[1]), char(c[0]), char(c[3])};
    for (uint32_t i = 0; i < lw * lh; ++i) out.write(bgra, 4);
  }
}

// A well-formed DDS with its MIP levels is still refused: texfilter accepts PNG, JPEG, OpenEXR,
// TIFF and Radiance HDR only (OpenImageIO 2.4's DDS reader crashed on zero bit masks and read a
// DDS cut short as if whole; texture/image_formats.h). Multi-level TIFF and EXR files stay.
TEST_F(MipFileTest, DdsFilesAreRefusedEvenWithAValidMipChain) {
  const auto path = dir_ / "levels.dds";
  std::vector<std::array<uint8_t, 4>> colours;
  for (size_t l = 0; l < 6; ++l) colours.push_back(levelColour(l));
  writeLevelsDds(path, 32, 16, colours);
  try {
    build(path, false);
    ADD_FAILURE() << "a DDS file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("levels.dds: textures.levels.path: DDS files are not accepted"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(MipFileTest, APartialChainIsCompletedOnTheDevice) {
  const auto path = dir_ / "partial.tif";
  std::vector<std::array<uint8_t, 4>> colours = {levelColour(0), levelColour(1), levelColour(2)};
  writeLevelsFile(path, 64, 32, chainSizes(64, 32, 3), colours);
  auto levels = readLevels(build(path, false));
  ASSERT_EQ(levels.size(), 7u);
  for (size_t l = 0; l < levels.size(); ++l) {
    auto c = colours[std::min<size_t>(l, 2)];
    EXPECT_EQ(levels[l].bytes,
              solidImage(levels[l].width, levels[l].height, 1, TexelFormat::Rgba8, {c.begin(), c.end()}).bytes)
        << "level " << l;
  }
}

TEST_F(MipFileTest, LevelsThatAreNotAChainAreAnInputErrorNamingTheFile) {
  const auto wrong = dir_ / "wrong-size.tif";
  writeLevelsFile(wrong, 64, 32, {{64, 32}, {30, 16}}, {levelColour(0), levelColour(1)});
  try {
    build(wrong, false);
    FAIL() << "a 30x16 level below 64x32 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(wrong.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("32x16"), std::string::npos) << e.what();
  }
  const auto extra = dir_ / "too-many.tif";
  writeLevelsFile(extra, 2, 2, {{2, 2}, {1, 1}, {1, 1}}, {levelColour(0), levelColour(1), levelColour(2)});
  EXPECT_THROW(build(extra, false), InputError);
  // Without --rebuild-mips only; rebuilding reads level 0 alone.
  EXPECT_NO_THROW(build(wrong, true));
}

// `texfilter mips`: the output file holds every level at the Vulkan sizes, level 1 as built.
class MipCommandTest : public ::testing::Test {
 protected:
  TempDir dir_;
};

std::vector<Size2D> fileLevelSizes(const std::filesystem::path& path) {
  std::vector<Size2D> sizes;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return sizes;
  for (int l = 0; in->seek_subimage(0, l); ++l)
    sizes.push_back({uint32_t(in->spec().width), uint32_t(in->spec().height)});
  return sizes;
}

TEST_F(MipCommandTest, WritesEveryLevelAsAMultiLevelFile) {
  TexelImage input = randomImage(37, 20, 1, TexelFormat::Rgba8, 37);
  for (size_t i = 3; i < input.bytes.size(); i += 4) input.bytes[i] = 255;  // opaque: PNG alpha is unassociated
  const auto png = dir_ / "in.png";
  {
    auto out = OIIO::ImageOutput::create(png.string());
    ASSERT_TRUE(out && out->open(png.string(), OIIO::ImageSpec(37, 20, 4, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, input.bytes.data()) && out->close());
  }
  const std::vector<Size2D> expected = {{37, 20}, {18, 10}, {9, 5}, {4, 2}, {2, 1}, {1, 1}};

  auto tif = runCli("mips " + quoted(png) + " -o " + quoted(dir_ / "out.tif"));
  ASSERT_EQ(tif.exit_code, 0) << tif.output;
  EXPECT_NE(tif.output.find("6 levels"), std::string::npos) << tif.output;
  EXPECT_NE(tif.output.find("% over level 0"), std::string::npos) << tif.output;
  auto sizes = fileLevelSizes(dir_ / "out.tif");
  ASSERT_EQ(sizes.size(), expected.size());
  for (size_t l = 0; l < sizes.size(); ++l) {
    EXPECT_EQ(sizes[l].w, expected[l].w) << "level " << l;
    EXPECT_EQ(sizes[l].h, expected[l].h) << "level " << l;
  }
  // Level 1 as stored in the TIFF: the device's sRGB chain, within 1 unit of the reference.
  auto in = OIIO::ImageInput::open((dir_ / "out.tif").string());
  ASSERT_TRUE(in && in->seek_subimage(0, 1));
  TexelImage level1;
  level1.width = 18;
  level1.height = 10;
  level1.bytes.resize(18 * 10 * 4);
  ASSERT_TRUE(in->read_image(0, 1, 0, 4, OIIO::TypeDesc::UINT8, level1.bytes.data()));
  EXPECT_LE(maxDifference(level1, referenceDownsample(input, ColorSpace::Srgb)), 1);

  auto exr = runCli("mips " + quoted(png) + " -o " + quoted(dir_ / "out.exr") + " --linear");
  ASSERT_EQ(exr.exit_code, 0) << exr.output;
  sizes = fileLevelSizes(dir_ / "out.exr");
  ASSERT_EQ(sizes.size(), expected.size());
  for (size_t l = 0; l < sizes.size(); ++l) {
    EXPECT_EQ(sizes[l].w, expected[l].w) << "level " << l;
    EXPECT_EQ(sizes[l].h, expected[l].h) << "level " << l;
  }
  for (const auto& e : std::filesystem::directory_iterator(dir_.path()))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << "left behind: " << e.path();
}

TEST_F(MipCommandTest, BadInputsExitTwoNamingTheFile) {
  auto missing = runCli("mips " + quoted(dir_ / "missing.png") + " -o " + quoted(dir_ / "out.tif"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("missing.png"), std::string::npos) << missing.output;
  auto png = runCli("mips " + quoted(dir_ / "missing.png") + " -o " + quoted(dir_ / "out.png"));
  EXPECT_EQ(png.exit_code, 2) << png.output;
  EXPECT_NE(png.output.find(".tif or .exr"), std::string::npos) << png.output;
  auto both = runCli("mips x.png -o y.tif --srgb --linear");
  EXPECT_EQ(both.exit_code, 2) << both.output;
}

// `texfilter render --verbose` names where each chain came from and its memory overhead, and
// --rebuild-mips builds a file's levels on the device.
TEST_F(MipCommandTest, RenderReportsTheChainAndRebuildsOnRequest) {
  writeLevelsFile(
      dir_ / "levels.tif", 64, 32, chainSizes(64, 32, 7),
      {levelColour(0), levelColour(1), levelColour(2), levelColour(3), levelColour(4), levelColour(5), levelColour(6)});
  auto scene = dir_.write("scene.json", R"({"image": {"width": 32, "height": 24},
    "textures": {"levels": {"type": "file", "path": "levels.tif", "color_space": "linear"}},
    "objects": [{"shape": "quad", "texture": "levels"}], "filters": ["hw-trilinear"]})");
  auto stored = runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --verbose");
  ASSERT_EQ(stored.exit_code, 0) << stored.output;
  EXPECT_NE(stored.output.find("7 levels from the file"), std::string::npos) << stored.output;
  EXPECT_NE(stored.output.find("% over level 0"), std::string::npos) << stored.output;
  auto rebuilt = runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --verbose --rebuild-mips");
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.output;
  EXPECT_NE(rebuilt.output.find("compute shaders"), std::string::npos) << rebuilt.output;
  EXPECT_EQ(rebuilt.output.find("from the file"), std::string::npos) << rebuilt.output;
}

}  // namespace
}  // namespace tf::test
