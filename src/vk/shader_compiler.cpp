// glslang-based shader compilation with a file-system includer.
#include "vk/shader_compiler.h"

#include "core/install_paths.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

namespace tf {

namespace fs = std::filesystem;

namespace {

std::mutex g_glslang_mutex;
int g_glslang_users = 0;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ShaderCompileError(path.string() + ": cannot read shader file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

EShLanguage stageFor(const fs::path& path) {
  auto ext = path.extension().string();
  if (ext == ".vert") return EShLangVertex;
  if (ext == ".frag") return EShLangFragment;
  if (ext == ".comp") return EShLangCompute;
  throw ShaderCompileError(path.string() + ": unknown shader stage (expected .vert, .frag or .comp)");
}

// Resolves #include "x" against the including file's folder, then the include folder.
class FileIncluder : public glslang::TShader::Includer {
 public:
  FileIncluder(fs::path include_dir, std::vector<fs::path>* deps)
      : include_dir_(std::move(include_dir)), deps_(deps) {}

  IncludeResult* includeLocal(const char* header, const char* includer, size_t) override {
    fs::path base = fs::path(includer).parent_path();
    return resolve(header, {base / header, include_dir_ / header});
  }
  IncludeResult* includeSystem(const char* header, const char*, size_t) override {
    return resolve(header, {include_dir_ / header});
  }
  void releaseInclude(IncludeResult* result) override {
    if (!result) return;
    delete static_cast<std::string*>(result->userData);
    delete result;
  }

 private:
  IncludeResult* resolve(const char* header, std::initializer_list<fs::path> candidates) {
    for (const auto& candidate : candidates) {
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec)) continue;
      fs::path canonical = fs::weakly_canonical(candidate);
      auto* text = new std::string(readText(canonical));
      deps_->push_back(canonical);
      return new IncludeResult(canonical.string(), text->data(), text->size(), text);
    }
    auto* message = new std::string(std::string("cannot find include file '") + header + "'");
    return new IncludeResult("", message->data(), message->size(), message);
  }

  fs::path include_dir_;
  std::vector<fs::path>* deps_;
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
  FileIncluder includer(shader_dir_ / "include", &result.dependencies);
  auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 460, false, messages, includer)) {
    throw ShaderCompileError(std::string(shader.getInfoLog()));
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) throw ShaderCompileError(name + ": link failed: " + program.getInfoLog());
  glslang::SpvOptions options;
  options.generateDebugInfo = false;
  options.validate = true;
  glslang::GlslangToSpv(*program.getIntermediate(stage), result.spirv, &options);
  return result;
}

}  // namespace tf
