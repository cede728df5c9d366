// Writing and checking the build's SPIR-V and the manifests of what each shader was compiled from.
#include "vk/prebuilt_spirv.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/folder_path.h"
#include "core/regular_file.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

constexpr const char* kManifestHeader = "# texfilter prebuilt SPIR-V sources v1: size hash path";
constexpr uint32_t kSpirvMagic = 0x07230203;

std::optional<std::string> readBytes(const fs::path& path) {
  std::vector<uint8_t> bytes;
  if (!readFileBytes(path, bytes)) return std::nullopt;
  return std::string(bytes.begin(), bytes.end());
}

// Written under a temporary name and renamed, so a reader never sees half a file.
void writeBytes(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  fs::path partial = path;
  partial += ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) throw std::runtime_error(partial.string() + ": cannot write");
  }
  fs::rename(partial, path);
}

std::string hex(uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016" PRIx64, value);
  return text;
}

bool hiddenOrBackup(const fs::path& name) {
  const std::string text = name.filename().string();
  return text.empty() || text[0] == '.' || text.back() == '~';
}

}  // namespace

uint64_t contentHash(std::string_view bytes) {
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string listShaderFiles(const fs::path& shader_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  fs::recursive_directory_iterator it(shader_dir, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    if (hiddenOrBackup(it->path())) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec)) names.push_back(it->path().lexically_relative(shader_dir).generic_string());
  }
  if (ec) return "# cannot list " + shader_dir.string() + ": " + ec.message() + "\n";
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& name : names) out += name + "\n";
  return out;
}

void writePrebuilt(const fs::path& shader_dir, const fs::path& spirv_dir, const std::string& relative_path,
                   const CompiledShader& shader) {
  const fs::path root = fs::weakly_canonical(shader_dir);
  std::string manifest = std::string(kManifestHeader) + "\n";
  for (const auto& dep : shader.dependencies) {
    auto bytes = readBytes(dep);
    if (!bytes) throw std::runtime_error(dep.string() + ": cannot read");
    manifest += std::to_string(bytes->size()) + " " + hex(contentHash(*bytes)) + " " +
                dep.lexically_relative(root).generic_string() + "\n";
  }
  std::string spirv(reinterpret_cast<const char*>(shader.spirv.data()), shader.spirv.size() * sizeof(uint32_t));
  writeBytes(spirv_dir / (relative_path + ".spv"), spirv);
  writeBytes(spirv_dir / (relative_path + ".deps"), manifest);
}

void writeShaderFileList(const fs::path& shader_dir, const fs::path& spirv_dir) {
  const std::string listing = listShaderFiles(shader_dir);
  const fs::path path = spirv_dir / "shader-files.txt";
  if (readBytes(path) != listing) writeBytes(path, listing);
}

bool insideShaderFolder(const std::string& relative_path) {
  const fs::path path(relative_path);
  return !path.empty() && path.is_relative() && !path.has_root_name() && isInsideFolder(path, ".");
}

PrebuiltSpirv::PrebuiltSpirv(fs::path spirv_dir, fs::path shader_dir)
    : spirv_dir_(std::move(spirv_dir)), shader_dir_(std::move(shader_dir)) {}

bool PrebuiltSpirv::sameFiles(std::string* why) {
  if (!same_files_) {
    auto built = readBytes(spirv_dir_ / "shader-files.txt");
    if (!built)
      same_files_why_ = "no " + (spirv_dir_ / "shader-files.txt").string();
    else if (*built != listShaderFiles(shader_dir_))
      same_files_why_ = shader_dir_.string() + " holds other files than the build's shader folder";
    same_files_ = same_files_why_.empty();
  }
  if (!*same_files_ && why) *why = same_files_why_;
  return *same_files_;
}

std::optional<CompiledShader> PrebuiltSpirv::load(const std::string& relative_path, std::string* why) {
  auto fail = [&](const std::string& reason) -> std::optional<CompiledShader> {
    if (why) *why = reason;
    return std::nullopt;
  };
  // Only the shipped folder's shaders have prebuilt SPIR-V: a scene's own shader is named by an
  // absolute path (or one that leaves the folder), and spirv_dir_ / that path would be a file
  // beside it, which anyone who can write there could plant. A scene's shader always compiles.
  if (!insideShaderFolder(relative_path)) return fail("not a shader of the shader folder");
  if (!sameFiles(why)) return std::nullopt;
  const fs::path manifest_path = spirv_dir_ / (relative_path + ".deps");
  auto manifest = readBytes(manifest_path);
  if (!manifest) return fail("no " + manifest_path.string());
  std::istringstream lines(*manifest);
  std::string line;
  if (!std::getline(lines, line) || line != kManifestHeader) return fail(manifest_path.string() + ": another format");
  CompiledShader shader;
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(shader_dir_, ec);
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    uint64_t size = 0;
    std::string hash, path;
    if (!(fields >> size >> hash) || !std::getline(fields >> std::ws, path) || path.empty())
      return fail(manifest_path.string() + ": a malformed line");
    if (!insideShaderFolder(path)) return fail(manifest_path.string() + ": a source outside the shader folder");
    const fs::path source = fs::weakly_canonical(root / path, ec);
    auto bytes = readBytes(source);
    if (!bytes) return fail(path + " is missing");
    if (bytes->size() != size || hex(contentHash(*bytes)) != hash) return fail(path + " differs from the build's");
    shader.dependencies.push_back(source);
  }
  if (shader.dependencies.empty()) return fail(manifest_path.string() + ": lists no source");
  const fs::path spv_path = spirv_dir_ / (relative_path + ".spv");
  auto spirv = readBytes(spv_path);
  if (!spirv || spirv->size() < 20 || spirv->size() % 4 != 0)
    return fail(spv_path.string() + " is missing or truncated");
  shader.spirv.resize(spirv->size() / 4);
  std::copy(spirv->begin(), spirv->end(), reinterpret_cast<char*>(shader.spirv.data()));
  if (shader.spirv[0] != kSpirvMagic) return fail(spv_path.string() + " is not SPIR-V");
  return shader;
}

}  // namespace tf
