// Shader cache with dependency-based invalidation.
#include "vk/shader_library.h"

#include <set>
#include <sstream>

namespace tf {

const CompiledShader& ShaderLibrary::get(const std::string& relative_path) {
  auto it = cache_.find(relative_path);
  if (it == cache_.end()) it = cache_.emplace(relative_path, compiler_.compile(relative_path)).first;
  return it->second;
}

std::vector<std::string> ShaderLibrary::invalidate(const std::filesystem::path& changed) {
  std::vector<std::string> dropped = dependants(changed);
  for (const auto& name : dropped) cache_.erase(name);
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
  RecompileResult result;
  std::map<std::string, CompiledShader> scratch;
  std::set<std::string> seen_lines;  // a broken header fails each dependant the same way
  for (const auto& name : relative_paths) {
    if (scratch.count(name)) continue;
    try {
      scratch.emplace(name, compiler_.compile(name));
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
    result.rebuilt.push_back(name);
  }
  return result;
}

}  // namespace tf
