// Maps changed files to shader recompiles, pipeline drops and scene reloads, keeping the last
// good state on any failure.
#include "reload/reload_controller.h"

#include <algorithm>
#include <sstream>

#include "core/errors.h"
#include "core/folder_path.h"
#include "scene/scene_parser.h"
#include "vk/device.h"
#include "vk/shader_library.h"
#include "vk/vk_check.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

bool isShaderSourceName(const fs::path& path) {
  static const char* kExtensions[] = {".vert", ".frag", ".comp", ".glsl", ".h"};
  std::string ext = path.extension().string();
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

fs::path canonicalOrAbsolute(const fs::path& path) {
  std::error_code ec;
  fs::path result = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::absolute(path) : result;
}

// glslang ends a failed compile with "ERROR: N compilation errors.  No code generated.", which
// names no file; the lines before it carry `file:line: message`.
std::string withoutSummaryLines(const std::string& log) {
  std::istringstream in(log);
  std::string result;
  for (std::string line; std::getline(in, line);) {
    if (line.find("compilation errors.  No code generated.") != std::string::npos) continue;
    if (line.empty()) continue;
    result += line + "\n";
  }
  return result.empty() ? log : result;
}

}  // namespace

ReloadController::ReloadController(const Device& device, ShaderLibrary& shaders, ReloadOptions options)
    : device_(device),
      shaders_(shaders),
      options_(std::move(options)),
      shader_dir_(canonicalOrAbsolute(shaders.shaderDir())),
      watcher_(options_.settle) {
  if (!options_.load_scene) options_.load_scene = [](const fs::path& file) { return loadSceneFile(file); };
  if (!options_.modes_for) options_.modes_for = [](const SceneDesc& s) { return s.filters; };
  options_.scene_file = canonicalOrAbsolute(options_.scene_file);
  buildRenderer(options_.load_scene(options_.scene_file));
  watcher_.watchTree(shader_dir_);
  watchSceneInputs();
}

ReloadController::~ReloadController() {
  if (device_.device()) vkDeviceWaitIdle(device_.device());
}

void ReloadController::buildRenderer(const SceneDesc& scene) {
  // Built beside the old one: if anything fails the old renderer is untouched.
  auto renderer =
      std::make_unique<SceneRenderer>(device_, shaders_, scene, options_.modes_for(scene), options_.rebuild_mips);
  for (const auto& mode : scene.filters) renderer->prepare(mode);
  VK_CHECK(vkDeviceWaitIdle(device_.device()));
  renderer_ = std::move(renderer);
  scene_ = scene;
  ++renderer_generation_;
}

void ReloadController::watchSceneInputs() {
  watcher_.watchFile(options_.scene_file);
  for (const auto& [name, texture] : scene_.textures) {
    std::error_code ec;
    if (texture.source == TextureSource::File && fs::is_directory(fs::absolute(texture.path).parent_path(), ec))
      watcher_.watchFile(texture.path);
  }
  // The scene's own filters: their shaders and what they include from outside the shader folder
  // (known once compiled; a renderer prepares every mode's pipeline when it is built).
  user_shader_inputs_.clear();
  for (const auto& row : scene_.declared_filter_modes) {
    const std::string name = row->fragment_shader.generic_string();
    std::vector<fs::path> inputs = {row->fragment_shader};
    if (shaders_.contains(name))
      for (const auto& dependency : shaders_.get(name).dependencies) inputs.push_back(dependency);
    for (const auto& input : inputs) {
      fs::path path = canonicalOrAbsolute(input);
      if (isInsideFolder(path, shader_dir_) || !user_shader_inputs_.insert(path).second) continue;
      std::error_code ec;
      if (fs::is_directory(path.parent_path(), ec)) watcher_.watchFile(path);
    }
  }
}

bool ReloadController::isSceneInput(const fs::path& path) const {
  if (path == options_.scene_file) return true;
  for (const auto& [name, texture] : scene_.textures)
    if (texture.source == TextureSource::File && canonicalOrAbsolute(texture.path) == path) return true;
  return false;
}

std::string ReloadController::relative(const fs::path& path) const {
  return isInsideFolder(path, shader_dir_) ? path.lexically_relative(shader_dir_).string() : path.string();
}

std::string ReloadController::errorState() const {
  if (!shader_error_.empty() && !scene_error_.empty()) return shader_error_ + scene_error_;
  return shader_error_.empty() ? scene_error_ : shader_error_;
}

std::optional<ReloadReport> ReloadController::poll(std::chrono::milliseconds timeout) {
  auto changed = watcher_.poll(timeout);
  if (changed.empty()) return std::nullopt;
  return apply(changed);
}

std::optional<ReloadReport> ReloadController::apply(const std::vector<fs::path>& changed) {
  auto start = std::chrono::steady_clock::now();
  ReloadReport report;
  bool scene_changed = false;
  std::vector<fs::path> shader_files;
  for (const auto& raw : changed) {
    fs::path path = canonicalOrAbsolute(raw);
    if (isSceneInput(path)) {
      scene_changed = true;
      report.changed.push_back(relative(path));
    } else if ((isInsideFolder(path, shader_dir_) && isShaderSourceName(path)) || isUserShaderInput(path)) {
      shader_files.push_back(path);
    }
  }
  size_t before = report.changed.size();
  if (!shader_files.empty()) reloadShaders(shader_files, report);
  bool shaders_reloaded = report.changed.size() > before || !report.ok;
  if (scene_changed) reloadScene(report);
  if (!scene_changed && !shaders_reloaded) return std::nullopt;
  report.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return report;
}

void ReloadController::reloadShaders(const std::vector<fs::path>& changed, ReloadReport& report) {
  std::set<std::string> batch = failed_batch_;
  std::vector<std::string> changed_names;
  for (const auto& path : changed) {
    auto dependants = shaders_.dependants(path);
    if (!dependants.empty() || !failed_batch_.empty()) changed_names.push_back(relative(path));
    batch.insert(dependants.begin(), dependants.end());
  }
  // A deleted entry point keeps its last good SPIR-V (nothing can be compiled from it), and the
  // reload says so: the file's return reloads it.
  std::vector<std::string> removed;
  for (auto it = batch.begin(); it != batch.end();) {
    std::error_code ec;
    if (fs::exists(shader_dir_ / *it, ec)) {
      ++it;
      continue;
    }
    removed.push_back(relative(shader_dir_ / *it));
    it = batch.erase(it);
  }
  if (!removed.empty()) {
    report.ok = false;
    std::string names = removed.front();
    for (size_t i = 1; i < std::min<size_t>(removed.size(), 3); ++i) names += ", " + removed[i];
    if (removed.size() > 3) names += " and " + std::to_string(removed.size() - 3) + " more";
    report.error += names +
                    (removed.size() == 1 ? ": the shader was removed; its last good version renders"
                                         : ": the shaders were removed; their last good versions render") +
                    " until the file is back\n";
  }
  if (batch.empty()) return;
  report.changed.insert(report.changed.end(), changed_names.begin(), changed_names.end());

  RecompileResult result = shaders_.recompile({batch.begin(), batch.end()});
  if (!result.ok) {
    failed_batch_ = batch;
    shader_error_ = withoutSummaryLines(result.log);
    report.ok = false;
    report.error += shader_error_;
    return;
  }
  failed_batch_.clear();
  shader_error_.clear();
  report.rebuilt_shaders = result.rebuilt;

  // Pipelines are only dropped with nothing in flight that could still use them.
  VK_CHECK(vkDeviceWaitIdle(device_.device()));
  std::set<std::string> in_pipelines = renderer_->pipelineShaders();
  std::set<std::string> drop;
  bool textures_changed = false;
  for (const auto& name : result.rebuilt) {
    if (options_.caller_shaders.count(name)) continue;
    if (in_pipelines.count(name))
      drop.insert(name);
    else
      textures_changed = true;  // compiled for something else the renderer built: its textures
  }
  if (textures_changed) {
    try {
      buildRenderer(scene_);
      report.renderer_rebuilt = true;
    } catch (const InputError& e) {
      shader_error_ = std::string(e.what()) + "\n";
      report.ok = false;
      report.error += shader_error_;
    }
  } else {
    report.pipelines_dropped = renderer_->dropPipelinesUsing(drop);
  }
}

void ReloadController::reloadScene(ReloadReport& report) {
  try {
    buildRenderer(options_.load_scene(options_.scene_file));
    scene_error_.clear();
    report.scene_reloaded = true;
    report.renderer_rebuilt = true;
    watchSceneInputs();
  } catch (const InputError& e) {
    scene_error_ = std::string(e.what()) + "\n";
    report.ok = false;
    report.error += scene_error_;
  }
}

std::string formatReloadReport(const ReloadReport& report, uint64_t index) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << "reload " << index << ": ";
  if (report.ok) {
    out << "ok in " << report.milliseconds << " ms";
    auto list = [&](const char* what, const std::vector<std::string>& names) {
      if (names.empty()) return;
      out << "; " << what;
      for (size_t i = 0; i < names.size(); ++i) out << (i ? ", " : " ") << names[i];
    };
    list("changed", report.changed);
    list("rebuilt", report.rebuilt_shaders);
    if (report.scene_reloaded)
      out << "; scene reloaded";
    else if (report.renderer_rebuilt)
      out << "; renderer rebuilt";
    else if (report.pipelines_dropped > 0)
      out << " (" << report.pipelines_dropped << (report.pipelines_dropped == 1 ? " pipeline" : " pipelines")
          << " dropped)";
    if (!report.note.empty()) out << "; " << report.note;
    out << "\n";
    return out.str();
  }
  out << "error in " << report.milliseconds << " ms, keeping the last good state: ";
  std::istringstream lines(report.error);
  bool first = true;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    out << (first ? "" : "  ") << line << "\n";
    first = false;
  }
  if (first) out << "\n";
  return out.str();
}

}  // namespace tf
