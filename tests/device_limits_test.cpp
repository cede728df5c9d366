// Scenes past the device's limits (render/device_fit.h): an image whose RGBA32F colour target is
// more than one allocation may be, a 16384^2 rgba32f texture, a 16384^2 image file loaded as
// rgba32f (4 GiB once decoded), and GIF headers stating 65535x65535 or no pixels (GIF is now
// refused as a format). Each used to
// end in exit 3 with a raw Vulkan message, an "internal error", or after decoding gigabytes; now
// each is exit 2 with one line naming the scene file, the field and the limit, before anything
// large is allocated: the child's peak resident memory is measured (wait4) and must stay small.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <fstream>

#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

// What lavapipe with the validation layer takes to start and refuse a scene is about 200 MB; a
// refused allocation of the sizes below would be 2 GiB or more.
constexpr long kSmallPeakKb = 600 * 1024;

struct CliRun {
  int exit_code = -1;
  std::string output;
  long peak_rss_kb = 0;  // the child's own peak resident memory
};

// `texfilter ARGS...` with stdout and stderr into a file; wait4 gives the child's peak RSS.
CliRun runTexfilter(const std::vector<std::string>& args, const fs::path& log) {
  CliRun run;
  pid_t pid = ::fork();
  if (pid == 0) {
    int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(TEXFILTER_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::alarm(120);  // a hang fails the test rather than the suite
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  ::wait4(pid, &status, 0, &usage);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.peak_rss_kb = usage.ru_maxrss;
  std::ifstream in(log);
  run.output.assign(std::istreambuf_iterator<char>(in), {});
  return run;
}

const char* kLimitsScene = R"({
  "image": {"width": WIDTH, "height": HEIGHT},
  "camera": {"position": [0, 0, 2.42], "fov_y": 45},
  "textures": {"t": TEXTURE},
  "objects": [{"shape": "quad", "texture": "t"}],
  "filters": ["FILTER"]
})";

std::string limitsScene(const std::string& texture, int width = 32, int height = 32,
                        const std::string& filter = "hw-bilinear") {
  std::string text = kLimitsScene;
  auto put = [&](const std::string& key, const std::string& value) { text.replace(text.find(key), key.size(), value); };
  put("WIDTH", std::to_string(width));
  put("HEIGHT", std::to_string(height));
  put("TEXTURE", texture);
  put("FILTER", filter);
  return text;
}

const std::string kSmallTexture = R"({"type": "procedural", "pattern": "checkerboard", "size": [16, 16]})";

// A 1-bit greyscale PNG of width x height zero pixels in stored (uncompressed) deflate blocks:
// 16384^2 is 33.6 MB on disk, written in a fraction of a second, without zlib.
void writeBlackPng(const fs::path& path, uint32_t width, uint32_t height) {
  std::array<uint32_t, 256> crc_table{};
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    crc_table[n] = c;
  }
  std::ofstream out(path, std::ios::binary);
  auto be32 = [](std::string& s, uint32_t v) {
    for (int i = 3; i >= 0; --i) s.push_back(char((v >> (8 * i)) & 0xFF));
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    std::string bytes;
    be32(bytes, uint32_t(data.size()));
    std::string body = type + data;
    uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char ch : body) crc = crc_table[(crc ^ ch) & 0xFF] ^ (crc >> 8);
    bytes += body;
    be32(bytes, crc ^ 0xFFFFFFFFu);
    out.write(bytes.data(), std::streamsize(bytes.size()));
  };
  out.write("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  be32(ihdr, width);
  be32(ihdr, height);
  ihdr += std::string("\x01\x00\x00\x00\x00", 5);  // bit depth 1, greyscale, deflate, no filter, no interlace
  chunk("IHDR", ihdr);
  // The raw data is all zeros (filter byte 0 and black pixels): its Adler-32 is s1 = 1, s2 = N.
  const uint64_t raw = uint64_t(height) * (1 + (width + 7) / 8);
  std::string zlib = "\x78\x01";
  const std::string zeros(65535, '\0');
  for (uint64_t left = raw; left > 0;) {
    const uint32_t n = uint32_t(std::min<uint64_t>(left, 65535));
    left -= n;
    zlib.push_back(left == 0 ? 1 : 0);
    zlib.push_back(char(n & 0xFF));
    zlib.push_back(char(n >> 8));
    zlib.push_back(char(~n & 0xFF));
    zlib.push_back(char((~n >> 8) & 0xFF));
    zlib.append(zeros, 0, n);
  }
  be32(zlib, uint32_t((raw % 65521) << 16 | 1));
  chunk("IDAT", zlib);
  chunk("IEND", "");
}

class DeviceLimitsTest : public ::testing::Test {
 protected:
  CliRun render(const fs::path& scene_file) {
    return runTexfilter({"render", scene_file.string(), "-o", (dir_ / "out").string(), "--no-contact-sheet"},
                        dir_ / "log.txt");
  }
  void expectRefused(const CliRun& r, const std::string& message) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(r.output.find("vkAllocateMemory"), std::string::npos) << r.output;
    EXPECT_LT(r.peak_rss_kb, kSmallPeakKb) << "nothing large may be allocated before the refusal";
    EXPECT_FALSE(fs::exists(dir_ / "out") && !fs::is_empty(dir_ / "out")) << "no partial output";
  }
  TempDir dir_;
};

// lavapipe can allocate at most 2 GiB at once (maxMemoryAllocationSize): a 16384^2 RGBA32F
// colour target is 4 GiB and ended in a raw allocation failure (exit 3).
TEST_F(DeviceLimitsTest, AnImageWhoseColourTargetExceedsOneAllocationIsRefused) {
  fs::path file = dir_.write("huge.json", limitsScene(kSmallTexture, 16384, 16384));
  expectRefused(render(file), file.string() +
                                  ": image: a 16384x16384 RGBA32F colour target needs 4294967296 bytes, "
                                  "more than this device's maxMemoryAllocationSize");
}

TEST_F(DeviceLimitsTest, ARgba32fTextureOfOneAllocationTooManyIsRefused) {
  fs::path file = dir_.write(
      "tex.json",
      limitsScene(R"({"type": "procedural", "pattern": "checkerboard", "size": [16384, 16384], "format": "rgba32f"})"));
  expectRefused(render(file), file.string() + ": textures.t.size: a 16384x16384 rgba32f texture");
}

// Checked from the header: without it the 16384^2 file was decoded to 4 GiB of rgba32f first.
TEST_F(DeviceLimitsTest, AnImageFileTooLargeForTheDeviceIsRefusedFromItsHeader) {
  writeBlackPng(dir_ / "big.png", 16384, 16384);
  fs::path file = dir_.write("file.json", limitsScene(R"({"type": "file", "path": "big.png", "format": "rgba32f"})"));
  expectRefused(render(file), file.string() + ": textures.t.path: a 16384x16384 rgba32f texture");
}

// A GIF stating 65535x65535 made OpenImageIO throw std::length_error inside open() ("internal
// error: vector::_M_default_append", exit 3); GIF is not an accepted format now
// (texture/image_formats.h), so both are refused from their first bytes, before any decoder runs.
TEST_F(DeviceLimitsTest, GifHeadersStatingImpossibleSizesAreOneLineErrors) {
  for (const auto& [name, size, message] : std::vector<std::tuple<std::string, std::array<uint16_t, 2>, std::string>>{
           {"wide.gif", {65535, 65535}, "GIF files are not accepted"},
           {"empty.gif", {0, 0}, "GIF files are not accepted"}}) {
    std::string gif = "GIF89a";
    for (uint16_t v : {size[0], size[1]}) gif += std::string{char(v & 0xFF), char(v >> 8)};
    gif += std::string("\x00\x00\x00", 3);          // no colour table
    gif += std::string("\x2c\x00\x00\x00\x00", 5);  // image descriptor at 0,0
    for (uint16_t v : {size[0], size[1]}) gif += std::string{char(v & 0xFF), char(v >> 8)};
    gif += std::string("\x00\x02\x00\x3b", 4);  // LZW size 2, no data, trailer
    dir_.write(name, gif);
    fs::path file = dir_.write("gif.json", limitsScene(R"({"type": "file", "path": ")" + name + "\"}"));
    expectRefused(render(file), file.string() + ": " + (dir_ / name).string() + ": textures.t.path: " + message);
  }
}

// The check counts bytes rather than refusing large sizes as such: a 2048^2 rgba32f texture
// (64 MiB, far under the 2 GiB) still renders.
TEST_F(DeviceLimitsTest, ATextureUnderTheLimitsStillRenders) {
  fs::path file = dir_.write(
      "edge.json",
      limitsScene(R"({"type": "procedural", "pattern": "checkerboard", "size": [2048, 2048], "format": "rgba32f"})"));
  CliRun r = render(file);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out/edge-hw-bilinear.png")) << r.output;
}

// One budget per scene: what the scene needs on the device all together (an estimate from the
// image, the textures with their mip chains and tables, and the meshes' segment counts) may not
// exceed the largest device-local heap (2 GiB on lavapipe). 256 spheres of 1024x1024 segments and
// 64 procedural 8192^2 textures ended in a raw vkAllocateMemory failure (exit 3).
std::string manyObjects(const std::string& textures, const std::string& object, int count) {
  std::string objects;
  for (int i = 0; i < count; ++i) {
    std::string o = object;
    for (size_t at; (at = o.find("INDEX")) != std::string::npos;) o.replace(at, 5, std::to_string(i));
    objects += (i ? ", " : "") + o;
  }
  return R"({"image": {"width": 32, "height": 32}, "camera": {"position": [0, 0, 3]}, "textures": {)" + textures +
         R"(}, "objects": [)" + objects + R"(], "filters": ["hw-bilinear"]})";
}

TEST_F(DeviceLimitsTest, SpheresWhoseMeshesExceedTheHeapAreRefusedBeforeAnyIsBuilt) {
  fs::path file = dir_.write(
      "spheres.json", manyObjects(R"("t": {"pattern": "checkerboard", "size": [16, 16]})",
                                  R"({"shape": "sphere", "texture": "t", "segments": 1024, "rings": 1024})", 64));
  expectRefused(render(file), file.string() + ": the scene needs about ");
  EXPECT_NE(render(file).output.find("more than this device's largest memory heap"), std::string::npos);
}

TEST_F(DeviceLimitsTest, TexturesThatTogetherExceedTheHeapAreRefused) {
  std::string textures;
  for (int i = 0; i < 48; ++i)
    textures += (i ? ", " : "") + ("\"t" + std::to_string(i) + "\": {\"pattern\": \"noise\", \"size\": [4096, 4096]}");
  fs::path file = dir_.write("textures.json", manyObjects(textures, R"({"shape": "quad", "texture": "tINDEX"})", 48));
  expectRefused(render(file), file.string() + ": the scene needs about ");
}

// Each texture within its own steps * texels bound, two together past the scene's.
TEST_F(DeviceLimitsTest, ReactionDiffusionStepsHaveOneBudgetPerScene) {
  std::string rd = R"({"pattern": "reaction_diffusion", "size": [4096, 4096], "reaction_diffusion": {"steps": 200}})";
  fs::path two =
      dir_.write("two.json", manyObjects("\"a\": " + rd + ", \"b\": " + rd,
                                         R"({"shape": "quad", "texture": "a"}, {"shape": "quad", "texture": "b"})", 1));
  expectRefused(render(two), two.string() +
                                 ": textures: the reaction_diffusion textures the objects use need 6710886400 "
                                 "steps * texels together; the limit per scene is 4294967296");
}

// A 300 KB description took 96 s and 3.4 GB in the contact sheet.
TEST_F(DeviceLimitsTest, ADescriptionLongerThanItsBoundIsRefused) {
  std::string text = limitsScene(kSmallTexture);
  text.insert(1, "\"description\": \"" + std::string(5000, 'x') + "\", ");
  fs::path file = dir_.write("long.json", text);
  expectRefused(render(file), file.string() + ": description: is 5000 bytes; at most 4096");
  text = limitsScene(kSmallTexture);
  text.insert(1, "\"description\": \"" + std::string(4096, 'x') + "\", ");
  fs::path at_bound = dir_.write("bound.json", text);
  EXPECT_EQ(render(at_bound).exit_code, 0);
}

}  // namespace
}  // namespace tf::test
