// Hostile but realistic input that used to hang texfilter, grow without bound or reach the
// device out of its limits: files that are not files (a FIFO as a texture, a shader, an include
// or the scene, also under `watch`), shaders whose includes form a cycle or nest too deep, and
// scene values at device limits (a LOD bias beyond maxSamplerLodBias is clamped with a warning;
// texture coordinates too large to stay finite are refused). A refusal is exit 2 and one line
// naming the file (and the scene field); `timeout` turns a hang into a failure, not a stuck suite.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "child_process.h"
#include "test_util.h"
#include "vk/device.h"
#include "vk/shader_compiler.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const char* kSceneTemplate = R"({
  "image": {"width": 32, "height": 32},
  "camera": {"position": [0, 0, 2.42], "fov_y": 45},
  "textures": {"t": TEXTURE},
  "objects": [{"shape": "quad", "texture": "t"}],
  "filters": ["hw-bilinear"]
})";

const char* kProceduralTexture = R"({"type": "procedural", "pattern": "checkerboard", "size": [16, 16]})";

std::string hostileSceneWith(const std::string& texture) {
  std::string text = kSceneTemplate;
  text.replace(text.find("TEXTURE"), 7, texture);
  return text;
}

class HostileInputTest : public ::testing::Test {
 protected:
  // `texfilter ARGS` under a 60 s bound: a process that blocks is killed (exit 124), not waited for.
  CommandResult bounded(const std::string& args) { return runCli(args, "timeout 60"); }
  static CommandResult runCli(const std::string& args, const std::string& prefix) {
    return runShell(prefix + " " + std::string(TEXFILTER_CLI) + " " + args);
  }
  fs::path fifo(const std::string& name) {
    fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    EXPECT_EQ(::mkfifo(path.c_str(), 0644), 0) << path;
    return path;
  }
  fs::path copyShaders() {
    fs::copy(TEXFILTER_SOURCE_DIR "/shaders", dir_ / "shaders", fs::copy_options::recursive);
    return dir_ / "shaders";
  }
  TempDir dir_;
};

// ---------------------------------------------------------------------------------------------
// Files that are not files

TEST_F(HostileInputTest, AFifoAsTextureIsRejectedWithoutOpeningIt) {
  fs::path pipe = fifo("pipe.png");
  fs::path scene = dir_.write("scene.json", hostileSceneWith(R"({"type": "file", "path": "pipe.png"})"));
  auto r = bounded("render " + quoted(scene) + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("scene.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("textures.t.path"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(pipe.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("FIFO"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out/scene-hw-bilinear.png"));
}

TEST_F(HostileInputTest, AFifoAsSceneIsRejectedByRenderAndWatch) {
  fs::path pipe = fifo("scene.json");
  for (const std::string command : {"render", "watch"}) {
    auto r = bounded(command + " " + quoted(pipe) + " -o " + quoted(dir_ / "out") +
                     (command == "watch" ? " --timeout 30" : ""));
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find(pipe.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  }
}

TEST_F(HostileInputTest, AFifoAsShaderOrIncludeIsRejected) {
  fs::path shaders = copyShaders();
  fs::path scene = dir_.write("scene.json", hostileSceneWith(kProceduralTexture));
  for (const std::string name : {"filters/hardware.frag", "include/fragment_common.glsl"}) {
    fs::path file = shaders / name;
    fs::path saved = file.string() + ".saved";
    fs::rename(file, saved);
    ASSERT_EQ(::mkfifo(file.c_str(), 0644), 0);
    auto r = bounded("render " + quoted(scene) + " -o " + quoted(dir_ / "out") + " --shader-dir " + quoted(shaders));
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("FIFO"), std::string::npos) << r.output;
    fs::remove(file);
    fs::rename(saved, file);
  }
}

// A scene that becomes a FIFO (or names a FIFO texture) while `watch` runs: the reload fails
// with a message, the watcher keeps running and reloads again once the scene is a file.
TEST_F(HostileInputTest, WatchReportsAFifoSceneOrTextureAndKeepsGoing) {
  fs::path scene = dir_.write("scene.json", hostileSceneWith(kProceduralTexture));
  ChildProcess child({TEXFILTER_CLI, "watch", scene.string(), "-o", (dir_ / "out").string(), "--timeout", "120"},
                     {"TEXFILTER_VALIDATE=1"});
  ASSERT_TRUE(child.waitForPrefix("watch: wrote", 60s)) << child.output();

  fs::path pipe = fifo("pipe.png");
  fs::path temp = dir_ / ".scene.json.tmp";
  std::ofstream(temp) << hostileSceneWith(R"({"type": "file", "path": "pipe.png"})");
  fs::rename(temp, scene);
  auto line = child.waitForPrefix("reload 1:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(line->find("error"), std::string::npos) << *line;
  EXPECT_NE(line->find("textures.t.path"), std::string::npos) << *line;
  EXPECT_NE(line->find("FIFO"), std::string::npos) << *line;

  fs::remove(scene);
  ASSERT_EQ(::mkfifo(scene.c_str(), 0644), 0);
  line = child.waitForPrefix("reload 2:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(line->find("not a regular file"), std::string::npos) << *line;

  fs::remove(scene);
  std::ofstream(temp) << hostileSceneWith(kProceduralTexture);
  fs::rename(temp, scene);
  line = child.waitForPrefix("reload 3:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(line->find(": ok in"), std::string::npos) << *line;
  EXPECT_EQ(child.terminate(), 0) << child.output();
  EXPECT_EQ(child.output().find("validation:"), std::string::npos) << child.output();
}

// ---------------------------------------------------------------------------------------------
// Include cycles and depth

struct CompileOutcome {
  bool ok = false;
  std::string message;  // the error, or why the child failed
};

// Compiles `name` from `shader_dir` in a child process limited to 1 GiB of address space and
// 60 s, so that a compiler that expands includes without end fails the test instead of the machine.
CompileOutcome compileInChild(const fs::path& shader_dir, const std::string& name) {
  int fds[2];
  if (::pipe(fds) != 0) return {false, "pipe failed"};
  pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    rlimit limit{1u << 30, 1u << 30};
    ::setrlimit(RLIMIT_AS, &limit);
    ::alarm(60);
    std::string text;
    try {
      ShaderCompiler(shader_dir).compile(name);
      text = "ok";
    } catch (const ShaderCompileError& e) {
      text = std::string("error:") + e.what();
    } catch (const std::exception& e) {
      text = std::string("crash:") + e.what();
    }
    if (::write(fds[1], text.data(), text.size()) < 0) ::_exit(2);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string text;
  char buffer[4096];
  ssize_t n;
  while ((n = ::read(fds[0], buffer, sizeof(buffer))) > 0) text.append(buffer, size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return {false, "the compiling child died (signal " + std::to_string(WTERMSIG(status)) + ")"};
  if (text == "ok") return {true, ""};
  if (text.rfind("error:", 0) == 0) return {false, text.substr(6)};
  return {false, "unexpected: " + text};
}

const char* kFragmentHead = "#version 460\n#extension GL_GOOGLE_include_directive : require\n";
const char* kFragmentMain = "layout(location = 0) out vec4 color;\nvoid main() { color = vec4(0); }\n";

TEST_F(HostileInputTest, AShaderIncludingItselfOrItsIncluderIsAnErrorAtTheIncludeLine) {
  dir_.write("shaders/include/self.glsl", "float a() { return 1.0; }\n#include \"self.glsl\"\n");
  dir_.write("shaders/include/ping.glsl", "// ping\n#include \"pong.glsl\"\n");
  dir_.write("shaders/include/pong.glsl", "// pong\n\n#include \"ping.glsl\"\n");
  dir_.write("shaders/self.frag", std::string(kFragmentHead) + "#include \"self.glsl\"\n" + kFragmentMain);
  dir_.write("shaders/mutual.frag", std::string(kFragmentHead) + "#include \"ping.glsl\"\n" + kFragmentMain);
  dir_.write("shaders/direct.frag", std::string(kFragmentHead) + "#include \"direct.frag\"\n" + kFragmentMain);

  CompileOutcome self = compileInChild(dir_ / "shaders", "self.frag");
  EXPECT_FALSE(self.ok);
  EXPECT_NE(self.message.find("self.glsl:2:"), std::string::npos) << self.message;
  EXPECT_NE(self.message.find("include cycle: self.glsl -> self.glsl"), std::string::npos) << self.message;
  EXPECT_EQ(lineCount(self.message), 0u) << "one line: " << self.message;

  CompileOutcome mutual = compileInChild(dir_ / "shaders", "mutual.frag");
  EXPECT_FALSE(mutual.ok);
  EXPECT_NE(mutual.message.find("pong.glsl:3:"), std::string::npos) << mutual.message;
  EXPECT_NE(mutual.message.find("include cycle: ping.glsl -> pong.glsl -> ping.glsl"), std::string::npos)
      << mutual.message;

  CompileOutcome direct = compileInChild(dir_ / "shaders", "direct.frag");
  EXPECT_FALSE(direct.ok);
  EXPECT_NE(direct.message.find("direct.frag:3:"), std::string::npos) << direct.message;
  EXPECT_NE(direct.message.find("include cycle: direct.frag -> direct.frag"), std::string::npos) << direct.message;
}

TEST_F(HostileInputTest, IncludesNestedDeeperThan32AreAnErrorAndRepeatsAreNot) {
  // A chain d0 -> d1 -> ... -> d39 is too deep; d30 -> ... -> d39 (10 deep) is fine, and so is
  // one header included twice side by side (not a cycle).
  for (int i = 0; i < 40; ++i)
    dir_.write("shaders/include/d" + std::to_string(i) + ".glsl",
               i + 1 < 40 ? "#include \"d" + std::to_string(i + 1) + ".glsl\"\n" : "float deepest() { return 1.0; }\n");
  dir_.write("shaders/include/twice.glsl", "// no declarations, so it may be included twice\n");
  dir_.write("shaders/deep.frag", std::string(kFragmentHead) + "#include \"d0.glsl\"\n" + kFragmentMain);
  dir_.write("shaders/shallow.frag", std::string(kFragmentHead) +
                                         "#include \"d30.glsl\"\n#include \"twice.glsl\"\n"
                                         "#include \"twice.glsl\"\n" +
                                         kFragmentMain);
  CompileOutcome deep = compileInChild(dir_ / "shaders", "deep.frag");
  EXPECT_FALSE(deep.ok);
  EXPECT_NE(deep.message.find("d31.glsl:1:"), std::string::npos) << deep.message;
  EXPECT_NE(deep.message.find("includes nested deeper than 32 files"), std::string::npos) << deep.message;
  CompileOutcome shallow = compileInChild(dir_ / "shaders", "shallow.frag");
  EXPECT_TRUE(shallow.ok) << shallow.message;
}

// Under `watch`, a header edited into including itself is a reload error naming file and line,
// the watcher keeps the last good shaders, and removing the include recovers.
TEST_F(HostileInputTest, WatchReportsAnIncludeCycleAndRecovers) {
  fs::path shaders = copyShaders();
  fs::path scene = dir_.write("scene.json", hostileSceneWith(kProceduralTexture));
  ChildProcess child({TEXFILTER_CLI, "watch", scene.string(), "-o", (dir_ / "out").string(), "--shader-dir",
                      shaders.string(), "--timeout", "120"},
                     {"TEXFILTER_VALIDATE=1"});
  ASSERT_TRUE(child.waitForPrefix("watch: wrote", 60s)) << child.output();
  fs::path header = shaders / "include/fragment_common.glsl";
  std::string original = readFile(header);
  std::ofstream(header, std::ios::trunc) << original << "#include \"fragment_common.glsl\"\n";
  auto line = child.waitForPrefix("reload 1:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(line->find("error"), std::string::npos) << *line;
  EXPECT_NE(line->find("fragment_common.glsl:" + std::to_string(lineCount(original) + 1) + ":"), std::string::npos)
      << *line;
  EXPECT_NE(line->find("include cycle"), std::string::npos) << *line;
  std::ofstream(header, std::ios::trunc) << original;
  line = child.waitForPrefix("reload 2:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(line->find(": ok in"), std::string::npos) << *line;
  EXPECT_EQ(child.terminate(), 0) << child.output();
}

// ---------------------------------------------------------------------------------------------
// Scene values at device limits

const char* kBiasScene = R"({
  "image": {"width": 48, "height": 32},
  "camera": {"position": [0, 1, 3], "target": [0, 0, 0]},
  "textures": {"t": {"type": "procedural", "pattern": "checkerboard", "size": [64, 64]}},
  "objects": [{"shape": "plane", "texture": "t", "transform": {"scale": [4, 1, 4]}}],
  "sampler": {"lod_bias": BIAS},
  "filters": ["hw-trilinear", "trilinear"]
})";

std::string withBias(const std::string& bias) {
  std::string text = kBiasScene;
  text.replace(text.find("BIAS"), 4, bias);
  return text;
}

// A bias of 100 is used as the device's maxSamplerLodBias (16 on lavapipe, 15 on SwiftShader),
// with a warning that names the scene and the field, and reaches vkCreateSampler within the limit
// (no validation message).
TEST_F(HostileInputTest, ALodBiasBeyondTheDeviceLimitIsClampedWithAWarning) {
  const float device_limit = Device(DeviceOptions{}).properties().limits.maxSamplerLodBias;
  ASSERT_EQ(device_limit, std::floor(device_limit)) << "the scene below writes the limit as an integer";
  const std::string limit = std::to_string(int(device_limit));
  fs::path beyond = dir_.write("beyond.json", withBias("100"));
  fs::path at_limit = dir_.write("limit.json", withBias(limit));
  auto r = bounded("render " + quoted(beyond) + " " + quoted(at_limit) + " -o " + quoted(dir_ / "out") +
                   " --no-contact-sheet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("warning: " + beyond.string() +
                          ": sampler.lod_bias 100 is beyond this device's "
                          "maxSamplerLodBias (" +
                          limit + "); using " + limit),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("limit.json: sampler.lod_bias"), std::string::npos) << limit << " is within the limit";
  for (const std::string mode : {"hw-trilinear", "trilinear"}) {
    std::vector<uint8_t> clamped = readPixels(dir_ / ("out/beyond-" + mode + ".png"));
    EXPECT_FALSE(clamped.empty()) << mode;
    EXPECT_EQ(clamped, readPixels(dir_ / ("out/limit-" + mode + ".png"))) << mode << ": 100 renders as " << limit;
  }
}

const char* kUvScene = R"({
  "image": {"width": 48, "height": 32},
  "camera": {"position": [0, 1, 3], "target": [0, 0, 0]},
  "textures": {"t": {"type": "procedural", "pattern": "checkerboard", "size": [1024, 1024]}},
  "objects": [{"shape": "plane", "texture": "t", "transform": {"scale": [4, 1, 4]}, UV}],
  "filters": ["aniso-16", "sat", "ewa", "trilinear"]
})";

std::string withUv(const std::string& uv) {
  std::string text = kUvScene;
  text.replace(text.find("UV"), 2, uv);
  return text;
}

// uv_scale 1e30 gave NaN in 71% of the pixels of aniso and sat, and so did uv_offset 1e30 under
// clamping; uv_scale is bounded by 65536 and uv_offset by 1048576 (scenes/README.md), and at the
// bounds the custom modes stay finite under repeat and under clamping. (lavapipe's own anisotropic sampler takes 40 s
// for this image at the bound, so hw-aniso is left out.)
TEST_F(HostileInputTest, UvScaleAndOffsetBeyondTheirBoundsAreRejectedAndTheBoundsStayFinite) {
  for (const std::string uv : {"\"uv_scale\": 1e30", "\"uv_scale\": [2, -70000]", "\"uv_offset\": [1e30, 0]"}) {
    fs::path scene = dir_.write("huge.json", withUv(uv));
    auto r = bounded("render " + quoted(scene) + " -o " + quoted(dir_ / "out"));
    EXPECT_EQ(r.exit_code, 2) << uv << ": " << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find("huge.json"), std::string::npos) << r.output;
    bool offset = uv.find("offset") != std::string::npos;
    EXPECT_NE(r.output.find(offset ? "objects[0].uv_offset" : "objects[0].uv_scale"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(offset ? "1048576" : "65536"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out/huge-sat.png"));
  for (const std::string wrap : {"repeat", "clamp_to_edge"}) {
    SCOPED_TRACE(wrap);
    std::string text = withUv("\"uv_scale\": [65536, -65536], \"uv_offset\": [1048576, -1048576]");
    text.replace(text.find("\"objects\""), 0, "\"sampler\": {\"wrap\": \"" + wrap + "\"},\n  ");
    fs::path bound = dir_.write("bound.json", text);
    auto r = bounded("render " + quoted(bound) + " -o " + quoted(dir_ / "out"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("NaN"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir_ / "out/bound-sat.png")) << r.output;
  }
}

// ---------------------------------------------------------------------------------------------
// A progressive JPEG with thousands of scans

// A progressive JPEG written by OpenImageIO, then its last scan (marker, header and coded data)
// repeated `copies` times before the end-of-image marker: each copy is one more pass for libjpeg.
std::string progressiveJpegWithRepeatedScans(const fs::path& path, int copies) {
  {
    auto out = OIIO::ImageOutput::create(path.string());
    OIIO::ImageSpec spec(64, 64, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("jpeg:progressive", 1);
    std::vector<uint8_t> pixels(64 * 64 * 3);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t(i * 7 % 251);
    if (!out || !out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data())) return "";
    out->close();
  }
  std::string bytes = readFile(path);
  size_t last_scan = bytes.rfind("\xFF\xDA");
  size_t end = bytes.rfind("\xFF\xD9");
  if (last_scan == std::string::npos || end == std::string::npos || end < last_scan) return "";
  std::string scan = bytes.substr(last_scan, end - last_scan);
  std::string repeated;
  for (int i = 0; i < copies; ++i) repeated += scan;
  bytes.insert(end, repeated);
  return bytes;
}

size_t scanCount(const std::string& bytes) {
  size_t n = 0;
  for (size_t at = bytes.find("\xFF\xDA"); at != std::string::npos; at = bytes.find("\xFF\xDA", at + 2)) ++n;
  return n;
}

TEST_F(HostileInputTest, AJpegWithThousandsOfScansIsRejectedAndAProgressiveOneIsNot) {
  std::string normal = progressiveJpegWithRepeatedScans(dir_ / "normal.jpg", 0);
  ASSERT_FALSE(normal.empty());
  ASSERT_GT(scanCount(normal), 1u) << "OpenImageIO wrote a progressive file";
  std::string crafted = progressiveJpegWithRepeatedScans(dir_ / "scans.jpg", 3000);
  ASSERT_GT(scanCount(crafted), 3000u);
  dir_.write("scans.jpg", crafted);
  fs::path good = dir_.write("good.json", hostileSceneWith(R"({"type": "file", "path": "normal.jpg"})"));
  auto r = bounded("render " + quoted(good) + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  fs::path bad = dir_.write("bad.json", hostileSceneWith(R"({"type": "file", "path": "scans.jpg"})"));
  r = bounded("render " + quoted(bad) + " -o " + quoted(dir_ / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("scans.jpg"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("more than 256 scans"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tf::test
