// Run-time GLSL -> SPIR-V compilation through the glslang C++ API, with #include support that
// records every file a shader depends on (hot reload rebuilds a shader when any of them changes).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/errors.h"

namespace tf {

// A shader failed to compile; the message holds glslang's `file:line: message` lines.
class ShaderCompileError : public InputError {
 public:
  using InputError::InputError;
};

struct CompiledShader {
  std::vector<uint32_t> spirv;
  std::vector<std::filesystem::path> dependencies;  // the shader itself and every included file
};

class ShaderCompiler {
 public:
  // shader_dir holds the entry points; shader_dir/include is searched for #include "...".
  explicit ShaderCompiler(std::filesystem::path shader_dir);
  ~ShaderCompiler();

  // `relative_path` is relative to shader_dir; the stage comes from the extension (.vert/.frag/.comp).
  CompiledShader compile(const std::filesystem::path& relative_path) const;

  const std::filesystem::path& shaderDir() const { return shader_dir_; }

 private:
  std::filesystem::path shader_dir_;
};

// The shader directory used when --shader-dir is not given: the installed share/texfilter/shaders
// next to the executable, or the source tree's shaders/ for a build tree (core/install_paths.h).
std::filesystem::path defaultShaderDir();

}  // namespace tf
