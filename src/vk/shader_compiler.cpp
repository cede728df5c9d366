// glslang-based shader compilation with a file-system includer.
#include "vk/shader_compiler.h"

#include "core/folder_path.h"
#include "core/install_paths.h"
#include "core/regular_file.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <utility>

namespace tf {

namespace fs = std::filesystem;

namespace {

std::mutex g_glslang_mutex;
int g_glslang_users = 0;

// A shader or include larger than this is no shader: the largest shipped file is 31 KB.
constexpr uintmax_t kMaxShaderFileBytes = 1u << 20;

std::string readText(const fs::path& path) {
  // Checked before opening: opening a FIFO for reading would block until a writer came.
  if (std::string reason = notRegularFileReason(path); !reason.empty())
    throw ShaderCompileError(path.string() + ": " + reason + ", expected a shader file");
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxShaderFileBytes)
    throw ShaderCompileError(path.string() + ": " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(kMaxShaderFileBytes) + " a shader file may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShaderCompileError(path.string() + ": cannot read shader file");
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    text.append(buffer, size_t(in.gcount()));
    if (text.size() > kMaxShaderFileBytes)  // a file that grows while it is read, or one stat cannot size
      throw ShaderCompileError(path.string() + ": more than the " + std::to_string(kMaxShaderFileBytes) +
                               " bytes a shader file may have");
  }
  // A read error (EIO from a file under /proc) is an error, not the end of the source.
  if (in.bad()) throw ShaderCompileError(path.string() + ": cannot read shader file (a read error)");
  // glslang takes a source as a C string: a NUL would end it there, silently.
  if (size_t nul = text.find('\0'); nul != std::string::npos)
    throw ShaderCompileError(path.string() + ": byte " + std::to_string(nul) +
                             " is a NUL character; a shader file is text");
  return text;
}

// glslang's log as one line per error, without its closing lines, blank lines and trailing newline.
std::string errorLines(const std::string& log) {
  std::istringstream in(log);
  std::string result;
  for (std::string line; std::getline(in, line);) {
    // glslang's closing lines: "N compilation errors.  No code generated." and, after a failed
    // include, "file:line: '' : compilation terminated" (the same place again).
    if (line.empty() || line.find("compilation errors.  No code generated.") != std::string::npos ||
        line.find("'' : compilation terminated") != std::string::npos)
      continue;
    result += (result.empty() ? "" : "\n") + line;
  }
  return result.empty() ? "glslang failed without a message" : result;
}

EShLanguage stageFor(const fs::path& path) {
  auto ext = path.extension().string();
  if (ext == ".vert") return EShLangVertex;
  if (ext == ".frag") return EShLangFragment;
  if (ext == ".comp") return EShLangCompute;
  throw ShaderCompileError(path.string() + ": unknown shader stage (expected .vert, .frag or .comp)");
}

// Deeper nesting than any real shader needs; a chain this deep is a mistake.
constexpr size_t kMaxIncludeDepth = 32;
// Bounds on one compile's includes, counted at every #include glslang expands (a guarded header
// included again still counts): a fan-out of tiny files that each include the next twice would
// otherwise expand 2^depth times. The shipped shaders need a few dozen.
constexpr size_t kMaxIncludes = 1024;
constexpr size_t kMaxIncludedBytes = 8u << 20;

// Resolves #include "x" against the including file's folder, then the include folder, and only
// to files inside `roots` (canonical paths, symbolic links followed): a scene's shader must not
// read files it was not given, and glslang would print the first identifier of any file it reads
// in its error message. An include of a file that is still being read (a cycle: a file that
// includes itself, or two that include each other), nesting deeper than kMaxIncludeDepth and more
// than kMaxIncludes includes or kMaxIncludedBytes of them are errors: glslang itself would expand
// a cycle without end. glslang reports the message at the `#include` line (`file:line`).
class FileIncluder : public glslang::TShader::Includer {
 public:
  FileIncluder(fs::path main_file, fs::path include_dir, std::vector<fs::path> roots, std::vector<fs::path>* deps)
      : include_dir_(std::move(include_dir)), roots_(std::move(roots)), deps_(deps), chain_{std::move(main_file)} {}

  // glslang asks includeSystem whenever includeLocal fails, and reports only the second
  // answer, so an error that is not "not found" is kept and given again.
  IncludeResult* includeLocal(const char* header, const char* includer, size_t depth) override {
    fs::path base = fs::path(includer).parent_path();
    IncludeResult* result = resolve(header, depth, {base / header, include_dir_ / header});
    if (result->headerName.empty() && !not_found_) local_error_ = std::string(result->headerData, result->headerLength);
    return result;
  }
  IncludeResult* includeSystem(const char* header, const char*, size_t depth) override {
    if (!local_error_.empty()) return failure(std::exchange(local_error_, {}));
    return resolve(header, depth, {include_dir_ / header});
  }
  void releaseInclude(IncludeResult* result) override {
    if (!result) return;
    delete static_cast<std::string*>(result->userData);
    delete result;
  }

 private:
  static IncludeResult* failure(const std::string& text) {
    auto* message = new std::string(text);
    return new IncludeResult("", message->data(), message->size(), message);
  }

  bool allowed(const fs::path& canonical) const {
    return std::any_of(roots_.begin(), roots_.end(),
                       [&](const fs::path& root) { return isInsideFolder(canonical, root); });
  }

  std::string rootList() const {
    std::string list;
    for (size_t i = 0; i < roots_.size(); ++i)
      list += (i == 0 ? "" : i + 1 == roots_.size() ? " and " : ", ") + roots_[i].string();
    return list;
  }

  // `depth` is glslang's count of open includes plus one, so chain_[0..depth-1] (the main file
  // and the includes being read) are the files this one would be nested in: glslang reads
  // includes depth first, so every deeper entry left in chain_ is finished.
  IncludeResult* resolve(const char* header, size_t depth, std::initializer_list<fs::path> candidates) {
    not_found_ = false;
    chain_.resize(std::min(chain_.size(), std::max<size_t>(depth, 1)));
    if (depth > kMaxIncludeDepth)
      return failure("includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " files");
    if (++includes_ > kMaxIncludes)
      return failure("more than " + std::to_string(kMaxIncludes) + " includes in one shader");
    bool outside = false;
    for (const auto& candidate : candidates) {
      std::error_code ec;
      // Confinement before existence: whether a file outside exists is not the shader's business.
      fs::path canonical = fs::weakly_canonical(candidate, ec);
      if (ec || !allowed(canonical)) {
        outside = true;
        continue;
      }
      if (!fs::exists(canonical, ec)) continue;
      if (std::string reason = notRegularFileReason(canonical); !reason.empty())
        return failure(candidate.string() + " " + reason);
      if (std::find(chain_.begin(), chain_.end(), canonical) != chain_.end()) {
        std::string cycle;
        for (auto it = std::find(chain_.begin(), chain_.end(), canonical); it != chain_.end(); ++it)
          cycle += it->filename().string() + " -> ";
        return failure("include cycle: " + cycle + canonical.filename().string());
      }
      std::unique_ptr<std::string> text;
      try {
        text = std::make_unique<std::string>(readText(canonical));
      } catch (const ShaderCompileError& e) {
        return failure(e.what());
      }
      included_bytes_ += text->size();
      if (included_bytes_ > kMaxIncludedBytes)
        return failure("more than " + std::to_string(kMaxIncludedBytes) + " bytes of includes in one shader");
      if (std::find(deps_->begin(), deps_->end(), canonical) == deps_->end()) deps_->push_back(canonical);
      chain_.push_back(canonical);
      std::string* data = text.release();
      return new IncludeResult(canonical.string(), data->data(), data->size(), data);
    }
    if (outside)
      return failure(std::string("cannot include '") + header + "' (a shader includes files from " + rootList() +
                     " only), refused");  // glslang adds " for header name: <header>"
    not_found_ = true;
    return failure(std::string("cannot find include file '") + header + "'");
  }

  fs::path include_dir_;
  std::vector<fs::path> roots_;
  std::vector<fs::path>* deps_;
  std::vector<fs::path> chain_;  // the main file, then the includes open at the last request
  bool not_found_ = false;       // the last resolve found no candidate
  std::string local_error_;      // includeLocal's error for the includeSystem call that follows
  size_t includes_ = 0;          // includes resolved so far, repeats counted
  size_t included_bytes_ = 0;
};

}  // namespace

fs::path defaultShaderDir() { return dataPaths().shaders; }

ShaderCompiler::ShaderCompiler(fs::path shader_dir) : shader_dir_(std::move(shader_dir)) {
  std::lock_guard lock(g_glslang_mutex);
  if (g_glslang_users++ == 0) glslang::InitializeProcess();
}

ShaderCompiler::~ShaderCompiler() {
  std::lock_guard lock(g_glslang_mutex);
  if (--g_glslang_users == 0) glslang::FinalizeProcess();
}

CompiledShader ShaderCompiler::compile(const fs::path& relative_path) const {
  fs::path path = fs::weakly_canonical(shader_dir_ / relative_path);
  CompiledShader result;
  result.dependencies.push_back(path);
  std::string source = readText(path);
  EShLanguage stage = stageFor(path);

  glslang::TShader shader(stage);
  const char* sources[] = {source.c_str()};
  std::string name = path.string();
  const char* names[] = {name.c_str()};
  shader.setStringsWithLengthsAndNames(sources, nullptr, names, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
  shader.setEntryPoint("main");
  // A shader of the shader folder includes from that folder; any other (a scene's) from its own
  // folder and the interface folder (shader_dir/include).
  std::error_code ec;
  const fs::path root = fs::weakly_canonical(shader_dir_, ec);
  std::vector<fs::path> roots{root};
  if (!isInsideFolder(path, root)) roots = {path.parent_path(), fs::weakly_canonical(shader_dir_ / "include", ec)};
  FileIncluder includer(path, shader_dir_ / "include", std::move(roots), &result.dependencies);
  auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 460, false, messages, includer)) {
    throw ShaderCompileError(errorLines(shader.getInfoLog()));
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    const std::string log = program.getInfoLog();
    // A filter written against the filter-author interface without its entry point (or with
    // another signature): glslang's message names a mangled prototype; say what is expected.
    if (log.find("No function definition") != std::string::npos && log.find("filterTexture(") != std::string::npos)
      throw ShaderCompileError(name +
                               ":1: error: no definition of 'vec4 filterTexture(Footprint f)', which a filter "
                               "including texfilter/filter_v1.glsl must define (docs/writing-a-filter.md)");
    throw ShaderCompileError(name + ": link failed: " + errorLines(log));
  }
  glslang::SpvOptions options;
  options.generateDebugInfo = false;
  options.validate = true;
  glslang::GlslangToSpv(*program.getIntermediate(stage), result.spirv, &options);
  return result;
}

}  // namespace tf
