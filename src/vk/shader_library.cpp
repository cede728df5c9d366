// Shader cache with dependency-based invalidation.
#include "vk/shader_library.h"

namespace tf {

const CompiledShader& ShaderLibrary::get(const std::string& relative_path) {
  auto it = cache_.find(relative_path);
  if (it == cache_.end()) it = cache_.emplace(relative_path, compiler_.compile(relative_path)).first;
  return it->second;
}

std::vector<std::string> ShaderLibrary::invalidate(const std::filesystem::path& changed) {
  std::vector<std::string> dropped;
  std::error_code ec;
  auto target = std::filesystem::weakly_canonical(changed, ec);
  for (auto it = cache_.begin(); it != cache_.end();) {
    bool depends = false;
    for (const auto& dep : it->second.dependencies) depends = depends || dep == target;
    if (depends) {
      dropped.push_back(it->first);
      it = cache_.erase(it);
    } else {
      ++it;
    }
  }
  return dropped;
}

}  // namespace tf
