// The SPIR-V the build already compiled (build/spirv, installed as share/texfilter/spirv), taken
// in place of a run-time compile when nothing it was compiled from has changed, so a command does
// not spend its start-up recompiling every shader. The build writes, for each entry point,
// <shader>.spv and <shader>.deps (the size, hash and path, relative to the shader folder, of the
// shader and of every file it included), and shader-files.txt (every file of the shader folder).
// A shader's SPIR-V is used only when the shader folder holds exactly the files the build saw (a
// new file could take an include's place) and each file the shader was compiled from has the
// same size and hash; anything else compiles. A scene's own shader (outside the folder) always
// compiles. Hot reload always compiles (vk/shader_library.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "vk/shader_compiler.h"

namespace tf {

// 64-bit FNV-1a of the bytes: the key of a source file's content.
uint64_t contentHash(std::string_view bytes);

// The files under `shader_dir`, relative, sorted, one a line; names starting with '.' (and the
// folders so named) and ending in '~' (editor files) are left out, as the install leaves them out.
std::string listShaderFiles(const std::filesystem::path& shader_dir);

// The build's side: writes spirv_dir/<relative_path>.spv and .deps for `shader`, compiled from
// `shader_dir`. Throws std::runtime_error when a file cannot be written.
void writePrebuilt(const std::filesystem::path& shader_dir, const std::filesystem::path& spirv_dir,
                   const std::string& relative_path, const CompiledShader& shader);

// Writes spirv_dir/shader-files.txt (listShaderFiles) unless it already holds that text.
void writeShaderFileList(const std::filesystem::path& shader_dir, const std::filesystem::path& spirv_dir);

// Whether `relative_path` names a file inside the shader folder: relative, and not leaving it
// through "..". The only names with prebuilt SPIR-V.
bool insideShaderFolder(const std::string& relative_path);

// The run-time side, for one shader folder.
class PrebuiltSpirv {
 public:
  PrebuiltSpirv(std::filesystem::path spirv_dir, std::filesystem::path shader_dir);

  // The build's SPIR-V of `relative_path` with its dependencies (absolute, as ShaderCompiler
  // gives them) when every source is unchanged; else nullopt and, in `why`, the reason.
  std::optional<CompiledShader> load(const std::string& relative_path, std::string* why = nullptr);

  const std::filesystem::path& spirvDir() const { return spirv_dir_; }

 private:
  bool sameFiles(std::string* why);

  std::filesystem::path spirv_dir_;
  std::filesystem::path shader_dir_;
  std::optional<bool> same_files_;  // the folder listing is compared once
  std::string same_files_why_;
};

}  // namespace tf
