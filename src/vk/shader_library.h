// Compiled shaders by path, loaded on first use: the build's SPIR-V when the shader and all it
// includes are unchanged (vk/prebuilt_spirv.h), else compiled from the shader directory. Hot
// reload either drops the entries whose dependencies changed (the next get() recompiles them) or
// recompiles them in place with recompile(), which keeps the last good SPIR-V when a compile
// fails; after either, every shader is compiled. Each shader has a generation, bumped whenever
// its SPIR-V may have changed (dropped or recompiled), so a pipeline cache can tell which of its
// pipelines are stale (vk/pipeline_cache.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "vk/prebuilt_spirv.h"
#include "vk/shader_compiler.h"

namespace tf {

struct RecompileResult {
  bool ok = true;
  std::vector<std::string> rebuilt;  // on success: the shaders that now hold new SPIR-V
  std::string log;                   // on failure: glslang's `file:line: message` lines
};

class ShaderLibrary {
 public:
  // The build's SPIR-V comes from the program's data paths (core/install_paths.h), when found.
  explicit ShaderLibrary(std::filesystem::path shader_dir);
  // ... or from `spirv_dir`; nullopt: always compile.
  ShaderLibrary(std::filesystem::path shader_dir, std::optional<std::filesystem::path> spirv_dir);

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

  // 0 until invalidate() or recompile() first replaces the shader's SPIR-V, then one more each time.
  uint64_t generation(const std::string& relative_path) const {
    auto it = generations_.find(relative_path);
    return it == generations_.end() ? 0 : it->second;
  }
  // Bumped with any shader's generation: while it is unchanged, no generation has changed.
  uint64_t epoch() const { return epoch_; }
  // Unique among the libraries of this process (pipeline caches key on it, not on the address).
  uint64_t id() const { return id_; }

  const std::filesystem::path& shaderDir() const { return compiler_.shaderDir(); }
  const ShaderCompiler& compiler() const { return compiler_; }

  // How get() found each shader so far: the build's SPIR-V, or compiled (recompile() counts too).
  int prebuiltLoads() const { return prebuilt_loads_; }
  int compiles() const { return compiles_; }

  // Where get() prints one line per shader it loads (which way, and why it compiled); null: quiet.
  void setLog(std::ostream* log) { log_ = log; }

 private:
  ShaderCompiler compiler_;
  void dropPrebuilt();
  void bump(const std::string& relative_path);

  std::optional<PrebuiltSpirv> prebuilt_;  // dropped at the first hot reload
  std::string no_prebuilt_why_;            // why prebuilt_ is empty
  std::map<std::string, CompiledShader> cache_;
  std::map<std::string, uint64_t> generations_;
  uint64_t epoch_ = 0;
  uint64_t id_;
  int prebuilt_loads_ = 0;
  int compiles_ = 0;
  std::ostream* log_ = nullptr;
};

}  // namespace tf
