// Hostile but realistic input that used to hang texfilter: files that are not files (a FIFO as
// a texture, a shader, an include or the scene, also under `watch`). Each case must end with exit 2 and one
// line naming the file (and the scene field), within a bound (`timeout` turns a hang into a
// failure instead of a stuck suite).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include "child_process.h"
#include "test_util.h"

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

std::string sceneWith(const std::string& texture) {
  std::string text = kSceneTemplate;
  text.replace(text.find("TEXTURE"), 7, texture);
  return text;
}

size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

class HostileInputTest : public ::testing::Test {
 protected:
  // `texfilter ARGS` under a 60 s bound: a process that blocks is killed (exit 124), not waited for.
  CommandResult bounded(const std::string& args) { return runCli(args, "timeout 60"); }
  static CommandResult runCli(const std::string& args, const std::string& prefix) {
    std::string command = prefix + " " + std::string(TEXFILTER_CLI) + " " + args + " 2>&1";
    CommandResult result;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
    int status = ::pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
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
  std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
  TempDir dir_;
};

// ---------------------------------------------------------------------------------------------
// Files that are not files

TEST_F(HostileInputTest, AFifoAsTextureIsRejectedWithoutOpeningIt) {
  fs::path pipe = fifo("pipe.png");
  fs::path scene = dir_.write("scene.json", sceneWith(R"({"type": "file", "path": "pipe.png"})"));
  auto r = bounded("render " + q(scene) + " -o " + q(dir_ / "out"));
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
    auto r = bounded(command + " " + q(pipe) + " -o " + q(dir_ / "out") +
                     (command == "watch" ? " --timeout 30" : ""));
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find(pipe.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  }
}

TEST_F(HostileInputTest, AFifoAsShaderOrIncludeIsRejected) {
  fs::path shaders = copyShaders();
  fs::path scene = dir_.write("scene.json", sceneWith(kProceduralTexture));
  for (const std::string name : {"filters/hardware.frag", "include/fragment_common.glsl"}) {
    fs::path file = shaders / name;
    fs::path saved = file.string() + ".saved";
    fs::rename(file, saved);
    ASSERT_EQ(::mkfifo(file.c_str(), 0644), 0);
    auto r = bounded("render " + q(scene) + " -o " + q(dir_ / "out") + " --shader-dir " + q(shaders));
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
  fs::path scene = dir_.write("scene.json", sceneWith(kProceduralTexture));
  ChildProcess child({TEXFILTER_CLI, "watch", scene.string(), "-o", (dir_ / "out").string(), "--timeout", "120"},
                     {"TEXFILTER_VALIDATE=1"});
  ASSERT_TRUE(child.waitForPrefix("watch: wrote", 60s)) << child.output();

  fs::path pipe = fifo("pipe.png");
  fs::path temp = dir_ / ".scene.json.tmp";
  std::ofstream(temp) << sceneWith(R"({"type": "file", "path": "pipe.png"})");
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
  std::ofstream(temp) << sceneWith(kProceduralTexture);
  fs::rename(temp, scene);
  line = child.waitForPrefix("reload 3:", 60s);
  ASSERT_TRUE(line) << child.output();
  EXPECT_NE(line->find(": ok in"), std::string::npos) << *line;
  EXPECT_EQ(child.terminate(), 0) << child.output();
  EXPECT_EQ(child.output().find("validation:"), std::string::npos) << child.output();
}

}  // namespace
}  // namespace tf::test
