// Compiled shaders by path, compiled on first use from the shader directory. Hot reload drops
// the entries whose dependencies changed; the next get() recompiles them.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vk/shader_compiler.h"

namespace tf {

class ShaderLibrary {
 public:
  explicit ShaderLibrary(std::filesystem::path shader_dir) : compiler_(std::move(shader_dir)) {}

  // `relative_path` is relative to the shader directory, e.g. "filters/hardware.frag".
  const CompiledShader& get(const std::string& relative_path);

  // Drops every cached shader that depends on `changed` (an absolute path); returns their paths.
  std::vector<std::string> invalidate(const std::filesystem::path& changed);

  const std::filesystem::path& shaderDir() const { return compiler_.shaderDir(); }
  const ShaderCompiler& compiler() const { return compiler_; }

 private:
  ShaderCompiler compiler_;
  std::map<std::string, CompiledShader> cache_;
};

}  // namespace tf
