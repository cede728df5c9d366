// Hot reload of shaders and the scene, shared by `texfilter watch` and `texfilter view`.
//
// A changed file under the shader folder is mapped, through the dependency lists the glslang
// includer recorded (ShaderLibrary::dependants), to the shaders that include it; those are
// recompiled together into a scratch and swapped in only if all compile (all or nothing, so
// shaders that share a changed header never mix old and new interfaces). Then, with the device
// idle, only the pipelines built from them are dropped (the next prepare() rebuilds them), or the
// renderer is rebuilt when a texture-building shader changed. On a failure the last good SPIR-V
// and pipelines stay, the failing batch is retried on every later shader change, and the error
// stays visible (errorState) until a reload succeeds. A changed scene file (or a file texture
// it names) is reparsed and a new renderer built beside the old one; a bad scene keeps the old.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "reload/file_watcher.h"
#include "render/scene_renderer.h"
#include "scene/filter_registry.h"
#include "scene/scene.h"

namespace tf {

class Device;
class ShaderLibrary;

struct ReloadOptions {
  std::filesystem::path scene_file;
  // Reads the scene (default: loadSceneFile); the commands add their --filter/--size overrides.
  std::function<SceneDesc(const std::filesystem::path&)> load_scene;
  // The modes a renderer is built for (default: the scene's own list).
  std::function<std::vector<FilterMode>(const SceneDesc&)> modes_for;
  bool rebuild_mips = false;
  // Shaders whose pipelines the caller owns (e.g. the viewer's compositor): reported in
  // ReloadReport::rebuilt_shaders for the caller to drop its pipelines, not the renderer's.
  std::set<std::string> caller_shaders;
  std::chrono::milliseconds settle{50};
};

struct ReloadReport {
  bool ok = true;
  std::vector<std::string> changed;          // the files that triggered it, relative where possible
  std::vector<std::string> rebuilt_shaders;  // recompiled and swapped in
  size_t pipelines_dropped = 0;
  bool renderer_rebuilt = false;  // a new scene, or a texture-building shader changed
  bool scene_reloaded = false;
  std::string error;  // glslang's `file:line: message` lines, or the scene's message
  double milliseconds = 0;
  std::string note;  // added by the caller to the printed line, e.g. "2 images written"
};

class ReloadController {
 public:
  // Loads the scene and builds the renderer; throws InputError for a bad scene (a start-up error
  // has no last good state to keep). Starts watching the shader folder and the scene.
  ReloadController(const Device& device, ShaderLibrary& shaders, ReloadOptions options);
  ~ReloadController();

  // Waits up to `timeout` for changes and reloads what they affect. nullopt when nothing that
  // matters changed (an editor's swap file, a shader no one uses).
  std::optional<ReloadReport> poll(std::chrono::milliseconds timeout);
  // The reload for a given list of changed files (absolute paths).
  std::optional<ReloadReport> apply(const std::vector<std::filesystem::path>& changed);

  SceneRenderer& renderer() { return *renderer_; }
  const SceneDesc& scene() const { return scene_; }  // the last good scene, overrides applied
  // Bumps whenever the renderer is replaced (the viewer then resets its per-scene state).
  uint64_t rendererGeneration() const { return renderer_generation_; }
  // What is wrong now (empty when the files on disk are what is running): shown by the viewer.
  std::string errorState() const;
  const FileWatcher& watcher() const { return watcher_; }

 private:
  void buildRenderer(const SceneDesc& scene);
  void watchSceneInputs();
  bool isSceneInput(const std::filesystem::path& path) const;
  // A scene-declared filter's shader, or a file it includes outside the shader folder.
  bool isUserShaderInput(const std::filesystem::path& path) const { return user_shader_inputs_.count(path) != 0; }
  void reloadShaders(const std::vector<std::filesystem::path>& changed, ReloadReport& report);
  void reloadScene(ReloadReport& report);
  std::string relative(const std::filesystem::path& path) const;

  const Device& device_;
  ShaderLibrary& shaders_;
  ReloadOptions options_;
  std::filesystem::path shader_dir_;                    // canonical
  std::set<std::filesystem::path> user_shader_inputs_;  // canonical; see isUserShaderInput
  FileWatcher watcher_;
  SceneDesc scene_;
  std::unique_ptr<SceneRenderer> renderer_;
  uint64_t renderer_generation_ = 0;
  std::set<std::string> failed_batch_;  // retried on each shader change until it compiles
  std::string shader_error_;
  std::string scene_error_;
};

// The report as printed by watch and view: one line "reload N: ok in T ms: ..." or
// "reload N: error ...: <first message>", further messages on indented lines below it.
std::string formatReloadReport(const ReloadReport& report, uint64_t index);

}  // namespace tf
