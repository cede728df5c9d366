// The command line as a user runs it: exit codes (0 ok, 2 bad input, 3 device), one-line
// messages that name the file and field, and no output left behind when a run fails.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "test_util.h"
#include "vk/device.h"

namespace tf::test {
namespace {

const char* kCliScene = R"({
  "image": {"width": 64, "height": 48},
  "camera": {"position": [0, 1, 3], "target": [0, 0, 0]},
  "textures": {"checker": {"type": "procedural", "pattern": "checkerboard", "size": [64, 64]}},
  "objects": [{"shape": "plane", "texture": "checker"}],
  "filters": ["hw-nearest", "hw-trilinear"]
})";

class CliTest : public ::testing::Test {
 protected:
  std::vector<std::string> outputFiles() {
    std::vector<std::string> names;
    if (!std::filesystem::exists(dir_ / "out")) return names;
    for (const auto& e : std::filesystem::directory_iterator(dir_ / "out")) names.push_back(e.path().filename());
    return names;
  }
  CommandResult renderScene(const std::string& json, const std::string& extra = "") {
    auto scene = dir_.write("scene.json", json);
    return runCli("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " " + extra);
  }
  void writePng(const std::string& name, int w, int h) {
    std::vector<uint8_t> pixels(size_t(w) * h * 4, 128);
    auto out = OIIO::ImageOutput::create((dir_ / name).string());
    ASSERT_TRUE(out && out->open((dir_ / name).string(), OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close());
  }
  std::string fileTextureScene(const std::string& path) {
    return std::string(R"({"textures": {"photo": {"type": "file", "path": ")") + path +
           R"("}}, "objects": [{"shape": "quad", "texture": "photo"}], "filters": ["hw-bilinear"]})";
  }
  TempDir dir_;
};

TEST_F(CliTest, HelpExplainsCommandsAndExitCodes) {
  auto r = runCli("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("render"), std::string::npos);
  EXPECT_NE(r.output.find("Exit codes"), std::string::npos);
  auto render = runCli("render --help");
  EXPECT_EQ(render.exit_code, 0);
  for (const char* option : {"--filter", "--size", "--interp", "--exr", "--output"})
    EXPECT_NE(render.output.find(option), std::string::npos) << option;
}

TEST_F(CliTest, VersionPrintsTheProjectVersion) {
  auto r = runCli("--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, std::string("texfilter ") + TEXFILTER_VERSION + "\n");
}

TEST_F(CliTest, RenderWritesOneImagePerFilterAndPrintsThePaths) {
  auto r = renderScene(kCliScene, "--exr --size 32x24");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"scene-hw-nearest.png", "scene-hw-trilinear.png", "scene-hw-nearest.exr"}) {
    auto path = dir_ / "out" / name;
    EXPECT_NE(r.output.find(path.string()), std::string::npos) << name;
    auto in = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(in) << name;
    EXPECT_EQ(in->spec().width, 32);
    EXPECT_EQ(in->spec().height, 24);
  }
  EXPECT_EQ(outputFiles().size(), 4u) << "no temporary files are left";
}

TEST_F(CliTest, FilterOptionReplacesTheScenesList) {
  auto r = renderScene(kCliScene, "--filter hw-bilinear,hw-aniso-4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto files = outputFiles();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"scene-hw-aniso-4.png", "scene-hw-bilinear.png"}));
}

TEST_F(CliTest, VerboseNamesTheDeviceAndWhatWasBuilt) {
  auto r = renderScene(kCliScene, "--verbose --filter hw-bilinear");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("device: " + Device(DeviceOptions{}).name() + " ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("texture (procedural"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("mip chain"), std::string::npos) << "hw-bilinear needs no mip chain:\n" << r.output;
  auto t = renderScene(kCliScene, "--verbose --filter hw-trilinear");
  EXPECT_NE(t.output.find("mip chain"), std::string::npos) << t.output;
}

TEST_F(CliTest, NoCommandHelpAndAMistypedCommandPrintTheUsageAndTheNearestCommand) {
  auto none = runCli("");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("Usage: texfilter"), std::string::npos) << none.output;
  EXPECT_NE(none.output.find("no command given"), std::string::npos) << none.output;
  EXPECT_EQ(none.output.find("A subcommand is required"), std::string::npos) << none.output;
  auto help = runCli("help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  for (const char* command : {"render", "compare", "check", "bench", "sat"})
    EXPECT_NE(help.output.find(std::string("  ") + command + " "), std::string::npos) << command;
  auto check_help = runCli("help check");
  EXPECT_EQ(check_help.exit_code, 0) << check_help.output;
  EXPECT_NE(check_help.output.find("--golden"), std::string::npos) << check_help.output;
  for (const auto& [typed, meant] : std::vector<std::pair<std::string, std::string>>{{"rendr scene.json", "render"},
                                                                                     {"--device 0 chekc", "check"},
                                                                                     {"compar", "compare"},
                                                                                     {"help bnech", "bench"},
                                                                                     {"benchmark s.json", "bench"}}) {
    SCOPED_TRACE(typed);
    auto r = runCli(typed);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("did you mean '" + meant + "'?"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("commands: render, compare, check"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
  auto far = runCli("xyzzy");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_EQ(far.output.find("did you mean"), std::string::npos) << "nothing is near: " << far.output;
}

TEST_F(CliTest, MistypedOptionsGetTheNearestOption) {
  for (const auto& [typed, meant] : std::vector<std::pair<std::string, std::string>>{
           {"render x.json --sise 64x48",
            "render: The following argument was not expected: --sise; did you mean "
            "'--size'?"},
           {"bench x.json --runz=3",
            "bench: The following argument was not expected: --runz=3; did you mean "
            "'--runs'?"},
           {"render x.json --verbos", "did you mean '--verbose'?"},  // a global option after the command
           {"--devce 0 render x.json", "texfilter: unknown option --devce; did you mean '--device'?"}}) {
    SCOPED_TRACE(typed);
    auto r = runCli(typed);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(meant), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
  auto far = runCli("render x.json --xyzzyq");
  EXPECT_EQ(far.exit_code, 2) << far.output;
  EXPECT_EQ(far.output.find("did you mean"), std::string::npos) << far.output;
}

// NaN passed CLI11's PositiveNumber and Range (they compare with < and >), so --draw-timeout nan
// disabled the draw limit, --error-budget took inf, and a count of 0 printed DBL_MAX in 309
// digits as the range's top.
TEST_F(CliTest, NumericOptionsRefuseNanInfAndZeroInAReadableLine) {
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--draw-timeout nan render x.json",
            "--draw-timeout: expected a finite number from 0.001 to 86400, got 'nan'"},
           {"render x.json --draw-timeout inf",
            "--draw-timeout: expected a finite number from 0.001 to 86400, got 'inf'"},
           {"bench x.json --error-budget inf", "--error-budget: expected a positive finite number, got 'inf'"},
           {"bench x.json --error-budget nan", "--error-budget: expected a positive finite number, got 'nan'"},
           {"view x.json --frames 0", "--frames: expected a positive finite number, got '0'"},
           {"watch x.json --max-reloads 0", "--max-reloads: expected a positive finite number, got '0'"}}) {
    SCOPED_TRACE(args);
    auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("1797693"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
  // A global option's value before the command (space form) is the option's, not the command
  // word: this was "'5' is not a command".
  // A flag before it takes no value.
  for (const char* args : {"--draw-timeout 5 render missing-scene.json", "--verbose render missing-scene.json"}) {
    SCOPED_TRACE(args);
    auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("missing-scene.json: no such scene file"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("is not a command"), std::string::npos) << r.output;
  }
}

TEST_F(CliTest, UsageErrorsAreOneLineNamingTheCommand) {
  for (const auto& [args, expected] :
       std::vector<std::pair<std::string, std::string>>{{"render", "render: scenes is required"},
                                                        {"render x.json --size", "render: --size"},
                                                        {"check x.json", "check: --golden is required"},
                                                        {"render x.json --interp sideways", "render: --interp"},
                                                        {"render x.json --bogus", "render: "}}) {
    SCOPED_TRACE(args);
    auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("texfilter: " + expected), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
}

TEST_F(CliTest, FilterBeforeTheSceneTakesOneValue) {
  auto scene = dir_.write("scene.json", kCliScene);
  auto r =
      runCli("render --filter hw-bilinear " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --exr --size 32x24");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto files = outputFiles();
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"scene-hw-bilinear.exr", "scene-hw-bilinear.png"}));
  auto two =
      runCli("render --filter hw-bilinear --filter hw-nearest " + quoted(scene) + " -o " + quoted(dir_ / "out2"));
  EXPECT_EQ(two.exit_code, 0) << two.output;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out2" / "scene-hw-nearest.png"));
  // The EXR says what it shows, like the PNGs.
  auto in = OIIO::ImageInput::open((dir_ / "out" / "scene-hw-bilinear.exr").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("texfilter:scene"), "scene");
  EXPECT_EQ(in->spec().get_string_attribute("texfilter:mode"), "hw-bilinear");
  EXPECT_FALSE(in->spec().get_string_attribute("texfilter:device").empty());
  const std::string software = in->spec().get_string_attribute("Software");
  EXPECT_EQ(software.substr(0, 10), "texfilter ");
}

TEST_F(CliTest, SatWithoutAnOutputSaysItWroteNothing) {
  writePng("photo.png", 16, 8);
  auto r = runCli("sat " + quoted(dir_ / "photo.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote nothing (-o FILE.exr writes the table)"), std::string::npos) << r.output;
}

TEST_F(CliTest, TableColumnsAreAsWideAsTheirNames) {
  const std::string name = "a_scene_whose_name_is_longer_than_thirty_two_letters";
  auto scene = dir_.write(name + ".json", kCliScene);
  const std::string golden = " --golden " + quoted(dir_ / "golden") + " -o " + quoted(dir_ / "out");
  ASSERT_EQ(runCli("check " + quoted(scene) + golden + " --update").exit_code, 0);
  auto r = runCli("check " + quoted(scene) + golden);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream lines(r.output);
  std::string header, line;
  std::getline(lines, header);
  const size_t mode_column = header.find("mode"), result_column = header.find("result");
  ASSERT_NE(mode_column, std::string::npos) << header;
  EXPECT_EQ(mode_column, name.size() + 1) << header;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.rfind(name, 0) != 0) continue;
    ++rows;
    EXPECT_EQ(line.find("hw-"), mode_column) << line;
    EXPECT_EQ(line.find("pass"), result_column) << line;
  }
  EXPECT_EQ(rows, 2) << r.output;
}

struct BadInput {
  const char* name;
  std::string args_or_json;  // a scene text, or (when starting with '!') extra command-line args
  std::string expected;      // a part of the message
};

// GoogleTest prints a parameter into the CTest name; its name keeps the name stable from run to run.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class CliBadInputTest : public CliTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(CliBadInputTest, ExitsTwoWithOneLineNamingTheField) {
  const BadInput& c = GetParam();
  CommandResult r = c.args_or_json.rfind("!", 0) == 0 ? renderScene(kCliScene, c.args_or_json.substr(1))
                                                      : renderScene(c.args_or_json);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << "message: " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_TRUE(outputFiles().empty()) << "nothing is written on bad input";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInputTest,
    ::testing::Values(
        BadInput{"MalformedJson", R"({"image": {"width": 64,})", "scene.json"},
        BadInput{"UnknownKey", R"({"imagee": {}, "textures": {}, "objects": [], "filters": []})", "imagee"},
        BadInput{"WrongType",
                 std::string(kCliScene).replace(std::string(kCliScene).find("64, \"height\""), 2, "\"64\""),
                 "image.width"},
        BadInput{"ZeroSize", std::string(kCliScene).replace(std::string(kCliScene).find("[64, 64]"), 8, "[0, 64]"),
                 "textures.checker.size"},
        BadInput{"NegativeHeight", std::string(kCliScene).replace(std::string(kCliScene).find("48"), 2, "-48"),
                 "image.height"},
        BadInput{"InfiniteNumber",
                 std::string(kCliScene).replace(std::string(kCliScene).find("[0, 1, 3]"), 9, "[0, 1e999, 3]"),
                 "camera.position"},
        BadInput{"CameraAlongUp",
                 std::string(kCliScene).replace(std::string(kCliScene).find("[0, 1, 3]"), 9, "[0, 5, 0]"), "up vector"},
        BadInput{"UnknownFilter",
                 std::string(kCliScene).replace(std::string(kCliScene).find("hw-nearest"), 10, "hw-bogus"), "filters"},
        BadInput{"UnknownFilterOption", "!--filter hw-nope", "--filter"},
        BadInput{"BadSizeOption", "!--size 0x10", "--size"},
        BadInput{"MissingTextureFile", R"({"textures": {"photo": {"type": "file", "path": "missing.png"}},
                   "objects": [{"shape": "quad", "texture": "photo"}], "filters": ["hw-bilinear"]})",
                 "missing.png"}),
    [](const testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST_F(CliTest, TruncatedPngIsABadInputNamingTheFile) {
  writePng("photo.png", 64, 64);
  auto full = std::filesystem::file_size(dir_ / "photo.png");
  std::filesystem::resize_file(dir_ / "photo.png", full / 2);
  auto r = renderScene(fileTextureScene("photo.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("photo.png"), std::string::npos) << r.output;
  EXPECT_TRUE(outputFiles().empty());
}

TEST_F(CliTest, ZeroByteImageIsABadInput) {
  dir_.write("empty.png", "");
  auto r = renderScene(fileTextureScene("empty.png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("empty.png"), std::string::npos) << r.output;
}

TEST_F(CliTest, TextureLargerThanTheDeviceLimitIsABadInput) {
  // lavapipe's maxImageDimension3D is far below 8192.
  auto r = renderScene(R"({"textures": {"vol": {"type": "procedural", "pattern": "noise", "size": [8192, 4, 4]}},
                           "objects": [{"shape": "cube", "texture": "vol"}], "filters": ["hw-bilinear"]})");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("textures.vol.size[0]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("textures.vol.size[0] 8192 exceeds this device's maxImageDimension3D"), std::string::npos)
      << r.output;
}

TEST_F(CliTest, BenchReferenceAreaOnlyAndRowsAlwaysExcludeEachOther) {
  auto scene = dir_.write("s.json", kCliScene);
  auto r =
      runCli("bench " + quoted(scene) + " --reference-area-only --reference-rows-always -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--reference-rows-always"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

TEST_F(CliTest, BenchReferenceAreaOnlyAndRowsAtAnyScaleExcludeEachOther) {
  auto scene = dir_.write("s.json", kCliScene);
  auto r = runCli("bench " + quoted(scene) + " --reference-area-only --reference-rows-at-any-scale -o " +
                  quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--reference-rows-at-any-scale"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

TEST_F(CliTest, SceneThatIsADirectoryIsABadInput) {
  std::filesystem::create_directories(dir_ / "adir.json");
  auto r = runCli("render " + quoted(dir_ / "adir.json") + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("adir.json"), std::string::npos) << r.output;
}

TEST_F(CliTest, UnknownDeviceIsABadInput) {
  // Global options work before and after the command.
  auto r = renderScene(kCliScene, "--device no-such-gpu");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  auto scene = dir_.write("s.json", kCliScene);
  auto g = runCli("--device no-such-gpu render " + quoted(scene) + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(g.exit_code, 2) << g.output;
  EXPECT_NE(g.output.find("no-such-gpu"), std::string::npos) << g.output;
}

TEST_F(CliTest, NoVulkanDriverExitsThreeWithAnInstallHint) {
  auto scene = dir_.write("s.json", kCliScene);
  std::string command =
      "env VK_ICD_FILENAMES=/nonexistent.json VK_DRIVER_FILES=/nonexistent.json TEXFILTER_VALIDATE=0 " +
      std::string(TEXFILTER_CLI) + " render " + quoted(scene) + " -o " + quoted(dir_ / "out2") + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string output;
  char buffer[1024];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) output.append(buffer, n);
  int status = ::pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 3) << output;
  EXPECT_NE(output.find("mesa-vulkan-drivers"), std::string::npos) << output;
}

}  // namespace
}  // namespace tf::test
