// Command-line values and messages: NaN and infinite float options, duplicate filter modes
// (also under another spelling), output and golden folders checked before any work, duplicate
// keys in tolerance.json, `compare` on a scene that lists only hardware modes, and error text
// that is one bounded line, escapes invalid UTF-8 and names the scene as well as the image.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/errors.h"
#include "core/printable_text.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

std::string sceneWithFilters(
    const std::string& filters,
    const std::string& texture = R"({"type": "procedural", "pattern": "checkerboard", "size": [16, 16]})") {
  return R"({"image": {"width": 32, "height": 24}, "camera": {"position": [0, 1, 3], "target": [0, 0, 0]},
    "textures": {"t": )" +
         texture + R"(},
    "objects": [{"shape": "plane", "texture": "t", "transform": {"scale": [4, 1, 4]}}],
    "filters": )" +
         filters + "}";
}

class MessagesAndValuesTest : public ::testing::Test {
 protected:
  // `texfilter ARGS` under a 60 s bound: before the fixes `watch --timeout nan` ran for ever.
  static CommandResult runCli(const std::string& args) {
    return runShell("timeout 60 " + std::string(TEXFILTER_CLI) + " " + args);
  }
  void writePng(const fs::path& path, int w, int h) {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
    std::vector<uint8_t> pixels(size_t(w) * h * 4, 128);
    ASSERT_TRUE(out->open(path.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    out->close();
  }
  // One line on stderr, exit 2, and `text` in it.
  void expectBadInput(const CommandResult& r, const std::string& text) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find(text), std::string::npos) << "'" << text << "' in: " << r.output;
  }
  // A command-line value CLI11 refuses: exit 2 and `text` (CLI11's usage-error layout is
  // main.cpp's business, so the line count is not checked here).
  void expectUsageError(const CommandResult& r, const std::string& text) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(text), std::string::npos) << "'" << text << "' in: " << r.output;
  }
  TempDir dir_;
};

TEST_F(MessagesAndValuesTest, NanAndInfiniteFloatOptionsAreRejected) {
  fs::path scene = dir_.write("s.json", sceneWithFilters(R"(["hw-bilinear"])"));
  for (const std::string value : {"nan", "inf", "-nan", "1e999"}) {
    SCOPED_TRACE(value);
    expectUsageError(runCli("watch " + quoted(scene) + " -o " + quoted(dir_ / "w") + " --timeout " + value),
                     "--timeout: expected a positive finite number, got '" + value + "'");
    expectUsageError(runCli("bench " + quoted(scene) + " -o " + quoted(dir_ / "b") + " --reference-density " + value),
                     "--reference-density: expected a finite number from 0.0625 to 64, got '" + value + "'");
    expectUsageError(runCli("view " + quoted(scene) + " --diff-gain " + value),
                     "--diff-gain: expected a positive finite number, got '" + value + "'");
  }
  expectUsageError(runCli("watch " + quoted(scene) + " -o " + quoted(dir_ / "w") + " --timeout 0"), "--timeout");
  auto ok = runCli("watch " + quoted(scene) + " -o " + quoted(dir_ / "w") + " --timeout 0.2");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST_F(MessagesAndValuesTest, AFilterModeListedTwiceUnderAnySpellingIsRejected) {
  fs::path scene = dir_.write("s.json", sceneWithFilters(R"(["hw-bilinear"])"));
  expectBadInput(
      runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --filter hw-bilinear,hw-bilinear"),
      "--filter: filter mode 'hw-bilinear' is listed twice");
  expectBadInput(runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --filter hw-aniso-2,hw-aniso-02"),
                 "--filter: filter mode 'hw-aniso-02' (hw-aniso-2) is listed twice");
  fs::path twice = dir_.write("twice.json", sceneWithFilters(R"(["hw-aniso-2", "hw-aniso-02"])"));
  expectBadInput(runCli("render " + quoted(twice) + " -o " + quoted(dir_ / "out")), "filters[1]");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // One spelling of each mode: the image is named after it.
  auto r = runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --filter hw-aniso-02");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out/s-hw-aniso-2.png")) << r.output;
}

// The folder of -o is checked first: with a corrupt input image, the error is the folder's,
// so nothing was decoded or built before it.
TEST_F(MessagesAndValuesTest, MipsAndSatRefuseAMissingOutputFolderBeforeAnyWork) {
  dir_.write("corrupt.png", std::string("\x89PNG\r\n\x1a\n", 8) + "not a png at all");
  for (const std::string command : {"mips", "sat"}) {
    SCOPED_TRACE(command);
    fs::path out = dir_ / "missing/sub/out.exr";
    auto r = runCli(command + " " + quoted(dir_ / "corrupt.png") + " -o " + quoted(out));
    expectBadInput(r, "-o: the folder " + out.parent_path().string() + " does not exist");
    EXPECT_EQ(r.output.find("corrupt.png"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir_ / "missing"));
  }
}

TEST_F(MessagesAndValuesTest, CheckWithAGoldenFileNotAFolderIsABadInput) {
  fs::path scene = dir_.write("s.json", sceneWithFilters(R"(["hw-bilinear"])"));
  fs::path file = dir_.write("golden.txt", "not a folder");
  for (const std::string extra : {"", " --update"}) {
    auto r = runCli("check " + quoted(scene) + " --golden " + quoted(file) + " -o " + quoted(dir_ / "out") + extra);
    expectBadInput(r, "--golden: not a folder");
  }
  EXPECT_EQ(readFile(file), "not a folder");
}

TEST_F(MessagesAndValuesTest, ToleranceJsonWithADuplicateKeyIsABadInput) {
  fs::path scene = dir_.write("s.json", sceneWithFilters(R"(["hw-bilinear"])"));
  ASSERT_EQ(runCli("check " + quoted(scene) + " --golden " + quoted(dir_ / "golden") + " --update").exit_code, 0);
  dir_.write("golden/s/tolerance.json", R"({"max_channel_difference": 255, "max_channel_difference": 0})");
  auto r = runCli("check " + quoted(scene) + " --golden " + quoted(dir_ / "golden") + " -o " + quoted(dir_ / "out"));
  expectBadInput(r, "tolerance.json: max_channel_difference: duplicate key");
}

TEST_F(MessagesAndValuesTest, CompareOnHardwareModesComparesTheirPairsOnly) {
  fs::path hw = dir_.write("hw.json", sceneWithFilters(R"(["hw-bilinear", "hw-nearest", "bilinear"])"));
  auto r = runCli("compare " + quoted(hw) + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("hw-bilinear"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hw-nearest"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("aniso"), std::string::npos) << "only the listed pairs: " << r.output;
  EXPECT_EQ(r.output.find("trilinear"), std::string::npos) << r.output;
  size_t rows = 0;
  for (size_t at = r.output.find("\nhw "); at != std::string::npos; at = r.output.find("\nhw ", at + 1)) ++rows;
  EXPECT_EQ(rows, 2u) << "bilinear (listed, and the twin of hw-bilinear) is compared once: " << r.output;

  fs::path none = dir_.write("none.json", sceneWithFilters(R"(["sat", "ewa"])"));
  r = runCli("compare " + quoted(none) + " -o " + quoted(dir_ / "out2"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("none: no listed filter mode has a hardware twin; nothing compared"), std::string::npos)
      << r.output;
}

TEST_F(MessagesAndValuesTest, ImageErrorsNameTheSceneAndTheImage) {
  writePng(dir_ / "photo.png", 64, 64);
  fs::resize_file(dir_ / "photo.png", fs::file_size(dir_ / "photo.png") / 2);
  fs::path scene =
      dir_.write("uses_photo.json", sceneWithFilters(R"(["hw-bilinear"])", R"({"type": "file", "path": "photo.png"})"));
  auto r = runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out"));
  expectBadInput(r, scene.string() + ": " + (dir_ / "photo.png").string() + ": textures.t.path: ");
}

TEST_F(MessagesAndValuesTest, AShaderErrorIsOneLinePerError) {
  fs::copy(TEXFILTER_SOURCE_DIR "/shaders", dir_ / "shaders", fs::copy_options::recursive);
  fs::path frag = dir_ / "shaders/filters/hardware.frag";
  std::string text = readFile(frag) + "float broken = ;\n";
  dir_.write("shaders/filters/hardware.frag", text);
  fs::path scene = dir_.write("s.json", sceneWithFilters(R"(["hw-bilinear"])"));
  auto r =
      runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --shader-dir " + quoted(dir_ / "shaders"));
  expectBadInput(r, "hardware.frag:" + std::to_string(lineCount(text)) + ":");
}

// A file name with bytes that are not UTF-8 is escaped, so the message is valid UTF-8.
TEST_F(MessagesAndValuesTest, InvalidUtf8InAMessageIsEscaped) {
  fs::path scene = dir_.write("bad\xff\xfe.json",
                              sceneWithFilters(R"(["hw-bilinear"])", R"({"type": "file", "path": "missing.png"})"));
  auto r = runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out"));
  expectBadInput(r, "bad\\xFF\\xFE.json");
  EXPECT_EQ(printableText(r.output), r.output) << "the output is printable UTF-8 already";
}

TEST(PrintableText, EscapesInvalidUtf8AndControlsAndBoundsEachLine) {
  EXPECT_EQ(printableText("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
  EXPECT_EQ(printableText("a\xff"
                          "b\xc3"
                          "c\xe0\x80\xaf"
                          "d"),
            "a\\xFFb\\xC3c\\xE0\\x80\\xAFd")
      << "a stray byte, a cut sequence and an overlong form";
  EXPECT_EQ(printableText("\xed\xa0\x80"), "\\xED\\xA0\\x80") << "a UTF-16 surrogate";
  EXPECT_EQ(printableText("one\ntwo\x1b[31m\r"), "one\ntwo\\x1B[31m\\x0D");
  std::string huge(738 * 1024, 'x');
  std::string cut = printableText("start " + huge + "\nnext line");
  EXPECT_LT(cut.size(), kMaxMessageLineBytes + 100);
  EXPECT_NE(cut.find("... (" + std::to_string(huge.size() + 6 - kMaxMessageLineBytes) + " more bytes)\nnext line"),
            std::string::npos)
      << cut.substr(cut.size() - 60);
  InputError error("decoder said: " + huge);
  EXPECT_LT(std::string(error.what()).size(), kMaxMessageLineBytes + 100);
}

}  // namespace
}  // namespace tf::test
