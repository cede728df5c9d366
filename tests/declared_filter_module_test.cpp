// A scene's filter module is checked against the filter interface before its pipeline is made
// (render/declared_filter_check.h): the first things a user tries (a shader with its own main(),
// descriptors of its own, satMean() without "needs": ["sat"], a huge local array) are one line
// and exit 2 naming the file, where they were a driver crash, a null address read, unbound
// descriptors or an allocation failure.
#include <gtest/gtest.h>

#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

const char* const kFilterHead =
    "#version 460\n#extension GL_GOOGLE_include_directive : require\n#include \"texfilter/filter_v1.glsl\"\n";

// Renders a one-quad scene whose only mode is `shader` (with `needs`), validated.
CommandResult renderDeclared(TempDir& dir, const std::string& shader, const std::string& needs = "[]") {
  const fs::path scene = dir.write("scene.json", R"({"image": {"width": 16, "height": 16},
    "textures": {"t": {"type": "procedural", "pattern": "checkerboard", "size": [16, 16], "cells": 4}},
    "objects": [{"shape": "quad", "texture": "t"}],
    "filter_modes": {"mine": {"shader": "mine.frag", "needs": )" +
                                                     needs + R"(}}, "filters": ["mine"]})");
  dir.write("mine.frag", shader);
  return runCli("--validate render " + scene.string() + " -o " + (dir / "out").string());
}

void expectRefused(const CommandResult& r, TempDir& dir, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("mine.frag (filter mode 'mine'): "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  std::error_code ec;
  EXPECT_TRUE(!fs::exists(dir / "out", ec) || fs::is_empty(dir / "out", ec)) << "an image was written";
}

TEST(DeclaredFilterModuleCli, SatMeanWithoutNeedsSatIsExitTwoNotANullRead) {
  TempDir dir;
  const std::string shader =
      std::string(kFilterHead) + "vec4 filterTexture(Footprint f) { return satMean(ivec2(0), ivec2(4)); }\n";
  expectRefused(renderDeclared(dir, shader, R"(["mip_chain"])"), dir, R"(add "needs": ["sat"])");
  TempDir with_sat;
  CommandResult r = renderDeclared(with_sat, shader, R"(["sat"])");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(with_sat / "out" / "scene-mine.png")) << r.output;
}

TEST(DeclaredFilterModuleCli, AShaderWithItsOwnMainIsExitTwo) {
  TempDir dir;
  expectRefused(renderDeclared(dir,
                               "#version 460\nlayout(location = 0) out vec4 color;\n"
                               "void main() { color = vec4(1, 0, 0, 1); }\n"),
                dir, "is not built on the filter interface");
}

TEST(DeclaredFilterModuleCli, DescriptorsOfItsOwnAreExitTwo) {
  TempDir dir;
  expectRefused(renderDeclared(dir, std::string(kFilterHead) +
                                        "layout(set = 0, binding = 7) uniform sampler2D mine;\n"
                                        "vec4 filterTexture(Footprint f) { return texture(mine, f.coord.xy); }\n"),
                dir, "declares a descriptor at binding 7");
  TempDir retyped;  // the interface's binding number with another type
  expectRefused(renderDeclared(retyped,
                               "#version 460\nlayout(set = 0, binding = 2) buffer B { vec4 v[]; } b;\n"
                               "layout(location = 0) out vec4 color;\n"
                               "void main() { color = b.v[0]; }\n"),
                retyped, "declares a descriptor at binding 2");
}

TEST(DeclaredFilterModuleCli, APushBlockLargerThanTheInterfacesIsExitTwo) {
  TempDir dir;
  expectRefused(renderDeclared(dir,
                               "#version 460\n#extension GL_GOOGLE_include_directive : require\n"
                               "struct Big { uint object_index, param0, param1, param2; vec4 more[4]; };\n"
                               "#define SCENE_PUSH_TYPE Big\n"
                               "#include \"texfilter/filter_v1.glsl\"\n"
                               "vec4 filterTexture(Footprint f) { return draw.more[3]; }\n"),
                dir, "80 bytes of push constants, more than the interface's 16");
}

// A 400 MB local array made lavapipe allocate a copy per pixel of a batch (std::bad_alloc, exit
// 134, under ulimit -v 6000000); 16 KiB of locals renders.
TEST(DeclaredFilterModuleCli, AHugeLocalArrayIsExitTwoAndASmallOneRenders) {
  TempDir dir;
  expectRefused(renderDeclared(dir, std::string(kFilterHead) + "vec4 filterTexture(Footprint f) {\n"
                                                               "  float a[100000000];\n"
                                                               "  a[int(f.coord.x * 1000.0)] = 1.0;\n"
                                                               "  return vec4(a[int(f.coord.y * 1000.0)]);\n}\n"),
                dir, "bytes of local and private variables, more than the 65536");
  TempDir small;
  CommandResult r = renderDeclared(small, std::string(kFilterHead) +
                                              "vec4 weights[1024];\n"
                                              "vec4 filterTexture(Footprint f) {\n"
                                              "  for (int i = 0; i < 1024; ++i) weights[i] = vec4(float(i) / 1024.0);\n"
                                              "  return weights[int(f.coord.x * 1023.0) & 1023];\n}\n");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace tf::test
