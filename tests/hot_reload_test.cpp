// Hot reload: the inotify watcher (in-place writes, rename-saves, new folders), the library's
// keep-last-good recompile with include tracking, and `texfilter watch` end to end as a child
// process under validation: an edit changes the image, a syntax error keeps the last good image
// and names file and line, a fix recovers, a header edit rebuilds its dependants, a bad scene
// keeps the old one, and 50 edit cycles leak neither memory nor descriptors.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "child_process.h"
#include "reload/file_watcher.h"
#include "test_util.h"
#include "vk/shader_library.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

void writeInPlace(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// What editors such as gedit, Kate and VS Code do: write a temporary file, rename it over.
void writeByRename(const fs::path& path, const std::string& text) {
  fs::path temp = path.parent_path() / ("." + path.filename().string() + ".swp~");
  std::ofstream(temp, std::ios::binary | std::ios::trunc) << text;
  fs::rename(temp, path);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// ---------------------------------------------------------------------------------------------
// FileWatcher

TEST(FileWatcher, SeesInPlaceWritesRenameSavesAndNewFolders) {
  TempDir dir;
  dir.write("shaders/a.frag", "1");
  dir.write("shaders/include/b.glsl", "1");
  FileWatcher watcher(20ms);
  watcher.watchTree(dir / "shaders");
  EXPECT_TRUE(watcher.poll(50ms).empty());

  writeInPlace(dir / "shaders/a.frag", "2");
  auto changed = watcher.poll(2000ms);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0], fs::canonical(dir / "shaders/a.frag"));

  writeByRename(dir / "shaders/include/b.glsl", "2");
  changed = watcher.poll(2000ms);
  EXPECT_NE(std::find(changed.begin(), changed.end(), fs::canonical(dir / "shaders/include/b.glsl")), changed.end());

  // The rename-save again: the watch is on the folder, so the replaced inode does not matter.
  writeByRename(dir / "shaders/include/b.glsl", "3");
  changed = watcher.poll(2000ms);
  EXPECT_NE(std::find(changed.begin(), changed.end(), fs::canonical(dir / "shaders/include/b.glsl")), changed.end());

  fs::create_directories(dir / "shaders/new");
  EXPECT_TRUE(watcher.poll(100ms).empty());
  dir.write("shaders/new/c.comp", "1");
  changed = watcher.poll(2000ms);
  EXPECT_NE(std::find(changed.begin(), changed.end(), fs::canonical(dir / "shaders/new/c.comp")), changed.end());
}

TEST(FileWatcher, AFileWatchReportsOnlyThatFileAndCoalescesBursts) {
  TempDir dir;
  dir.write("scene.json", "{}");
  dir.write("other.json", "{}");
  FileWatcher watcher(100ms);
  watcher.watchFile(dir / "scene.json");
  writeInPlace(dir / "other.json", "1");
  EXPECT_TRUE(watcher.poll(300ms).empty());
  for (int i = 0; i < 5; ++i) {
    writeInPlace(dir / "scene.json", std::to_string(i));
    std::this_thread::sleep_for(10ms);
  }
  auto changed = watcher.poll(2000ms);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].filename(), "scene.json");
  EXPECT_TRUE(watcher.poll(300ms).empty()) << "five writes in a burst are one change";
}

// Writes `path` every 10 ms until `stop` is set (a log or an editor's swap file next to a scene).
void rewriteUntil(const fs::path& path, const std::atomic<bool>& stop) {
  for (int i = 0; !stop; ++i) {
    writeInPlace(path, std::to_string(i));
    std::this_thread::sleep_for(10ms);
  }
}

// A file nobody watches, rewritten 100 times a second in the watched file's folder, used to hold
// the change back for as long as the writes went on.
TEST(FileWatcher, WritesToAnUnwatchedFileNeverHoldBackAChange) {
  TempDir dir;
  dir.write("scene.json", "{}");
  dir.write("log.txt", "");
  FileWatcher watcher(100ms);
  watcher.watchFile(dir / "scene.json");
  std::atomic<bool> stop{false};
  std::thread noise([&] { rewriteUntil(dir / "log.txt", stop); });
  std::this_thread::sleep_for(200ms);
  writeInPlace(dir / "scene.json", "1");
  // The writes go on until poll returns: it must report the change (after the 0.1 s settle),
  // not time out empty after 20 s.
  auto changed = watcher.poll(20000ms);
  stop = true;
  noise.join();
  ASSERT_EQ(changed.size(), 1u) << "the change waited for the unrelated writes to stop";
  EXPECT_EQ(changed[0].filename(), "scene.json");
}

// A watched file rewritten 100 times a second: its change is reported after at most the hold
// (1 s for a 100 ms settle), not once the writes stop.
TEST(FileWatcher, AFileRewrittenWithoutPauseIsReportedWhileTheWritesGoOn) {
  TempDir dir;
  dir.write("shaders/a.frag", "1");
  FileWatcher watcher(100ms);
  watcher.watchTree(dir / "shaders");
  std::atomic<bool> stop{false};
  std::thread writer([&] { rewriteUntil(dir / "shaders/a.frag", stop); });
  auto changed = watcher.poll(20000ms);  // the writes go on until poll returns
  stop = true;
  writer.join();
  ASSERT_FALSE(changed.empty()) << "the change waited for the writes to stop";
  EXPECT_EQ(changed[0].filename(), "a.frag");
}

// A watched folder removed and made again (a checkout, `rm -r` and a copy, a folder moved away
// and back) is watched again, and what it then holds is reported.
TEST(FileWatcher, AWatchedFolderRemovedOrMovedAndMadeAgainIsWatchedAgain) {
  TempDir dir;
  dir.write("shaders/include/a.glsl", "1");
  dir.write("scenes/scene.json", "{}");
  FileWatcher watcher(20ms);
  watcher.watchTree(dir / "shaders");
  watcher.watchFile(dir / "scenes/scene.json");
  const fs::path shaders = fs::canonical(dir / "shaders"), scenes = fs::canonical(dir / "scenes");

  fs::remove_all(shaders);
  watcher.poll(200ms);  // the deletions
  dir.write("shaders/include/a.glsl", "2");
  auto changed = watcher.poll(2000ms);
  EXPECT_NE(std::find(changed.begin(), changed.end(), shaders / "include/a.glsl"), changed.end());
  writeInPlace(shaders / "include/a.glsl", "3");
  changed = watcher.poll(2000ms);
  ASSERT_EQ(changed.size(), 1u) << "an edit in the new folder is seen";
  EXPECT_EQ(changed[0], shaders / "include/a.glsl");

  fs::rename(scenes, dir / "scenes.old");
  watcher.poll(200ms);
  dir.write("scenes/scene.json", "{\"x\": 1}");
  changed = watcher.poll(2000ms);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0], scenes / "scene.json");
  writeInPlace(dir / "scenes.old/scene.json", "{}");  // the old folder is no longer watched
  EXPECT_TRUE(watcher.poll(200ms).empty());
  writeByRename(scenes / "scene.json", "{\"x\": 2}");
  changed = watcher.poll(2000ms);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0], scenes / "scene.json");
}

// ---------------------------------------------------------------------------------------------
// ShaderLibrary: dependants through includes, recompile that keeps the last good SPIR-V

TEST(ShaderLibraryReload, RecompileKeepsTheLastGoodSpirvAndTracksIncludes) {
  TempDir dir;
  dir.write("include/value.glsl", "float value() { return 1.0; }\n");
  const std::string frag =
      "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"value.glsl\"\n"
      "layout(location = 0) out vec4 color;\nvoid main() { color = vec4(value()); }\n";
  dir.write("a.frag", frag);
  dir.write("b.frag", "#version 460\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(0); }\n");
  ShaderLibrary library(dir.path());
  std::vector<uint32_t> good = library.get("a.frag").spirv;
  library.get("b.frag");

  auto dependants = library.dependants(dir / "include/value.glsl");
  EXPECT_EQ(dependants, std::vector<std::string>{"a.frag"});
  EXPECT_EQ(library.dependants(dir / "b.frag"), std::vector<std::string>{"b.frag"});

  dir.write("include/value.glsl", "float value() { return 2.0 }\n");  // missing ';'
  RecompileResult broken = library.recompile(dependants);
  EXPECT_FALSE(broken.ok);
  EXPECT_NE(broken.log.find("value.glsl:1:"), std::string::npos) << broken.log;
  EXPECT_EQ(library.get("a.frag").spirv, good) << "the last good SPIR-V stays";

  // All or nothing: one failing shader in the batch keeps the others' old SPIR-V too.
  dir.write("b.frag", "#version 460\nlayout(location = 0) out vec4 color;\nvoid main() { color = vec4(1); }\n");
  std::vector<uint32_t> b_before = library.get("b.frag").spirv;
  EXPECT_FALSE(library.recompile({"a.frag", "b.frag"}).ok);
  EXPECT_EQ(library.get("b.frag").spirv, b_before);

  dir.write("include/value.glsl", "float value() { return 2.0; }\n");
  RecompileResult fixed = library.recompile({"a.frag", "b.frag"});
  ASSERT_TRUE(fixed.ok) << fixed.log;
  EXPECT_EQ(fixed.rebuilt, (std::vector<std::string>{"a.frag", "b.frag"}));
  EXPECT_NE(library.get("a.frag").spirv, good);
  EXPECT_NE(library.get("b.frag").spirv, b_before);
}

// ---------------------------------------------------------------------------------------------
// texfilter watch, end to end

const char* kReloadScene = R"({
  "image": {"width": 64, "height": 48},
  "camera": {"position": [0, 1, 3], "target": [0, 0, 0]},
  "background": [0.2, 0.3, 0.4],
  "textures": {"checker": {"type": "procedural", "pattern": "checkerboard", "size": [64, 64],
                           "color_a": [0.9, 0.8, 0.7], "color_b": [0.1, 0.2, 0.3]}},
  "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": [4, 1, 4]}}],
  "filters": ["hw-bilinear"]
})";

constexpr const char* kMainLine = "void main() { out_color = shade(filterTexture(textureCoord())); }";

class WatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy(TEXFILTER_SOURCE_DIR "/shaders", dir_ / "shaders", fs::copy_options::recursive);
    scene_ = dir_.write("scene.json", kReloadScene);
    frag_ = dir_ / "shaders/filters/hardware.frag";
    original_frag_ = readFile(frag_);
    ASSERT_NE(original_frag_.find(kMainLine), std::string::npos)
        << "the test edits this line of shaders/filters/hardware.frag; update the test with it";
    image_ = dir_ / "out/scene-hw-bilinear.png";
  }

  // Starts `watch` on the scene with `extra` arguments and --timeout `timeout_s`; waits for the first image.
  std::unique_ptr<ChildProcess> startWatch(const std::string& extra = "", int timeout_s = 300) {
    std::vector<std::string> argv = {TEXFILTER_CLI,
                                     "watch",
                                     scene_.string(),
                                     "-o",
                                     (dir_ / "out").string(),
                                     "--shader-dir",
                                     (dir_ / "shaders").string(),
                                     "--timeout",
                                     std::to_string(timeout_s)};
    std::istringstream more(extra);
    for (std::string a; more >> a;) argv.push_back(a);
    auto child = std::make_unique<ChildProcess>(argv, std::vector<std::string>{"TEXFILTER_VALIDATE=1"});
    auto ready = child->waitForPrefix("watch: wrote", 60s);
    EXPECT_TRUE(ready) << child->output();
    return child;
  }

  // Waits for the line of reload `n`; returns it with the indented lines that follow.
  std::string waitReload(ChildProcess& child, int n, std::chrono::milliseconds timeout = 60s) {
    auto line = child.waitForPrefix("reload " + std::to_string(n) + ":", timeout);
    if (!line) {
      ADD_FAILURE() << "no 'reload " << n << ":' line; output so far:\n" << child.output();
      return "";
    }
    std::string text = *line;
    // The continuation lines of an error come in the same write.
    auto at = child.output().find(*line);
    size_t pos = child.output().find('\n', at);
    while (pos != std::string::npos && child.output().compare(pos + 1, 2, "  ") == 0) {
      size_t end = child.output().find('\n', pos + 1);
      text += "\n" + child.output().substr(pos + 1, end - pos - 1);
      pos = end;
    }
    return text;
  }

  std::string tinted(const std::string& tint) {
    return replaced(original_frag_, kMainLine,
                    "void main() { out_color = shade(filterTexture(textureCoord())) * vec4(" + tint + "); }");
  }

  void expectCleanExit(ChildProcess& child) {
    int code = child.terminate();
    EXPECT_EQ(code, 0) << child.output();
    EXPECT_EQ(child.output().find("validation:"), std::string::npos) << child.output();
  }

  TempDir dir_;
  fs::path scene_, frag_, image_;
  std::string original_frag_;
};

TEST_F(WatchTest, EditErrorFixAndHeaderEdit) {
  auto child = startWatch();
  ASSERT_TRUE(child->running());
  const auto original = readPixels(image_);
  ASSERT_FALSE(original.empty());

  // 1. A filter shader edit changes the image (rename-save).
  auto edited_at = std::chrono::steady_clock::now();
  writeByRename(frag_, tinted("1.0, 0.25, 0.5, 1.0"));
  std::string line = waitReload(*child, 1);
  double latency_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - edited_at).count();
  EXPECT_NE(line.find(": ok in"), std::string::npos) << line;
  EXPECT_NE(line.find("rebuilt filters/hardware.frag"), std::string::npos) << line;
  EXPECT_EQ(line.find("scene.vert"), std::string::npos) << "only the edited shader is recompiled: " << line;
  const auto tinted_image = readPixels(image_);
  EXPECT_NE(tinted_image, original);
  std::cout << "edit to new image: " << latency_ms << " ms\n";
  RecordProperty("edit_to_image_ms", std::to_string(latency_ms));

  // 2. A syntax error: still running, file and line named, image unchanged (in-place write).
  std::string broken = tinted("1.0, 0.25, 0.5, 1.0") + "float broken = ;\n";
  int error_line = int(lineCount(broken));
  writeInPlace(frag_, broken);
  line = waitReload(*child, 2);
  EXPECT_NE(line.find("error"), std::string::npos) << line;
  EXPECT_NE(line.find("hardware.frag:" + std::to_string(error_line) + ":"), std::string::npos) << line;
  EXPECT_TRUE(child->running());
  EXPECT_EQ(readPixels(image_), tinted_image);

  // 3. The fix recovers: back to the original shader, back to the original image.
  writeByRename(frag_, original_frag_);
  line = waitReload(*child, 3);
  EXPECT_NE(line.find(": ok in"), std::string::npos) << line;
  EXPECT_EQ(readPixels(image_), original);

  // 4. An included header: its dependants are rebuilt, and only they.
  fs::path common = dir_ / "shaders/include/fragment_common.glsl";
  std::string common_text = readFile(common);
  writeByRename(common, replaced(common_text, "if (!LAMBERT) return albedo;", "if (!LAMBERT) return albedo * 0.5;"));
  line = waitReload(*child, 4);
  EXPECT_NE(line.find(": ok in"), std::string::npos) << line;
  EXPECT_NE(line.find("changed include/fragment_common.glsl"), std::string::npos) << line;
  EXPECT_NE(line.find("rebuilt filters/hardware.frag"), std::string::npos) << line;
  EXPECT_EQ(line.find("scene.vert"), std::string::npos) << "scene.vert does not include it: " << line;
  EXPECT_NE(readPixels(image_), original);

  // A header both stages include rebuilds both; a broken header is reported in the header.
  fs::path interface = dir_ / "shaders/include/scene_interface.glsl";
  std::string interface_text = readFile(interface);
  writeByRename(interface, interface_text + "int broken_in_header = ;\n");
  line = waitReload(*child, 5);
  EXPECT_NE(line.find("scene_interface.glsl:" + std::to_string(lineCount(interface_text) + 1) + ":"), std::string::npos)
      << line;
  writeByRename(interface, interface_text + "// a comment\n");
  line = waitReload(*child, 6);
  EXPECT_NE(line.find(": ok in"), std::string::npos) << line;
  EXPECT_NE(line.find("scene.vert"), std::string::npos) << line;
  EXPECT_NE(line.find("filters/hardware.frag"), std::string::npos) << line;

  // Files that are not shaders (an editor's swap file) are not reloads.
  dir_.write("shaders/filters/.hardware.frag.swp", "x");
  writeInPlace(common, common_text);
  line = waitReload(*child, 7);
  EXPECT_NE(line.find(": ok in"), std::string::npos) << line;
  EXPECT_EQ(readPixels(image_), original);

  // A shader that built the textures, not a pipeline: the renderer (and its textures) is rebuilt.
  fs::path procedural = dir_ / "shaders/texture/procedural.comp";
  writeByRename(procedural, readFile(procedural) + "// touched\n");
  line = waitReload(*child, 8);
  EXPECT_NE(line.find("rebuilt texture/procedural.comp; renderer rebuilt"), std::string::npos) << line;
  EXPECT_EQ(readPixels(image_), original);
  expectCleanExit(*child);
}

TEST_F(WatchTest, ABadSceneKeepsTheOldOneAndNamesTheField) {
  auto child = startWatch();
  const auto original = readPixels(image_);
  ASSERT_FALSE(original.empty());
  std::string scene_text = readFile(scene_);
  writeByRename(scene_, replaced(scene_text, "\"width\": 64", "\"width\": -3"));
  std::string line = waitReload(*child, 1);
  EXPECT_NE(line.find("error"), std::string::npos) << line;
  EXPECT_NE(line.find("image.width"), std::string::npos) << line;
  EXPECT_EQ(readPixels(image_), original);
  writeInPlace(scene_, replaced(scene_text, "[0.2, 0.3, 0.4]", "[0.9, 0.1, 0.1]"));
  line = waitReload(*child, 2);
  EXPECT_NE(line.find(": ok in"), std::string::npos) << line;
  EXPECT_NE(line.find("scene reloaded"), std::string::npos) << line;
  EXPECT_NE(readPixels(image_), original);
  expectCleanExit(*child);
}

// A deleted shader is a reload line of its own (it was silent), the last good version keeps
// rendering, and the file's return reloads it.
TEST_F(WatchTest, ADeletedShaderIsReportedAndItsReturnReloads) {
  auto child = startWatch();
  const auto original = readPixels(image_);
  ASSERT_FALSE(original.empty());
  fs::remove(frag_);
  const std::string removed = waitReload(*child, 1);
  EXPECT_NE(removed.find("error"), std::string::npos) << removed;
  EXPECT_NE(removed.find("filters/hardware.frag: the shader was removed"), std::string::npos) << removed;
  EXPECT_EQ(readPixels(image_), original);
  writeInPlace(frag_, tinted("1.0, 0.25, 0.5, 1.0"));
  const std::string back = waitReload(*child, 2);
  EXPECT_NE(back.find(": ok in"), std::string::npos) << back;
  EXPECT_NE(readPixels(image_), original);
  expectCleanExit(*child);
}

// `watch` keeps reloading after the shader folder is removed and copied back with an edit.
TEST_F(WatchTest, KeepsReloadingAfterTheShaderFolderIsRemovedAndMadeAgain) {
  auto child = startWatch();
  const auto original = readPixels(image_);
  ASSERT_FALSE(original.empty());
  fs::path saved = dir_ / "shaders.saved";
  fs::copy(dir_ / "shaders", saved, fs::copy_options::recursive);
  fs::remove_all(dir_ / "shaders");
  // A scene edit after the removal: once its reload line is out, the watcher has read the
  // removal too (one queue, in order), so the folder below is new to it, not a race.
  writeInPlace(scene_, readFile(scene_));
  ASSERT_FALSE(waitReload(*child, 1).empty());
  std::ofstream(saved / "filters/hardware.frag", std::ios::trunc) << tinted("1.0, 0.25, 0.5, 1.0");
  fs::copy(saved, dir_ / "shaders", fs::copy_options::recursive);
  // The copy may be seen in several reloads (some failing while includes are missing); one of
  // them must be ok and show the edit.
  bool edited = false;
  auto deadline = std::chrono::steady_clock::now() + 60s;
  while (!edited && std::chrono::steady_clock::now() < deadline) {
    auto ok = child->waitForLine(
        [](const std::string& l) { return l.rfind("reload ", 0) == 0 && l.find(": ok in") != std::string::npos; }, 5s);
    edited = ok && readPixels(image_) != original;
  }
  EXPECT_TRUE(edited) << child->output();
  expectCleanExit(*child);
}

// --timeout holds while a reload is still running: a scene edited into a long simulation
// (a reaction-diffusion texture near its work limit, a minute or more on lavapipe) does not keep
// `watch --timeout 3` alive until the simulation ends.
TEST_F(WatchTest, TimeoutHoldsWhileAReloadIsStillRunning) {
  auto child = startWatch("", 3);
  if (HasFailure()) return;  // no first image
  writeByRename(scene_, replaced(readFile(scene_), R"("pattern": "checkerboard", "size": [64, 64],)",
                                 R"("pattern": "reaction_diffusion", "size": [2048, 2048],
                                    "reaction_diffusion": {"steps": 1000},)"));
  EXPECT_EQ(child->wait(60s), 0) << child->output();
  EXPECT_NE(child->output().find("watch: --timeout passed while a reload was still running"), std::string::npos)
      << child->output();
}

// SIGTERM while a long reaction-diffusion simulation runs (2048x2048, 1000 steps: more than 100 s
// on lavapipe here): the steps go to the device in chunks of a fraction of a second and the stop
// flag is looked at between them, so watch ends (exit 0, as documented) within a few seconds
// instead of after the whole simulation; no image or hidden temporary is left. Once during the
// first render, once during a reload. The bound (10 s) is generous; the simulation takes far longer.
TEST_F(WatchTest, SigtermStopsALongSimulationWithinSeconds) {
  const std::string long_texture = R"("pattern": "reaction_diffusion", "size": [2048, 2048],
                                      "reaction_diffusion": {"steps": 1000},)";
  const std::string quick_scene = readFile(scene_);
  writeByRename(scene_, replaced(quick_scene, R"("pattern": "checkerboard", "size": [64, 64],)", long_texture));
  {
    std::vector<std::string> argv = {TEXFILTER_CLI,
                                     "watch",
                                     scene_.string(),
                                     "-o",
                                     (dir_ / "first").string(),
                                     "--shader-dir",
                                     (dir_ / "shaders").string()};
    ChildProcess child(argv, {"TEXFILTER_VALIDATE=1"});
    ::poll(nullptr, 0, 3000);  // into the simulation (the handlers are installed at once)
    ASSERT_TRUE(child.running()) << child.output();
    EXPECT_EQ(child.terminate(10s), 0) << child.output();
    EXPECT_TRUE(!fs::exists(dir_ / "first") || fs::is_empty(dir_ / "first")) << "files left in the output folder";
  }
  writeByRename(scene_, quick_scene);
  auto child = startWatch();
  writeByRename(scene_, replaced(quick_scene, R"("pattern": "checkerboard", "size": [64, 64],)", long_texture));
  ::poll(nullptr, 0, 3000);  // the change is seen within 250 ms; the reload is then in the simulation
  ASSERT_TRUE(child->running()) << child->output();
  EXPECT_EQ(child->terminate(10s), 0) << child->output();
  EXPECT_NE(child->output().find("watch: stopped after 0 reloads"), std::string::npos) << child->output();
  for (const auto& entry : fs::directory_iterator(dir_ / "out"))
    EXPECT_EQ(entry.path().filename().string().rfind('.', 0), std::string::npos)
        << "a hidden temporary: " << entry.path();
}

TEST_F(WatchTest, MaxReloadsAndTimeoutBoundTheRun) {
  auto bounded = runCli("watch '" + scene_.string() + "' -o '" + (dir_ / "out").string() + "' --timeout 0.5");
  EXPECT_EQ(bounded.exit_code, 0) << bounded.output;
  EXPECT_NE(bounded.output.find("stopped after 0 reloads"), std::string::npos) << bounded.output;
  auto child = startWatch("--max-reloads 1");
  writeByRename(frag_, tinted("0.5, 0.5, 0.5, 1.0"));
  EXPECT_EQ(child->wait(60s), 0) << child->output();
  EXPECT_NE(child->output().find("stopped after 1 reloads"), std::string::npos) << child->output();
  auto bad = runCli("watch '" + (dir_ / "missing.json").string() + "' -o '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

TEST_F(WatchTest, FiftyEditCyclesLeakNeitherMemoryNorDescriptors) {
  auto child = startWatch();
  ASSERT_TRUE(child->running());
  long rss_warm = 0;
  size_t fds_warm = 0;
  long rss_max = 0;
  const int kCycles = 50;
  for (int i = 1; i <= kCycles; ++i) {
    bool error = i % 5 == 0;
    std::string tint = std::to_string(0.5 + 0.01 * i) + ", 1.0, 1.0, 1.0";
    std::string text = tinted(tint) + (error ? "float broken = ;\n" : "");
    if (i % 2)
      writeByRename(frag_, text);
    else
      writeInPlace(frag_, text);
    std::string line = waitReload(*child, i);
    ASSERT_FALSE(line.empty());
    EXPECT_NE(line.find(error ? ": error" : ": ok in"), std::string::npos) << line;
    // Settled counts: a descriptor the driver or the layer holds for a moment after the reload
    // line (7 against 8 on a fresh machine) is not a leak; one more per cycle would be.
    if (i == 10) {
      rss_warm = child->rssKiB();
      fds_warm = child->settledOpenFds();
    }
    if (i > 10) {
      rss_max = std::max(rss_max, child->rssKiB());
      EXPECT_LE(child->settledOpenFds(), fds_warm) << "cycle " << i;
    }
  }
  std::cout << "RSS after 10 cycles " << rss_warm << " KiB, at most " << rss_max << " KiB over cycles 11.." << kCycles
            << "; open fds " << fds_warm << "\n";
  RecordProperty("rss_warm_kib", std::to_string(rss_warm));
  RecordProperty("rss_max_kib", std::to_string(rss_max));
  EXPECT_GT(rss_warm, 0);
  EXPECT_LT(rss_max - rss_warm, 16 * 1024) << "RSS grew by more than 16 MiB over 40 reloads";
  expectCleanExit(*child);
}

}  // namespace
}  // namespace tf::test
