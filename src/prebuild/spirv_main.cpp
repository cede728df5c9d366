// texfilter_spirv: the build's shader compiler (CMakeLists.txt runs it for every entry point). It
// compiles with the same code as the program (vk/shader_compiler.h), so the SPIR-V it writes is
// what a run-time compile would give, and records what each shader was compiled from
// (vk/prebuilt_spirv.h). A shader that does not compile fails the build with glslang's messages.
//   texfilter_spirv SHADER_DIR SPIRV_DIR RELATIVE_PATH...   SPIRV_DIR/<path>.spv and .deps
//   texfilter_spirv --list SHADER_DIR SPIRV_DIR              SPIRV_DIR/shader-files.txt
#include <exception>
#include <iostream>
#include <string>

#include "vk/prebuilt_spirv.h"
#include "vk/shader_compiler.h"

int main(int argc, char** argv) {
  using namespace tf;
  try {
    if (argc == 4 && std::string(argv[1]) == "--list") {
      writeShaderFileList(argv[2], argv[3]);
      return 0;
    }
    if (argc < 4) {
      std::cerr << "usage: texfilter_spirv SHADER_DIR SPIRV_DIR RELATIVE_PATH... | --list SHADER_DIR SPIRV_DIR\n";
      return 2;
    }
    ShaderCompiler compiler(argv[1]);
    for (int i = 3; i < argc; ++i) writePrebuilt(argv[1], argv[2], argv[i], compiler.compile(argv[i]));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
