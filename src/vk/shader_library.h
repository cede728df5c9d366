// Compiled shaders by path, compiled on first use from the shader directory. Hot reload either
// drops the entries whose dependencies changed (the next get() recompiles them) or recompiles
// them in place with recompile(), which keeps the last good SPIR-V when a compile fails.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vk/shader_compiler.h"

namespace tf {

struct RecompileResult {
  bool ok = true;
  std::vector<std::string> rebuilt;  // on success: the shaders that now hold new SPIR-V
  std::string log;                   // on failure: glslang's `file:line: message` lines
};

class ShaderLibrary {
 public:
  explicit ShaderLibrary(std::filesystem::path shader_dir) : compiler_(std::move(shader_dir)) {}

  // `relative_path` is relative to the shader directory, e.g. "filters/hardware.frag".
  const CompiledShader& get(const std::string& relative_path);

  // Drops every cached shader that depends on `changed` (an absolute path); returns their paths.
  std::vector<std::string> invalidate(const std::filesystem::path& changed);

  // The cached shaders that depend on `changed` (an absolute path), without dropping them.
  std::vector<std::string> dependants(const std::filesystem::path& changed) const;

  // Compiles all of `relative_paths` into a scratch and swaps them in only if every one
  // succeeds: on any failure the cache (and so every pipeline's SPIR-V) stays as it was.
  RecompileResult recompile(const std::vector<std::string>& relative_paths);

  bool contains(const std::string& relative_path) const { return cache_.count(relative_path) != 0; }

  const std::filesystem::path& shaderDir() const { return compiler_.shaderDir(); }
  const ShaderCompiler& compiler() const { return compiler_; }

 private:
  ShaderCompiler compiler_;
  std::map<std::string, CompiledShader> cache_;
};

}  // namespace tf
