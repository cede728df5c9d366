// What a scene's shader can reach through the compiler (docs/hardening.md, "A scene's shader"):
// its includes stay inside its own folder and the interface folder (symbolic links followed,
// and whether a file outside exists is not told), a read error or a NUL byte is an error rather
// than the end of the source, and file sizes and include fan-out are bounded.
#include <gtest/gtest.h>

#include "test_util.h"
#include "vk/shader_compiler.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

const char* const kHead = "#version 460\n#extension GL_GOOGLE_include_directive : require\n";
const char* const kMain = "layout(location = 0) out vec4 color;\nvoid main() { color = vec4(1); }\n";

// compile()'s error for the scene shader `path`; "" when it compiles.
std::string compileError(const fs::path& path) {
  ShaderCompiler compiler(defaultShaderDir());
  try {
    compiler.compile(path);
  } catch (const ShaderCompileError& e) {
    return e.what();
  }
  return "";
}

class ShaderContainment : public ::testing::Test {
 protected:
  // scene/mine.frag including `header`.
  fs::path including(const std::string& header) {
    return dir_.write("scene/mine.frag", std::string(kHead) + "#include \"" + header + "\"\n" + kMain);
  }
  TempDir dir_;
};

TEST_F(ShaderContainment, IncludesOutsideTheShadersFolderAreRefusedUnread) {
  dir_.write("secret.glsl", "secret_identifier\n");
  fs::create_directories(dir_ / "scene");
  fs::create_symlink(dir_ / "secret.glsl", dir_ / "scene/link.glsl");
  const std::string folders = fs::weakly_canonical(dir_ / "scene").string() + " and " +
                              fs::weakly_canonical(defaultShaderDir() / "include").string() + " only), refused";
  for (const std::string header :
       {"/etc/passwd", "../secret.glsl", "link.glsl", "/nonexistent-texfilter/x.glsl", "../../../../etc/hostname"}) {
    const std::string error = compileError(including(header));
    EXPECT_NE(error.find("mine.frag:3:"), std::string::npos) << header << ": " << error;
    EXPECT_NE(error.find("cannot include '" + header + "' (a shader includes files from " + folders), std::string::npos)
        << header << ": " << error;
    EXPECT_EQ(error.find("'root'"), std::string::npos) << header << ": " << error;
    EXPECT_EQ(error.find("secret_identifier"), std::string::npos) << header << ": " << error;
  }
}

TEST_F(ShaderContainment, IncludesInsideTheFolderAndTheInterfaceCompile) {
  dir_.write("scene/sub/helper.glsl", "float helper() { return 0.5; }\n");
  dir_.write("scene/mine.frag", std::string(kHead) +
                                    "#include \"texfilter/filter_v1.glsl\"\n#include \"sub/helper.glsl\"\n" +
                                    "vec4 filterTexture(Footprint f) { return vec4(helper()); }\n");
  EXPECT_EQ(compileError(dir_ / "scene/mine.frag"), "");
}

// glslang takes the source as a C string: before, everything after a NUL was silently dropped.
TEST_F(ShaderContainment, ANulByteIsAnErrorNamingTheFileAndOffset) {
  const std::string head(kHead);
  const fs::path main = dir_.write("scene/mine.frag", head + std::string(1, '\0') + "garbage" + kMain);
  EXPECT_EQ(compileError(main),
            main.string() + ": byte " + std::to_string(head.size()) + " is a NUL character; a shader file is text");
  dir_.write("scene/helper.glsl", std::string("float a;\n") + '\0' + "float b;\n");
  const std::string error = compileError(including("helper.glsl"));
  EXPECT_NE(error.find("helper.glsl: byte 9 is a NUL character"), std::string::npos) << error;
  EXPECT_NE(error.find("mine.frag:3:"), std::string::npos) << error;
}

TEST_F(ShaderContainment, ShaderFilesOverTheSizeBoundAreRefusedBeforeReading) {
  const std::string big = std::string(kHead) + kMain + "// " + std::string(1u << 20, 'x') + "\n";
  const fs::path main = dir_.write("scene/mine.frag", big);
  EXPECT_EQ(compileError(main),
            main.string() + ": " + std::to_string(big.size()) + " bytes, more than the 1048576 a shader file may have");
  dir_.write("scene/big.glsl", "// " + std::string(1u << 20, 'x') + "\n");
  const std::string error = compileError(including("big.glsl"));
  EXPECT_NE(error.find("big.glsl: 1048580 bytes, more than the 1048576"), std::string::npos) << error;
}

// f0 includes f1 twice, f1 includes f2 twice, ...: 2^13 includes of tiny files; 2^24 took 25
// minutes before the bound.
TEST_F(ShaderContainment, IncludeFanOutIsBounded) {
  constexpr int kLevels = 13;
  for (int i = 0; i < kLevels; ++i) {
    const std::string next = "#include \"f" + std::to_string(i + 1) + ".glsl\"\n";
    dir_.write("scene/f" + std::to_string(i) + ".glsl", i + 1 < kLevels ? next + next : "// leaf\n");
  }
  const std::string error = compileError(including("f0.glsl"));
  EXPECT_NE(error.find("more than 1024 includes in one shader"), std::string::npos) << error;
}

// End to end: the scene's render is exit 2 with one line naming the shader, and none of the
// file's content.
TEST(ShaderContainmentCli, ASceneShaderIncludingEtcPasswdIsExitTwo) {
  TempDir dir;
  fs::path scene = dir.write("scene.json", R"({"image": {"width": 16, "height": 16},
    "textures": {"t": {"pattern": "checkerboard", "size": [16, 16], "cells": 4}},
    "objects": [{"shape": "quad", "texture": "t"}],
    "filter_modes": {"mine": {"shader": "mine.frag"}}, "filters": ["mine"]})");
  dir.write("mine.frag", std::string(kHead) + "#include \"texfilter/filter_v1.glsl\"\n#include \"/etc/passwd\"\n" +
                             "vec4 filterTexture(Footprint f) { return vec4(1); }\n");
  CommandResult r = runCli("render " + scene.string() + " -o " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("mine.frag:4:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot include '/etc/passwd'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("'root'"), std::string::npos) << r.output;
  std::error_code ec;
  EXPECT_TRUE(!fs::exists(dir / "out", ec) || fs::is_empty(dir / "out", ec)) << "an image was written";
}

}  // namespace
}  // namespace tf::test
