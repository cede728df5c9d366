// glslang-based shader compilation with a file-system includer.
#include "vk/shader_compiler.h"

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

std::string readText(const fs::path& path) {
  // Checked before opening: opening a FIFO for reading would block until a writer came.
  if (std::string reason = notRegularFileReason(path); !reason.empty())
    throw ShaderCompileError(path.string() + ": " + reason + ", expected a shader file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShaderCompileError(path.string() + ": cannot read shader file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

// Resolves #include "x" against the including file's folder, then the include folder. An
// include of a file that is still being read (a cycle: a file that includes itself, or two that
// include each other) and nesting deeper than kMaxIncludeDepth are errors: glslang itself would
// expand a cycle without end. glslang reports the message at the `#include` line (`file:line`).
class FileIncluder : public glslang::TShader::Includer {
 public:
  FileIncluder(fs::path main_file, fs::path include_dir, std::vector<fs::path>* deps)
      : include_dir_(std::move(include_dir)), deps_(deps), chain_{std::move(main_file)} {}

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

  // `depth` is glslang's count of open includes plus one, so chain_[0..depth-1] (the main file
  // and the includes being read) are the files this one would be nested in: glslang reads
  // includes depth first, so every deeper entry left in chain_ is finished.
  IncludeResult* resolve(const char* header, size_t depth, std::initializer_list<fs::path> candidates) {
    not_found_ = false;
    chain_.resize(std::min(chain_.size(), std::max<size_t>(depth, 1)));
    if (depth > kMaxIncludeDepth)
      return failure("includes nested deeper than " + std::to_string(kMaxIncludeDepth) + " files");
    for (const auto& candidate : candidates) {
      std::error_code ec;
      if (!fs::exists(candidate, ec)) continue;
      if (std::string reason = notRegularFileReason(candidate); !reason.empty())
        return failure(candidate.string() + " " + reason);
      fs::path canonical = fs::weakly_canonical(candidate);
      if (std::find(chain_.begin(), chain_.end(), canonical) != chain_.end()) {
        std::string cycle;
        for (auto it = std::find(chain_.begin(), chain_.end(), canonical); it != chain_.end(); ++it)
          cycle += it->filename().string() + " -> ";
        return failure("include cycle: " + cycle + canonical.filename().string());
      }
      auto* text = new std::string(readText(canonical));
      if (std::find(deps_->begin(), deps_->end(), canonical) == deps_->end()) deps_->push_back(canonical);
      chain_.push_back(canonical);
      return new IncludeResult(canonical.string(), text->data(), text->size(), text);
    }
    not_found_ = true;
    return failure(std::string("cannot find include file '") + header + "'");
  }

  fs::path include_dir_;
  std::vector<fs::path>* deps_;
  std::vector<fs::path> chain_;  // the main file, then the includes open at the last request
  bool not_found_ = false;       // the last resolve found no candidate
  std::string local_error_;      // includeLocal's error for the includeSystem call that follows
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
  FileIncluder includer(path, shader_dir_ / "include", &result.dependencies);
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
