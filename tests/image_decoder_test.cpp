// Untrusted image decoders: only PNG, JPEG, OpenEXR, TIFF and Radiance HDR reach a decoder
// (recognised by content; the crafted BMP and DDS headers that crash OpenImageIO 2.4's readers are
// refused first), files of those formats cut short are refused, and the decoder runs in a child
// process whose crash, hang or runaway allocation is a one-line exit 2 naming the scene and the
// image. Stand-in decoders (TEXFILTER_IMAGE_DECODER: a script that crashes or sleeps) test the
// child handling without depending on a decoder bug; the memory limit is tested with the real one.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <random>

#include "core/errors.h"
#include "render/device_fit.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "texture/decoder_process.h"
#include "texture/image_formats.h"
#include "texture/open_image_files.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }
size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

// The texfilter these tests start renders through the Vulkan driver, which keeps allocations
// until exit (tools/test_sanitize.sh): in a sanitizer build it runs without leak detection, while
// this process (the in-process tests of the decoder and its waiting set) stays leak-checked.
#if defined(__SANITIZE_ADDRESS__)
const std::string kCliEnv = "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1 ";
#else
const std::string kCliEnv;
#endif

class ImageDecoderTest : public ::testing::Test {
 protected:
  // A scene of one quad textured with `image` (a name in dir_).
  fs::path sceneFor(const std::string& image) {
    return dir_.write(image + ".json", R"({"image": {"width": 16, "height": 16},
      "textures": {"t": {"type": "file", "path": ")" +
                                           image + R"("}},
      "objects": [{"shape": "quad", "texture": "t"}], "filters": ["hw-bilinear"]})");
  }
  // `texfilter render` of `image`'s scene under a 120 s bound, `env` before it.
  CommandResult render(const std::string& image, const std::string& env = "") {
    fs::remove_all(dir_ / "out");
    return runShell(kCliEnv + env + " timeout 120 " + std::string(TEXFILTER_CLI) + " render " + quote(sceneFor(image)) +
                    " -o " + quote(dir_ / "out"));
  }
  bool noOutput() {
    std::error_code ec;
    return !fs::exists(dir_ / "out", ec) || fs::is_empty(dir_ / "out", ec);
  }
  // A refusal: exit 2, one line naming the scene file and the image, `expected` in it, nothing written.
  void expectRefused(const CommandResult& r, const std::string& image, const std::string& expected) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find((dir_ / (image + ".json")).string() + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find((dir_ / image).string() + ": textures.t.path: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_TRUE(noOutput()) << "an image was written for a refused texture";
  }
  // A 48x40 image of random texels in `name`'s format (by extension), written by OpenImageIO.
  fs::path writeNoise(const std::string& name, int channels, OIIO::TypeDesc type, bool tiled = false) {
    const fs::path path = dir_ / name;
    auto out = OIIO::ImageOutput::create(path.string());
    EXPECT_TRUE(out) << name;
    OIIO::ImageSpec spec(48, 40, channels, type);
    if (tiled) spec.tile_width = spec.tile_height = 16;
    EXPECT_TRUE(out->open(path.string(), spec)) << out->geterror();
    std::vector<float> pixels(size_t(48) * 40 * channels);
    std::mt19937 random(7);
    for (float& v : pixels) v = float(random() % 1000) / 1000.0f;
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) << out->geterror();
    out->close();
    return path;
  }
  TempDir dir_;
};

// A BMP whose info header says RLE8 with a palette (OpenImageIO 2.4's BMP reader corrupted the heap
// on such a header) and a DDS whose pixel format has RGB set and every bit mask zero (its DDS reader
// crashed): refused from their first bytes, with TEXFILTER_IMAGE_DECODER pointing nowhere to show
// that no decoder was started for them. GIF, ICO, IFF, PSD and a TGA (no signature) likewise.
TEST_F(ImageDecoderTest, FormatsOutsideTheAllowListAreRefusedBeforeAnyDecoderRuns) {
  std::string bmp = "BM" + std::string(12, '\0');  // file header; then BITMAPINFOHEADER
  const uint32_t info[10] = {40, 16, 16, 1u | 8u << 16, 1 /* BI_RLE8 */, 64, 0, 0, 0x7fffffff, 0};
  bmp.append(reinterpret_cast<const char*>(info), sizeof(info));
  bmp += std::string(64, '\x01');
  dir_.write("rle8.bmp", bmp);
  std::string dds = "DDS ";
  uint32_t header[31] = {124, 0x1007, 16, 16, 64, 0, 0};
  header[18] = 32;    // pixel format size
  header[19] = 0x40;  // DDPF_RGB
  header[21] = 32;    // bits per pixel; the four masks stay 0
  dds.append(reinterpret_cast<const char*>(header), sizeof(header));
  dds += std::string(1024, '\x7f');
  dir_.write("masks.dds", dds);
  dir_.write("a.gif", std::string("GIF89a\x10\x00\x10\x00\x00\x00\x00", 13) + "\x2c" + std::string(9, '\0') + "\x3b");
  dir_.write("a.ico", std::string("\0\0\1\0\1\0", 6) + std::string(40, '\0'));
  dir_.write("a.iff", "FORM" + std::string(40, '\0'));
  dir_.write("a.psd", "8BPS" + std::string(40, '\0'));
  dir_.write("a.tga", std::string("\0\0\2\0\0\0\0\0\0\0\0\0\x10\0\x10\0\x20\0", 18) + std::string(1024, '\x40'));
  const std::string nowhere = "TEXFILTER_IMAGE_DECODER=/nonexistent/texfilter-decode";
  expectRefused(render("rle8.bmp", nowhere), "rle8.bmp", "BMP files are not accepted");
  expectRefused(render("masks.dds", nowhere), "masks.dds", "DDS files are not accepted");
  expectRefused(render("a.gif", nowhere), "a.gif", "GIF files are not accepted");
  expectRefused(render("a.ico", nowhere), "a.ico", "ICO files are not accepted");
  expectRefused(render("a.iff", nowhere), "a.iff", "IFF files are not accepted");
  expectRefused(render("a.psd", nowhere), "a.psd", "PSD files are not accepted");
  expectRefused(render("a.tga", nowhere), "a.tga", "not an accepted image format");
  const auto r = render("a.tga", nowhere);
  EXPECT_NE(r.output.find("PNG, JPEG, OpenEXR, TIFF or Radiance HDR"), std::string::npos) << r.output;
}

// The format is the content's: a PNG called .bmp renders, a BMP called .png does not.
TEST_F(ImageDecoderTest, TheFormatIsJudgedByContentNotByName) {
  writeNoise("real.png", 3, OIIO::TypeDesc::UINT8);
  fs::copy_file(dir_ / "real.png", dir_ / "png-named.bmp");
  const auto ok = render("png-named.bmp");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  dir_.write("bmp-named.png", "BM" + std::string(200, '\0'));
  expectRefused(render("bmp-named.png"), "bmp-named.png", "BMP files are not accepted");
  // The signatures, one by one.
  for (auto [bytes, format] :
       std::vector<std::pair<std::string, ImageFileFormat>>{{"\x89PNG\r\n\x1a\n", ImageFileFormat::Png},
                                                            {"\xff\xd8\xff\xe0", ImageFileFormat::Jpeg},
                                                            {"\x76\x2f\x31\x01", ImageFileFormat::OpenExr},
                                                            {std::string("II\x2a\0", 4), ImageFileFormat::Tiff},
                                                            {std::string("MM\0\x2a", 4), ImageFileFormat::Tiff},
                                                            {std::string("II\x2b\0", 4), ImageFileFormat::Tiff},
                                                            {"#?RADIANCE\n", ImageFileFormat::RadianceHdr},
                                                            {"#?RGBE\n", ImageFileFormat::RadianceHdr}})
    EXPECT_EQ(acceptedImageFormat(dir_.write("sig", bytes + std::string(16, '\0')), ""), format) << bytes;
  EXPECT_THROW(acceptedImageFormat(dir_.write("sig", "P6\n4 4\n255\n"), ""), InputError);
}

// Every accepted format cut to 60% of its length: refused (exit 2, one line), while the whole
// file renders. (DDS, ICO, IFF and Zfile files cut short rendered as if whole; they are refused
// altogether now.)
TEST_F(ImageDecoderTest, TruncatedFilesOfEveryAcceptedFormatAreRefused) {
  struct Case {
    const char* name;
    int channels;
    OIIO::TypeDesc type;
    bool tiled;
  };
  for (const Case& c :
       {Case{"a.png", 3, OIIO::TypeDesc::UINT8, false}, Case{"a16.png", 4, OIIO::TypeDesc::UINT16, false},
        Case{"a.jpg", 3, OIIO::TypeDesc::UINT8, false}, Case{"a.exr", 4, OIIO::TypeDesc::HALF, false},
        Case{"tiled.exr", 3, OIIO::TypeDesc::FLOAT, true}, Case{"a.tif", 3, OIIO::TypeDesc::UINT16, false},
        Case{"tiled.tif", 4, OIIO::TypeDesc::UINT8, true}, Case{"a.hdr", 3, OIIO::TypeDesc::FLOAT, false}}) {
    SCOPED_TRACE(c.name);
    const fs::path whole = writeNoise(c.name, c.channels, c.type, c.tiled);
    const auto ok = render(c.name);
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
    const std::string bytes = readFile(whole);
    const std::string cut = std::string("cut-") + c.name;
    dir_.write(cut, bytes.substr(0, bytes.size() * 6 / 10));
    expectRefused(render(cut), cut, "");
  }
}

// A stand-in decoder that dies of SIGSEGV (as OpenImageIO's BMP reader did): one line, exit 2.
TEST_F(ImageDecoderTest, ADecoderThatCrashesIsAOneLineError) {
  writeNoise("a.png", 3, OIIO::TypeDesc::UINT8);
  const fs::path script = dir_.write("crash.sh", "#!/bin/sh\nkill -SEGV $$\n");
  ::chmod(script.c_str(), 0755);
  expectRefused(render("a.png", "TEXFILTER_IMAGE_DECODER=" + quote(script)), "a.png",
                "texture decoder crashed (SIGSEGV)");
}

// A stand-in decoder that never answers: stopped at TEXFILTER_DECODE_TIMEOUT_S (1 s here; the
// stand-in sleeps 10 minutes, so the bound cannot be met by chance), one line, exit 2, no process left.
TEST_F(ImageDecoderTest, ADecoderThatHangsIsStoppedAtTheTimeLimit) {
  writeNoise("a.png", 3, OIIO::TypeDesc::UINT8);
  const fs::path marker = dir_ / "hung-decoder-pid";
  const fs::path script = dir_.write("hang.sh", "#!/bin/sh\necho $$ > '" + marker.string() + "'\nexec sleep 600\n");
  ::chmod(script.c_str(), 0755);
  expectRefused(render("a.png", "TEXFILTER_DECODE_TIMEOUT_S=1 TEXFILTER_IMAGE_DECODER=" + quote(script)), "a.png",
                "texture decoder took longer than 1 s");
  const std::string pid = readFile(marker);
  ASSERT_FALSE(pid.empty());
  EXPECT_FALSE(fs::exists("/proc/" + pid.substr(0, pid.find('\n')) + "/cmdline")) << "the decoder is still running";
}

// The limits' variables take whole numbers in range: 2^31 and 2^32 seconds were accepted and
// wrapped the decoder's CPU limit (twice the seconds, in 32 bits) or the limit itself to 0.
TEST(ImageDecoderLimits, TheEnvironmentsLimitsAreWholeNumbersInRange) {
  auto limitsWith = [](const char* name, const char* value) {
    ::setenv(name, value, 1);
    try {
      DecoderLimits limits = decoderLimitsFromEnvironment();
      ::unsetenv(name);
      return limits;
    } catch (...) {
      ::unsetenv(name);
      throw;
    }
  };
  EXPECT_EQ(limitsWith("TEXFILTER_DECODE_TIMEOUT_S", "86400").seconds, 86400u);
  EXPECT_EQ(limitsWith("TEXFILTER_DECODE_MEMORY_MB", "4096").memory_mb, 4096u);
  for (const char* bad : {"2147483648", "4294967296", "86401", "0", "-1", " 5", "5s", "99999999999999999999999"}) {
    try {
      limitsWith("TEXFILTER_DECODE_TIMEOUT_S", bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("TEXFILTER_DECODE_TIMEOUT_S: expected a whole number of seconds from 1 to "
                                           "86400, got '" +
                                           std::string(bad) + "'"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(limitsWith("TEXFILTER_DECODE_MEMORY_MB", "4294967297"), InputError);
}

// The real decoder under TEXFILTER_DECODE_MEMORY_MB=720, given a Radiance HDR header stating
// 8000x8000 (768 MB to read it as float RGB, more than the whole limit): its allocation fails,
// and that is one line, exit 2. (The program and OpenImageIO's libraries take about 550 MB of
// address space before reading a byte, so the limit cannot be much smaller.)
TEST_F(ImageDecoderTest, ADecoderOverItsMemoryLimitIsStopped) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer builds do not limit the decoder's address space";
#endif
  dir_.write("big.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8000 +X 8000\n" + std::string(64, '\0'));
  expectRefused(render("big.hdr", "TEXFILTER_DECODE_MEMORY_MB=720"), "big.hdr", "texture decoder exceeded 720 MB");
  // Without the override the limit follows the header (1024 MB + 4x the 1 GB image): the decoder
  // gets to read it and finds the file short.
  expectRefused(render("big.hdr"), "big.hdr", "cannot decode image (corrupt or truncated)");
}

// Each file texture starts the decoder once: the decoder that read its header for the scene's
// checks (device limits, the scene's budget) is the one that then decodes it. A stand-in decoder
// logs every start (its mode and field) and runs the real one; without the staged run each file
// started it twice ("header", then "image" or "levels").
TEST_F(ImageDecoderTest, EachImageFileStartsTheDecoderOnce) {
  writeNoise("a.png", 3, OIIO::TypeDesc::UINT8);
  writeNoise("b.exr", 4, OIIO::TypeDesc::HALF);
  writeNoise("c.tif", 3, OIIO::TypeDesc::UINT16);
  const fs::path log = dir_ / "starts.log";
  const fs::path real = fs::path(TEXFILTER_CLI).parent_path() / "texfilter-decode";
  ASSERT_TRUE(fs::exists(real)) << real;
  const fs::path script = dir_.write(
      "logging.sh", "#!/bin/sh\necho \"$1 $3\" >> '" + log.string() + "'\nexec " + quote(real) + " \"$@\"\n");
  ::chmod(script.c_str(), 0755);
  for (const std::string filters : {R"("hw-bilinear")", R"("hw-bilinear", "trilinear")"}) {
    fs::remove(log);
    const fs::path scene = dir_.write("three.json", R"({"image": {"width": 16, "height": 16},
      "textures": {"a": {"type": "file", "path": "a.png"}, "b": {"type": "file", "path": "b.exr"},
                   "c": {"type": "file", "path": "c.tif"}},
      "objects": [{"shape": "quad", "texture": "a"}, {"shape": "quad", "texture": "b"},
                  {"shape": "quad", "texture": "c"}, {"shape": "quad", "texture": "a"}],
      "filters": [)" + filters + "]}");
    fs::remove_all(dir_ / "out");
    const auto r = runShell(kCliEnv + "TEXFILTER_IMAGE_DECODER=" + quote(script) + " timeout 120 " +
                            std::string(TEXFILTER_CLI) + " render " + quote(scene) + " -o " + quote(dir_ / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string starts = readFile(log);
    EXPECT_EQ(lineCount(starts), 3u) << filters << ": decoder starts:\n" << starts;
    for (const char* texture : {"a", "b", "c"})
      EXPECT_NE(starts.find("staged textures." + std::string(texture) + ".path\n"), std::string::npos) << starts;
  }
}

// A header past the device's limits or the scene's budget stops its decoder before a pixel is
// decoded (the decoder was started once and never told to go on); a header that fits is decoded
// by the decoder that read it.
TEST_F(ImageDecoderTest, AHeaderPastTheDeviceOrTheBudgetStopsItsDecoderBeforeAnyPixel) {
  writeNoise("a.png", 3, OIIO::TypeDesc::UINT8);  // 48x40, read as RGBA8: 7680 bytes
  const SceneDesc scene = loadSceneFile(sceneFor("a.png"));
  DeviceCapacity device{"a stated device", 4096, 32, 256, 1ull << 30, 1ull << 27, 1ull << 30};
  auto refusal = [&](const DeviceCapacity& capacity) {
    const DecoderCounts before = decoderCounts();
    std::string message;
    {
      OpenImageFiles files;
      try {
        checkSceneFitsDevice(scene, capacity, false, false, &files);
      } catch (const InputError& e) {
        message = e.what();
      }
    }
    const DecoderCounts after = decoderCounts();
    EXPECT_EQ(after.starts - before.starts, 1u) << message;
    EXPECT_EQ(after.decodes - before.decodes, 0u) << message;
    return message;
  };
  EXPECT_NE(refusal(device).find("width 48 exceeds this device's maxImageDimension2D 32"), std::string::npos);
  // Each part fits a heap of 10000 bytes (the 16x16 image and depth buffer: 5120, the texture
  // 7680), together not.
  device.max_image_2d = 4096;
  device.largest_device_heap = 10000;
  EXPECT_NE(refusal(device).find("the scene needs about 1"), std::string::npos);

  device.largest_device_heap = 1ull << 30;
  const DecoderCounts before = decoderCounts();
  OpenImageFiles files;
  checkSceneFitsDevice(scene, device, false, false, &files);
  EXPECT_EQ(files.waiting(), 1u);
  const TexelImage image = files.loadImage(scene.textures.at("t").path, 4096, "textures.t.path", std::nullopt);
  EXPECT_EQ(image.width, 48u);
  EXPECT_EQ(image.height, 40u);
  EXPECT_EQ(image.bytes.size(), 48u * 40 * 4);
  EXPECT_EQ(files.waiting(), 0u);
  const DecoderCounts after = decoderCounts();
  EXPECT_EQ(after.starts - before.starts, 1u);
  EXPECT_EQ(after.decodes - before.decodes, 1u);
}

// Past OpenImageFiles::kMaxWaiting file textures the headers of the rest are read by a decoder
// that stops after it; each texture still decodes, the extra ones through a second start.
TEST_F(ImageDecoderTest, FileTexturesPastTheWaitingBoundStillDecode) {
  const fs::path image = writeNoise("a.png", 3, OIIO::TypeDesc::UINT8);
  const size_t count = OpenImageFiles::kMaxWaiting + 2;
  const DecoderCounts before = decoderCounts();
  OpenImageFiles files;
  for (size_t i = 0; i < count; ++i)
    EXPECT_EQ(files.readHeader(image, 4096, "textures.t" + std::to_string(i) + ".path", std::nullopt).width, 48u);
  EXPECT_EQ(files.waiting(), OpenImageFiles::kMaxWaiting);
  for (size_t i = 0; i < count; ++i)
    EXPECT_EQ(files.loadImage(image, 4096, "textures.t" + std::to_string(i) + ".path", std::nullopt).height, 40u);
  EXPECT_EQ(files.waiting(), 0u);
  const DecoderCounts after = decoderCounts();
  EXPECT_EQ(after.starts - before.starts, count + 2);
  EXPECT_EQ(after.decodes - before.decodes, count);
}

}  // namespace
}  // namespace tf::test
