// Shader cache with dependency-based invalidation.
#include "vk/shader_library.h"

#include <atomic>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/install_paths.h"

namespace tf {

namespace {

std::optional<std::filesystem::path> installedSpirvDir() {
  try {
    return dataPaths().spirv;
  } catch (const InputError&) {  // neither installed nor a build tree: --shader-dir only, compile
    return std::nullopt;
  }
}

uint64_t nextLibraryId() {
  static std::atomic<uint64_t> next{1};
  return next++;
}

}  // namespace

ShaderLibrary::ShaderLibrary(std::filesystem::path shader_dir)
    : ShaderLibrary(std::move(shader_dir), installedSpirvDir()) {}

ShaderLibrary::ShaderLibrary(std::filesystem::path shader_dir, std::optional<std::filesystem::path> spirv_dir)
    : compiler_(std::move(shader_dir)), id_(nextLibraryId()) {
  if (spirv_dir && !spirv_dir->empty())
    prebuilt_.emplace(*spirv_dir, compiler_.shaderDir());
  else
    no_prebuilt_why_ = "no prebuilt SPIR-V folder";
}

const CompiledShader& ShaderLibrary::get(const std::string& relative_path) {
  auto it = cache_.find(relative_path);
  if (it != cache_.end()) return it->second;
  std::string why = no_prebuilt_why_;
  std::optional<CompiledShader> shader;
  if (prebuilt_) shader = prebuilt_->load(relative_path, &why);
  if (shader) {
    ++prebuilt_loads_;
    if (log_) *log_ << "shader " << relative_path << ": prebuilt SPIR-V (" << prebuilt_->spirvDir().string() << ")\n";
  } else {
    if (log_) *log_ << "shader " << relative_path << ": compiled (" << why << ")\n";
    shader = compiler_.compile(relative_path);
    ++compiles_;
  }
  return cache_.emplace(relative_path, std::move(*shader)).first->second;
}

void ShaderLibrary::bump(const std::string& relative_path) {
  ++generations_[relative_path];
  ++epoch_;
}

void ShaderLibrary::dropPrebuilt() {
  prebuilt_.reset();
  no_prebuilt_why_ = "after a hot reload every shader is compiled";
}

std::vector<std::string> ShaderLibrary::invalidate(const std::filesystem::path& changed) {
  dropPrebuilt();
  std::vector<std::string> dropped = dependants(changed);
  for (const auto& name : dropped) {
    cache_.erase(name);
    bump(name);
  }
  return dropped;
}

std::vector<std::string> ShaderLibrary::dependants(const std::filesystem::path& changed) const {
  std::vector<std::string> result;
  std::error_code ec;
  auto target = std::filesystem::weakly_canonical(changed, ec);
  for (const auto& [name, shader] : cache_)
    for (const auto& dep : shader.dependencies)
      if (dep == target) {
        result.push_back(name);
        break;
      }
  return result;
}

RecompileResult ShaderLibrary::recompile(const std::vector<std::string>& relative_paths) {
  dropPrebuilt();
  RecompileResult result;
  std::map<std::string, CompiledShader> scratch;
  std::set<std::string> seen_lines;  // a broken header fails each dependant the same way
  for (const auto& name : relative_paths) {
    if (scratch.count(name)) continue;
    try {
      scratch.emplace(name, compiler_.compile(name));
      ++compiles_;
    } catch (const ShaderCompileError& e) {
      result.ok = false;
      std::istringstream lines(e.what());
      for (std::string line; std::getline(lines, line);)
        if (!line.empty() && seen_lines.insert(line).second) result.log += line + "\n";
    }
  }
  if (!result.ok) return result;
  for (auto& [name, shader] : scratch) {
    cache_[name] = std::move(shader);
    bump(name);
    result.rebuilt.push_back(name);
  }
  return result;
}

}  // namespace tf
