// Bad input the program must survive with exit 2 (or 3 for a missing device feature), a
// one-line message and no partial output: a PNG header claiming 100000 x 100000 pixels, an EXR
// header attribute larger than the file or another size than its value, an EXR with NaN and Inf texels (counted, or
// replaced with `sanitize: true`), unwritable output folders, a scene of 10^6 objects, and a device without
// samplerAnisotropy.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "test_util.h"
#include "texture/image_file.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

uint32_t crc32(const std::string& bytes) {
  uint32_t crc = 0xffffffffu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string bigEndian(uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

std::string pngChunk(const std::string& type, const std::string& data) {
  return bigEndian(uint32_t(data.size())) + type + data + bigEndian(crc32(type + data));
}

// A well-formed PNG signature and IHDR (correct CRC) for width x height RGBA8, then a tiny IDAT
// (an empty zlib stream) and IEND: the header promises 40 GB of pixels the file does not hold.
std::string pngClaiming(uint32_t width, uint32_t height) {
  std::string ihdr = bigEndian(width) + bigEndian(height) + std::string{8, 6, 0, 0, 0};
  std::string idat{char(0x78), char(0x9c), char(0x03), char(0x00), char(0x00), char(0x00), char(0x00), char(0x01)};
  return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) + pngChunk("IDAT", idat) + pngChunk("IEND", "");
}

class HardeningTest : public ::testing::Test {
 protected:
  std::vector<std::string> files(const fs::path& dir) {
    std::vector<std::string> names;
    std::error_code ec;
    if (fs::is_directory(dir, ec))
      for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
    return names;
  }
  CommandResult render(const fs::path& scene, const std::string& extra = "", const std::string& env = "") {
    std::string command = env + " " + std::string(TEXFILTER_CLI) + " render " + quoted(scene) + " -o " +
                          quoted(dir_ / "out") + " " + extra + " 2>&1";
    CommandResult result;
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
    int status = ::pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
  }
  fs::path fileScene(const std::string& path, const std::string& extra = "",
                     const std::string& filters = "\"hw-bilinear\"") {
    return dir_.write("scene.json",
                      R"({"image": {"width": 64, "height": 64}, "camera": {"position": [0, 0, 2.42], "fov_y": 45},
      "textures": {"t": {"type": "file", "path": ")" +
                          path + "\", \"color_space\": \"linear\"" + extra + R"(}},
      "objects": [{"shape": "quad", "texture": "t"}], "filters": [)" +
                          filters + "]}");
  }
  static size_t lines(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }
  std::string expectRejected(const std::string& name, const std::string& data, const std::string& message);
  TempDir dir_;
};

TEST_F(HardeningTest, PngHeaderClaiming100000By100000IsRejectedFromTheHeader) {
  dir_.write("huge.png", pngClaiming(100000, 100000));
  {  // the crafted header really says so
    auto in = OIIO::ImageInput::open((dir_ / "huge.png").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 100000);
    EXPECT_EQ(in->spec().height, 100000);
  }
  auto start = std::chrono::steady_clock::now();
  auto r = render(fileScene("huge.png"));
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("huge.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("100000x100000"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exceeds this device's maxImageDimension2D"), std::string::npos) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_TRUE(files(dir_ / "out").empty());
  EXPECT_LT(seconds, 20.0) << "no pixel was decoded";
}

TEST_F(HardeningTest, PngHeaderWithinTheLimitButNoPixelsIsACorruptFile) {
  dir_.write("short.png", pngClaiming(2048, 2048));
  auto r = render(fileScene("short.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("texfilter: " + (dir_ / "scene.json").string() + ": " + (dir_ / "short.png").string() +
                          ": textures.t.path: cannot decode image"),
            std::string::npos)
      << r.output;
  // libpng itself may print "libpng error: Not enough image data" before our one line.
  EXPECT_EQ(lines(r.output.substr(r.output.find("texfilter: "))), 1u) << r.output;
  EXPECT_TRUE(files(dir_ / "out").empty());
}

// A 16 x 16 float EXR, mid grey, with NaN, +Inf and -Inf texels in three places.
void writeExrWithNonFinite(const fs::path& file) {
  std::vector<float> pixels(16 * 16 * 4, 0.5f);
  for (size_t p = 0; p < 16 * 16; ++p) pixels[p * 4 + 3] = 1.0f;
  pixels[(3 * 16 + 4) * 4 + 0] = std::numeric_limits<float>::quiet_NaN();
  pixels[(8 * 16 + 8) * 4 + 1] = std::numeric_limits<float>::infinity();
  pixels[(12 * 16 + 2) * 4 + 2] = -std::numeric_limits<float>::infinity();
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out && out->open(file.string(), OIIO::ImageSpec(16, 16, 4, OIIO::TypeDesc::FLOAT)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close());
}

uint64_t nonFiniteInExr(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return ~uint64_t(0);
  std::vector<float> pixels(size_t(in->spec().width) * in->spec().height * 4);
  in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data());
  uint64_t bad = 0;
  for (float v : pixels) bad += !std::isfinite(v);
  return bad;
}

// `spec`'s image written by OpenImageIO to `path` (the format from its extension) from `pixels`
// of `type`; the file's bytes, empty where writing failed.
std::string writtenImage(const fs::path& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* pixels) {
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out || !out->open(path.string(), spec) || !out->write_image(type, pixels) || !out->close()) return {};
  return readFile(path);
}

// A valid 4x4 half-float OpenEXR file, mid grey, its bytes.
std::string validExr(const fs::path& path, const std::string& description = "") {
  OIIO::ImageSpec spec(4, 4, 4, OIIO::TypeDesc::HALF);
  if (!description.empty()) spec.attribute("ImageDescription", description);
  std::vector<float> pixels(64, 0.5f);
  return writtenImage(path, spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

// A valid 64x64 8-bit RGB file of hashed noise (JPEG, TIFF, ... by the extension), its bytes.
std::string noiseImage(const fs::path& path) {
  std::vector<uint8_t> pixels(64 * 64 * 3);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t((i * 2654435761u) >> 13);
  return writtenImage(path, OIIO::ImageSpec(64, 64, 3, OIIO::TypeDesc::UINT8), OIIO::TypeDesc::UINT8, pixels.data());
}

// Rendering a scene with texture file NAME (holding `data`) exits 2 with one line that contains
// "NAME: textures.t.path: <message>", and writes nothing.
std::string HardeningTest::expectRejected(const std::string& name, const std::string& data,
                                          const std::string& message) {
  EXPECT_GT(data.size(), 8u);
  dir_.write(name, data);
  auto r = render(fileScene(name));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find(name + ": textures.t.path: " + message), std::string::npos) << r.output;
  EXPECT_TRUE(files(dir_ / "out").empty());
  return r.output;
}

// OpenEXR 3.1 allocates a header attribute, and libpng 1.6 a chunk, at its stated size before
// checking the file holds it; the fuzzer's files (tests/data/fuzz/image) state 1.77 and 1.97 GB.
// texfilter checks the sizes first: the error names the attribute or chunk (the libraries would
// only say the file ended early, after the allocation).
TEST_F(HardeningTest, ExrHeaderAttributeLargerThanTheFileIsRejectedBeforeOpenExrAllocatesIt) {
  expectRejected("claims.exr", fuzzedImage("openexr-header-attribute-size-oom"),
                 "not a valid OpenEXR file: header attribute 'Exif:ImageHistory' claims 1769108546 bytes");
  // A valid OpenEXR file (several attributes, written by OpenImageIO) still loads.
  ASSERT_FALSE(validExr(dir_ / "ok.exr", std::string(1000, 'x')).empty());
  auto ok = render(fileScene("ok.exr"));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// OpenEXR reads a channel list up to its end marker and a fixed-size value (a float, a box) at
// its own size, whatever size the file states, and then reads the next attribute from there: a
// fuzzed file whose channel list is shorter than stated made OpenEXR take string bytes for the
// next size (2.0 GB). Both disagreements are rejected, naming the attribute.
TEST_F(HardeningTest, ExrChannelListShorterThanItsStatedSizeIsRejected) {
  expectRejected("short.exr", fuzzedImage("openexr-chlist-shorter-than-stated-oom"),
                 "not a valid OpenEXR file: header attribute 'channels' (chlist) states 73 bytes but holds 37");
}

TEST_F(HardeningTest, ExrFixedSizeAttributeWithAnotherStatedSizeIsRejected) {
  std::string data = validExr(dir_ / "ok.exr");
  // pixelAspectRatio is a float: state 8 bytes and hold 8 (4 more zeros OpenEXR would take for
  // the end of the header).
  const std::string key("pixelAspectRatio\0float\0", 23);
  size_t at = data.find(key);
  ASSERT_NE(at, std::string::npos);
  at += key.size();
  ASSERT_EQ(data.substr(at, 4), std::string("\x04\0\0\0", 4));
  data[at] = 8;
  data.insert(at + 8, std::string(4, '\0'));
  expectRejected("fixed.exr", data,
                 "not a valid OpenEXR file: header attribute 'pixelAspectRatio' (float) states 8 bytes but holds 4");
}

TEST_F(HardeningTest, PngChunkLargerThanTheFileIsRejectedBeforeLibpngAllocatesIt) {
  std::string output =
      expectRejected("claims.png", fuzzedImage("libpng-chunk-length-oom"), "not a valid PNG file: chunk '");
  EXPECT_NE(output.find("bytes, but the file ends"), std::string::npos) << output;
}

// libjpeg fills a JPEG file that stops early with grey and only warns, and OpenImageIO reports
// success: without the marker walk both files below rendered as if they were whole.
TEST_F(HardeningTest, JpegCutShortOrStatingMorePixelsThanItCodesIsRejected) {
  const std::string data = noiseImage(dir_ / "ok.jpg");
  ASSERT_FALSE(data.empty());
  expectRejected("half.jpg", data.substr(0, data.size() / 2),
                 "not a valid JPEG file: the file ends before its end-of-image marker");
  // The frame header (0xFFC0: length, precision, height, width) states 16000x16000.
  std::string tall = data;
  size_t sof = tall.find("\xff\xc0");
  ASSERT_NE(sof, std::string::npos);
  tall[sof + 5] = char(16000 >> 8);
  tall[sof + 6] = char(16000 & 0xff);
  tall[sof + 7] = char(16000 >> 8);
  tall[sof + 8] = char(16000 & 0xff);
  expectRejected("tall.jpg", tall,
                 "not a valid JPEG file: 16000x16000 needs at least 500000 bytes of image data (a bit per 8x8 block)");
  auto ok = render(fileScene("ok.jpg"));  // the whole file still loads
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// libtiff fails to read a strip past the end of the file, but OpenImageIO 2.4 then reports
// success with those rows missing: a TIFF cut in half rendered as if whole.
TEST_F(HardeningTest, TiffWhoseStripsRunPastTheEndOfTheFileIsRejected) {
  const std::string data = noiseImage(dir_ / "ok.tif");
  ASSERT_FALSE(data.empty());
  expectRejected("half.tif", data.substr(0, data.size() / 2), "not a valid TIFF file: directory 0, strip or tile ");
  auto ok = render(fileScene("ok.tif"));  // the whole file still loads
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// Runs `command` through /bin/sh; the exit code and the peak resident memory of the command and
// the processes it waited for (wait4's rusage), in KiB.
std::pair<int, long> runMeasured(const std::string& command) {
  pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) return {-1, 0};
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
}

// A Radiance HDR header stating 8000x8000 and 16 bytes of pixels: read as float RGB that is
// 768 MB. The buffer is not filled before decoding, so the read fails at the first scanline
// having touched almost none of it (at 16000x16000, before the device check refused such a file
// from its header: 3.2 GB resident and 7 s when filled, 190 MB and 0.3 s without).
TEST_F(HardeningTest, HeaderPromisingMorePixelsThanTheFileHoldsFailsWithoutFillingMemory) {
  ASSERT_FALSE(validExr(dir_ / "ok.exr").empty());
  auto [ok_code, ok_peak] = runMeasured(std::string(TEXFILTER_CLI) + " render " + quoted(fileScene("ok.exr")) + " -o " +
                                        quoted(dir_ / "ok-out") + " >/dev/null 2>&1");
  ASSERT_EQ(ok_code, 0);
  // 8000x8000 rgba32f (1 GB) passes the device's limits (a 16000x16000 one, 4.1 GB, is refused from
  // its header before any decoding), so this reaches the decoder with a buffer of 1 GB.
  dir_.write("short.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8000 +X 8000\n" + std::string(16, '\0'));
  auto [code, peak] = runMeasured(std::string(TEXFILTER_CLI) + " render " + quoted(fileScene("short.hdr")) + " -o " +
                                  quoted(dir_ / "out") + " >" + quoted(dir_ / "log") + " 2>&1");
  const std::string output = readFile(dir_ / "log");
  EXPECT_EQ(code, 2) << output;
  EXPECT_EQ(lines(output), 1u) << output;
  EXPECT_NE(output.find("short.hdr: textures.t.path: cannot decode image (corrupt or truncated)"), std::string::npos)
      << output;
  EXPECT_LT(peak, ok_peak + 512 * 1024) << "KiB resident; a 4x4 file took " << ok_peak;
  EXPECT_TRUE(files(dir_ / "out").empty());
}

TEST_F(HardeningTest, NonFiniteExrTexelsAreCountedAndPoisonTheFilteredImage) {
  writeExrWithNonFinite(dir_ / "nan.exr");
  auto r = render(fileScene("nan.exr", "", R"("hw-bilinear", "hw-trilinear", "trilinear")"), "--exr");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("texture 't' has 3 non-finite texel(s) (NaN or Inf), kept"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sanitize"), std::string::npos) << "says how to fix it: " << r.output;
  EXPECT_NE(r.output.find("hw-trilinear: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pixels are NaN or Inf"), std::string::npos) << r.output;
  EXPECT_GT(nonFiniteInExr(dir_ / "out" / "scene-hw-bilinear.exr"), 0u);
  EXPECT_GT(nonFiniteInExr(dir_ / "out" / "scene-trilinear.exr"), 0u);
}

TEST_F(HardeningTest, SanitizeReplacesNonFiniteTexelsSoFilteredOutputStaysFinite) {
  writeExrWithNonFinite(dir_ / "nan.exr");
  auto r = render(fileScene("nan.exr", R"(, "sanitize": true)", R"("hw-bilinear", "hw-trilinear", "trilinear", "ewa")"),
                  "--exr");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 non-finite texel(s) (NaN or Inf), replaced by 0 (sanitize: true)"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("pixels are NaN or Inf"), std::string::npos) << r.output;
  for (const char* mode : {"hw-bilinear", "hw-trilinear", "trilinear", "ewa"})
    EXPECT_EQ(nonFiniteInExr(dir_ / "out" / ("scene-" + std::string(mode) + ".exr")), 0u) << mode;
}

TEST_F(HardeningTest, SanitizeIsABooleanOfFileTexturesOnly) {
  writeExrWithNonFinite(dir_ / "nan.exr");
  auto r = render(fileScene("nan.exr", R"(, "sanitize": "yes")"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("textures.t.sanitize: expected true or false"), std::string::npos) << r.output;
  auto p = render(dir_.write("p.json", R"({"textures": {"t": {"size": [4, 4], "sanitize": true}},
      "objects": [{"shape": "quad", "texture": "t"}], "filters": ["hw-bilinear"]})"));
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("textures.t.sanitize"), std::string::npos) << p.output;
}

TEST(SanitizeTexels, HalfAndFloatNaNAndInfBecomeZero) {
  TexelImage half;
  half.width = 2;
  half.format = TexelFormat::Rgba16F;
  const uint16_t texels[8] = {0x3c00, 0x7e00 /* NaN */, 0x3c00, 0x3c00, 0xfc00 /* -Inf */, 0x0000, 0x7bff, 0x3c00};
  half.bytes.resize(sizeof(texels));
  std::memcpy(half.bytes.data(), texels, sizeof(texels));
  EXPECT_EQ(countNonFiniteTexels(half), 2u);
  EXPECT_EQ(replaceNonFiniteTexels(half), 2u);
  EXPECT_EQ(countNonFiniteTexels(half), 0u);
  uint16_t fixed[8];
  std::memcpy(fixed, half.bytes.data(), sizeof(fixed));
  EXPECT_EQ(fixed[1], 0u);
  EXPECT_EQ(fixed[4], 0u);
  EXPECT_EQ(fixed[6], 0x7bffu) << "65504, the largest finite half, is kept";
  TexelImage rgba8;
  rgba8.format = TexelFormat::Rgba8;
  rgba8.bytes.assign(16, 0xff);
  EXPECT_EQ(countNonFiniteTexels(rgba8), 0u) << "integer texels are always finite";
}

const char* kPlainScene = R"({"image": {"width": 32, "height": 32},
  "textures": {"c": {"pattern": "checkerboard", "size": [16, 16]}},
  "objects": [{"shape": "quad", "texture": "c"}], "filters": ["hw-nearest"]})";

TEST_F(HardeningTest, OutputFolderUnderARegularFileIsABadInput) {
  auto scene = dir_.write("s.json", kPlainScene);
  dir_.write("file.txt", "a file, not a folder");
  for (const std::string& target : {std::string("file.txt"), std::string("file.txt/dir")}) {
    SCOPED_TRACE(target);
    auto r = runCli("render " + quoted(scene) + " -o " + quoted(dir_ / target));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("file.txt"), std::string::npos) << r.output;
    EXPECT_EQ(lines(r.output), 1u) << r.output;
  }
  std::ifstream in(dir_ / "file.txt");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "a file, not a folder");
}

TEST_F(HardeningTest, OutputFolderThatRootCannotWriteEitherIsFoundBeforeRendering) {
  // Tests run as root in CI, where permission bits stop nothing; /proc refuses new files to root
  // too. A plain access() check would pass it and fail only at the first image.
  auto scene = dir_.write("s.json", kPlainScene);
  auto r = runCli("render " + quoted(scene) + " -o /proc");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/proc: output directory is not writable"), std::string::npos) << r.output;
  EXPECT_EQ(lines(r.output), 1u) << r.output;
  auto g = runCli("check " + quoted(scene) + " --update --golden /proc/texfilter-golden -o " + quoted(dir_ / "out"));
  EXPECT_EQ(g.exit_code, 2) << g.output;
  EXPECT_NE(g.output.find("/proc/texfilter-golden"), std::string::npos) << g.output;
}

TEST_F(HardeningTest, AMillionObjectsIsAClearLimitErrorNotAnOutOfMemoryKill) {
  std::string text = R"({"textures": {"c": {"size": [4, 4]}}, "filters": ["hw-nearest"], "objects": [)";
  for (size_t i = 0; i < 1000000; ++i)
    text += i ? R"(,{"shape":"quad","texture":"c"})" : R"({"shape":"quad","texture":"c"})";
  text += "]}";
  // 31 MB: beyond the 16 MiB file limit, so it is refused before parsing; a compact one of
  // "{}" objects reaches the object-count check (tests/scene_parser_test.cpp).
  auto big = runCli("render " + quoted(dir_.write("million.json", text)) + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(big.exit_code, 2) << big.output;
  EXPECT_NE(big.output.find("the limit is 16777216"), std::string::npos) << big.output;
  std::string compact = R"({"textures": {"c": {"size": [4, 4]}}, "filters": ["hw-nearest"], "objects": [{})";
  for (size_t i = 1; i < 1000000; ++i) compact += ",{}";
  compact += "]}";
  auto r = runCli("render " + quoted(dir_.write("compact.json", compact)) + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("objects: scene has 1000000 objects; the limit is 4096"), std::string::npos) << r.output;
  EXPECT_EQ(lines(r.output), 1u);
  EXPECT_TRUE(files(dir_ / "out").empty());
}

// No device without samplerAnisotropy is at hand (lavapipe and SwiftShader have it), so a test-only
// environment switch hides the feature: TEXFILTER_TEST_HIDE_FEATURES=samplerAnisotropy.
TEST_F(HardeningTest, DeviceWithoutSamplerAnisotropySkipsHardwareAnisoAndRunsTheRest) {
  auto scene = dir_.write("s.json", R"({"image": {"width": 32, "height": 32},
    "textures": {"c": {"pattern": "checkerboard", "size": [16, 16]}},
    "objects": [{"shape": "plane", "texture": "c"}], "filters": ["hw-trilinear", "hw-aniso-8"]})");
  const std::string hide = "env TEXFILTER_TEST_HIDE_FEATURES=samplerAnisotropy";
  auto r = render(scene, "", hide);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("lacks samplerAnisotropy, which filter mode 'hw-aniso-8' needs; it is skipped"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "s-hw-trilinear.png")) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "s-hw-aniso-8.png")) << r.output;
  // Nothing left to run: one line, exit 3, no image.
  auto none = render(scene, "--filter hw-aniso-8", hide);
  EXPECT_EQ(none.exit_code, 3) << none.output;
  EXPECT_NE(none.output.find("can run none of the scene's filter modes (hw-aniso-8)"), std::string::npos)
      << none.output;
  // Our own aniso-8 shader needs no sampler feature.
  auto custom = render(scene, "--filter hw-trilinear,aniso-8", hide);
  EXPECT_EQ(custom.exit_code, 0) << custom.output;
  EXPECT_EQ(custom.output.find("warning"), std::string::npos) << custom.output;
  // Without the switch the hardware mode works.
  EXPECT_EQ(render(scene).exit_code, 0);
}

}  // namespace
}  // namespace tf::test
