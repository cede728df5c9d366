// The device, shader library and closing validation check the drawing commands share.
#include "cli/command_context.h"

#include "vk/shader_compiler.h"

namespace tf {

std::filesystem::path shaderDirOf(const GlobalOptions& global) {
  return global.shader_dir.empty() ? defaultShaderDir() : std::filesystem::path(global.shader_dir);
}

CommandContext::CommandContext(const GlobalOptions& global)
    : global_(global), device_(global.deviceOptions()), shaders_(shaderDirOf(global)) {}

void CommandContext::checkValidationClean() const { tf::checkValidationClean(device_); }

}  // namespace tf
