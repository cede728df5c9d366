// Summed-area tables built on the device (texture/sat_builder) read through sat_lookup.glsl
// (texture/sat_query), against the exact CPU twin (texture/sat_reference): exactness of the
// integer encodings, the float strategies against the naive fp32 baseline on the stability
// cases, box means of known rectangles, and which scenes build a table at all.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "eval/sat_accuracy.h"
#include "render/scene_renderer.h"
#include "scene/filter_registry.h"
#include "test_util.h"
#include "texture/sat_builder.h"
#include "texture/sat_query.h"
#include "texture/sat_reference.h"
#include "texture/texel_format.h"
#include "vulkan_fixture.h"

namespace tf {
namespace {

class SatTest : public test::VulkanTest {
 protected:
  static SatPipelines& pipelines() {
    if (!pipelines_) pipelines_ = std::make_unique<SatPipelines>(device(), shaders());
    return *pipelines_;
  }
  static void TearDownTestSuite() {
    pipelines_.reset();
    test::VulkanTest::TearDownTestSuite();
  }

  // The integer case must be exact: every box sum equals the exact integer sum.
  static void expectExact(const std::string& name) {
    const SatAccuracyCase& c = satAccuracyCase(name);
    auto rows = measureSatAccuracy(pipelines(), c, satAccuracyEncodings(c), kBoxes);
    ASSERT_EQ(rows.size(), 1u);
    const SatAccuracyRow& r = rows[0];
    EXPECT_EQ(r.encoding, defaultSatEncoding(satSourceFor(c.format, c.color_space), c.width, c.height));
    EXPECT_TRUE(r.exact_sums) << name;
    for (int k = 0; k < kBoxClassCount; ++k) EXPECT_EQ(r.max_error[k], 0.0) << name << ", " << satBoxClassName(k);
  }

  // Rows of a float case: naive f32, f32 offset, f64 offset.
  static std::vector<SatAccuracyRow> measureFloat(const std::string& name) {
    const SatAccuracyCase& c = satAccuracyCase(name);
    auto rows = measureSatAccuracy(pipelines(), c, satAccuracyEncodings(c), kBoxes);
    EXPECT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].encoding, SatEncoding::F32);
    EXPECT_EQ(rows[1].encoding, SatEncoding::F32Offset);
    EXPECT_EQ(rows[2].encoding, SatEncoding::F64Offset);
    return rows;
  }

  static constexpr uint32_t kBoxes = 256;

 private:
  static inline std::unique_ptr<SatPipelines> pipelines_;
};

TexelImage smallImage(uint32_t w, uint32_t h, TexelFormat format) {
  TexelImage image;
  image.width = w;
  image.height = h;
  image.format = format;
  image.bytes.assign(size_t(w) * h * bytesPerTexel(format), 0);
  return image;
}

TEST(SatEncodingChoice, U32WhereTheImageSumFitsElseU64) {
  EXPECT_EQ(defaultSatEncoding(SatSource::Unorm8, 4096, 4096), SatEncoding::U32);
  EXPECT_EQ(defaultSatEncoding(SatSource::Unorm8, 4104, 4104), SatEncoding::U32);  // 16842816 <= 16843009
  EXPECT_EQ(defaultSatEncoding(SatSource::Unorm8, 4105, 4104), SatEncoding::U64);
  EXPECT_EQ(defaultSatEncoding(SatSource::Unorm8, 8192, 4096), SatEncoding::U64);
  EXPECT_EQ(defaultSatEncoding(SatSource::Unorm16, 256, 256), SatEncoding::U32);  // 65536 texels
  EXPECT_EQ(defaultSatEncoding(SatSource::Unorm16, 257, 256), SatEncoding::U64);
  EXPECT_EQ(defaultSatEncoding(SatSource::Srgb8, 257, 255), SatEncoding::U32);  // 65535 texels
  EXPECT_EQ(defaultSatEncoding(SatSource::Srgb8, 1024, 1024), SatEncoding::U64);
  EXPECT_EQ(defaultSatEncoding(SatSource::Float, 16, 16), SatEncoding::F64Offset);
  EXPECT_EQ(satTableBytes(4096, 4096, SatEncoding::U32), 64u + 4097ull * 4097 * 16);
}

// A known 5x3 image: every encoding returns the exact sums and means of hand-picked rectangles.
TEST_F(SatTest, BoxAverageOfKnownRectangles) {
  TexelImage image = smallImage(5, 3, TexelFormat::Rgba8);
  for (uint32_t y = 0; y < 3; ++y)
    for (uint32_t x = 0; x < 5; ++x) {
      uint8_t* t = &image.bytes[(y * 5 + x) * 4];
      t[0] = uint8_t(x + 10 * y + 1);
      t[1] = 1;
      t[2] = uint8_t(50 * (x % 2));
      t[3] = 255;
    }
  GpuTexture texture = uploadSatSourceImage(device(), image, ColorSpace::Linear, "known");
  const std::vector<SatBox> boxes = {
      {{0, 0}, {5, 3}}, {{1, 1}, {3, 3}}, {{4, 2}, {5, 3}}, {{2, 0}, {2, 3}}, {{3, 1}, {9, 9}}};
  // Sums of R over each box, by hand: rows are (1..5), (11..15), (21..25).
  const double r_sums[] = {195, 12 + 13 + 22 + 23, 25, 0, 14 + 15 + 24 + 25};
  const double areas[] = {15, 4, 1, 0, 4};
  for (SatEncoding e :
       {SatEncoding::U32, SatEncoding::U64, SatEncoding::F32, SatEncoding::F32Offset, SatEncoding::F64Offset}) {
    SCOPED_TRACE(satEncodingName(e));
    SatBuildOptions options;
    options.encoding = e;
    SatTable table = buildSat(pipelines(), texture, options, nullptr);
    auto results = querySatBoxes(pipelines(), table, boxes);
    ASSERT_EQ(results.size(), boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i) {
      SCOPED_TRACE(i);
      const double mean_r = areas[i] > 0 ? r_sums[i] / areas[i] / 255.0 : 0.0;
      EXPECT_NEAR(results[i].mean.r, mean_r, 1e-12);
      EXPECT_NEAR(results[i].mean.g, areas[i] > 0 ? 1.0 / 255.0 : 0.0, 1e-12);
      EXPECT_NEAR(results[i].mean.a, areas[i] > 0 ? 1.0 : 0.0, 1e-12);
      if (satEncodingIsInteger(e)) {
        EXPECT_EQ(results[i].sum_stored.r, r_sums[i]);
        EXPECT_EQ(results[i].sum_stored.a, 255.0 * areas[i]);
      }
    }
  }
}

// Every 8-bit sRGB code: the builder's decode (hardware sRGB fetch, re-encoded, linear16 table)
// gives exactly the CPU twin's linear16 value.
TEST_F(SatTest, SrgbCodesSumAsLinear16Exactly) {
  TexelImage image = smallImage(256, 4, TexelFormat::Rgba8);
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 256; ++x) {
      uint8_t* t = &image.bytes[(y * 256 + x) * 4];
      t[0] = uint8_t(x);
      t[1] = uint8_t(255 - x);
      t[2] = uint8_t((x * 7 + y) & 255);
      t[3] = uint8_t(x ^ 0x5a);
    }
  GpuTexture texture = uploadSatSourceImage(device(), image, ColorSpace::Srgb, "srgb-codes");
  SatTable table = buildSat(pipelines(), texture, {}, nullptr);
  EXPECT_EQ(table.encoding, SatEncoding::U32);  // 1024 texels * 65535 < 2^32
  std::vector<SatBox> boxes;
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 256; ++x) boxes.push_back({{x, y}, {x + 1, y + 1}});
  boxes.push_back({{0, 0}, {256, 4}});
  auto results = querySatBoxes(pipelines(), table, boxes);
  SatReference reference(image, SatSource::Srgb8);
  for (size_t i = 0; i < boxes.size(); ++i)
    for (int c = 0; c < 4; ++c)
      ASSERT_EQ(results[i].sum_stored[c], reference.boxSum(boxes[i].lo, boxes[i].hi)[c])
          << "box " << i << " channel " << c;
  EXPECT_EQ(results[0].sum_stored.r, 0.0);
  EXPECT_EQ(results[255].sum_stored.r, 65535.0);
  EXPECT_NEAR(results[128].mean.r, 0.2158605, 1e-5);  // srgbToLinear(128 / 255)
}

// The stability cases with integer data: every box sum is the exact integer sum.
TEST_F(SatTest, StripsAreExact) {
  expectExact("strip-rows-u8");
  expectExact("strip-columns-u8");
  expectExact("strip-rows-u16");
}
TEST_F(SatTest, All255At4096IsExactInU32) { expectExact("all-255"); }
TEST_F(SatTest, Random8BitAt4096IsExactInU32) { expectExact("random-u8"); }
TEST_F(SatTest, Random16BitAt4096IsExactInU64) { expectExact("random-u16"); }
TEST_F(SatTest, BrightTexelIsExact) { expectExact("bright-texel-u8"); }
TEST_F(SatTest, RandomSrgbIsExactAsLinear16) { expectExact("random-srgb8"); }

// Float data: the default strategy (fp64 accumulation, mean offset, fp64 entries) stays below
// the stated bounds, and both offset strategies beat the naive fp32 table on every box class.
// Bounds: relative to the box's mean |value|, 1e-5 for one texel and 1e-9 for larger boxes.
void expectStrategyBeatsNaive(const std::vector<SatAccuracyRow>& rows, bool strictly_every_class) {
  const SatAccuracyRow &naive = rows[0], &offset32 = rows[1], &offset64 = rows[2];
  for (int k = 0; k < kBoxClassCount; ++k) {
    SCOPED_TRACE(satBoxClassName(k));
    EXPECT_LT(offset64.max_error[k], k == kOneTexel ? 1e-5 : 1e-9);
    if (strictly_every_class || k != kWholeImage) {
      EXPECT_LT(offset64.max_error[k], naive.max_error[k]);
      EXPECT_LT(offset32.max_error[k], naive.max_error[k]);
    }
  }
}

TEST_F(SatTest, HdrOffsetStrategyBeatsNaiveFp32) {
  auto rows = measureFloat("hdr");
  expectStrategyBeatsNaive(rows, true);
}
TEST_F(SatTest, MixedSignsOffsetStrategyBeatsNaiveFp32) {
  auto rows = measureFloat("mixed-signs");
  expectStrategyBeatsNaive(rows, true);
}
TEST_F(SatTest, BrightHdrTexelStaysWithinBound) {
  auto rows = measureFloat("bright-texel-hdr");
  expectStrategyBeatsNaive(rows, false);
}
TEST_F(SatTest, HdrStripsStayWithinBound) {
  expectStrategyBeatsNaive(measureFloat("strip-rows-hdr"), false);
  expectStrategyBeatsNaive(measureFloat("strip-columns-hdr"), false);
}

// Scene level: a SAT is built only when a filter mode needs one, for 2D textures only.
std::vector<FilterMode> modesOf(const std::vector<std::string>& names) {
  std::vector<FilterMode> modes;
  for (const auto& name : names) {
    auto mode = parseFilterMode(name);
    EXPECT_TRUE(mode.has_value()) << name;
    if (mode) modes.push_back(*mode);
  }
  return modes;
}

SceneDesc satScene(const std::vector<std::string>& filters, int dimension = 2) {
  SceneDesc scene;
  scene.name = "sat-plan";
  scene.width = 32;
  scene.height = 32;
  TextureDesc texture;
  texture.name = "checker";
  texture.dimension = dimension;
  texture.color_space = ColorSpace::Linear;
  texture.size = {64, dimension >= 2 ? 64u : 1u, dimension == 3 ? 8u : 1u};
  scene.textures[texture.name] = texture;
  ObjectDesc object;
  object.texture = texture.name;
  scene.objects.push_back(object);
  scene.filters = modesOf(filters);
  return scene;
}

bool built(const SceneRenderer& renderer, const std::string& what) {
  for (const auto& r : renderer.buildRecords())
    if (r.what.find(what) != std::string::npos) return true;
  return false;
}

TEST_F(SatTest, HardwareBilinearSceneBuildsNoSatAndNoMipChain) {
  SceneDesc scene = satScene({"hw-bilinear"});
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  EXPECT_FALSE(built(renderer, "summed-area table"));
  EXPECT_FALSE(built(renderer, "mip chain"));
  EXPECT_EQ(renderer.satFor("checker"), nullptr);
}

TEST_F(SatTest, SatSceneBuildsASatAndNoMipChain) {
  SceneDesc scene = satScene({"sat", "hw-bilinear"});
  SceneRenderer renderer(device(), shaders(), scene, scene.filters);
  EXPECT_TRUE(built(renderer, "summed-area table (u32)"));
  EXPECT_FALSE(built(renderer, "mip chain"));
  const SatTable* table = renderer.satFor("checker");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->width, 64u);
  EXPECT_EQ(table->height, 64u);
  EXPECT_EQ(table->encoding, SatEncoding::U32);
  for (const auto& r : renderer.buildRecords())
    if (r.what.find("summed-area table") != std::string::npos) {
      EXPECT_EQ(r.texture, "checker");
      EXPECT_EQ(r.bytes, satTableBytes(64, 64, SatEncoding::U32));
    }
  // The checkerboard's mean (default colours white and black, 8 cells) through the lookup.
  auto results = querySatBoxes(pipelines(), *table, {{{0, 0}, {64, 64}}, {{0, 0}, {8, 8}}});
  EXPECT_DOUBLE_EQ(results[0].mean.r, 0.5);
  EXPECT_DOUBLE_EQ(results[1].mean.r, 1.0);
}

TEST_F(SatTest, SatOfA3dTextureIsAnInputErrorNamingIt) {
  SceneDesc scene = satScene({"sat"}, 3);
  try {
    SceneRenderer renderer(device(), shaders(), scene, scene.filters);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checker"), std::string::npos) << e.what();
  }
}

// `texfilter sat IMAGE -o OUT.exr`: a (W+1) x (H+1) float EXR of the table in value units.
TEST(SatCommand, WritesTheTableAsExr) {
  test::TempDir dir;
  const std::string png = (dir / "in.png").string(), exr = (dir / "sat.exr").string();
  {
    std::vector<uint8_t> texels(5 * 3 * 4);
    // Opaque: OpenImageIO would (un)premultiply the colours of a PNG with alpha.
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = i % 4 == 3 ? 255 : uint8_t(i * 13 % 256);
    auto out = OIIO::ImageOutput::create(png);
    ASSERT_TRUE(out && out->open(png, OIIO::ImageSpec(5, 3, 4, OIIO::TypeDesc::UINT8)) &&
                out->write_image(OIIO::TypeDesc::UINT8, texels.data()) && out->close());
  }
  auto result = test::runCli("sat " + png + " --linear -o " + exr);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("u32"), std::string::npos) << result.output;
  auto in = OIIO::ImageInput::open(exr);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& spec = in->spec();
  ASSERT_EQ(spec.width, 6);
  ASSERT_EQ(spec.height, 4);
  ASSERT_EQ(spec.nchannels, 4);
  EXPECT_EQ(spec.get_string_attribute("texfilter:sat_encoding"), "u32");
  std::vector<float> pixels(6 * 4 * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
  // Pixel (i, j) channel c = sum over texels x < i, y < j of code / 255.
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 5; ++i)
      for (int c = 0; c < 4; ++c) {
        double sum = 0;
        for (int y = 0; y < j; ++y)
          for (int x = 0; x < i; ++x) sum += c == 3 ? 1.0 : double(((y * 5 + x) * 4 + c) * 13 % 256) / 255.0;
        EXPECT_NEAR(pixels[(j * 6 + i) * 4 + c], sum, 1e-5) << i << "," << j << "," << c;
      }
  // Bad input: an integer encoding for a texture whose sum does not fit, a non-EXR output.
  EXPECT_EQ(test::runCli("sat " + png + " --encoding u128 -o " + exr).exit_code, 2);
  EXPECT_EQ(test::runCli("sat " + png + " -o " + (dir / "sat.png").string()).exit_code, 2);
  EXPECT_EQ(test::runCli("sat " + (dir / "missing.png").string() + " -o " + exr).exit_code, 2);
}

TEST(SatCommand, AccuracyPrintsTablesAndPasses) {
  auto result = test::runCli("sat-accuracy --case strip-rows-u8 --case strip-columns-hdr --boxes 16 --time 0");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("| strip-rows-u8 | 16384x16 | u32 |"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("| strip-columns-hdr | 16x16384 | f64 offset |"), std::string::npos) << result.output;
  EXPECT_EQ(test::runCli("sat-accuracy --case no-such-case").exit_code, 2);
}

}  // namespace
}  // namespace tf
