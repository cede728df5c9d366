// Start-up without recompiling: ShaderLibrary takes the build's SPIR-V (build/spirv) for a shader
// whose source and includes are unchanged, identical to a run-time compile, and compiles the
// shaders an edit, a new file in the shader folder or a damaged SPIR-V file concerns; hot reload
// compiles; an edit in a copied --shader-dir shows in the rendered image.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "core/install_paths.h"
#include "test_util.h"
#include "vk/prebuilt_spirv.h"
#include "vk/shader_library.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> entryPoints(const fs::path& shader_dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(shader_dir)) {
    auto ext = entry.path().extension();
    if (ext == ".vert" || ext == ".frag" || ext == ".comp")
      names.push_back(entry.path().lexically_relative(shader_dir).generic_string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void appendTo(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::app) << text; }

void replaceIn(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = readFile(file);
  auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "the test edits '" << from << "' in " << file << "; update the test";
  text.replace(at, from.size(), to);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

class PrebuiltSpirvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy(defaultShaderDir(), dir_ / "shaders", fs::copy_options::recursive);
    fs::copy(dataPaths().spirv, dir_ / "spirv", fs::copy_options::recursive);
  }
  fs::path shaders() const { return dir_ / "shaders"; }
  fs::path spirv() const { return dir_ / "spirv"; }
  TempDir dir_;
};

// Nothing changed: every entry point comes from the build, with the SPIR-V and the dependency
// list a run-time compile gives (so hot reload watches the same files).
TEST(PrebuiltSpirv, UnchangedShadersLoadTheBuildsSpirvIdenticalToACompile) {
  ShaderLibrary library(defaultShaderDir());
  auto names = entryPoints(defaultShaderDir());
  ASSERT_GT(names.size(), 20u);
  for (const auto& name : names) {
    const CompiledShader& loaded = library.get(name);
    CompiledShader compiled = library.compiler().compile(name);
    EXPECT_EQ(loaded.spirv, compiled.spirv) << name;
    EXPECT_EQ(loaded.dependencies, compiled.dependencies) << name;
  }
  EXPECT_EQ(library.prebuiltLoads(), int(names.size()));
  EXPECT_EQ(library.compiles(), 0);
}

// An edited include compiles exactly the shaders that include it, with the edit in their SPIR-V.
TEST_F(PrebuiltSpirvTest, AnEditedIncludeCompilesOnlyItsDependants) {
  ShaderLibrary original(shaders(), spirv());
  const auto before = original.get("filters/nearest.frag").spirv;
  replaceIn(shaders() / "include/fragment_common.glsl", "if (!LAMBERT) return albedo;",
            "if (!LAMBERT) return vec4(1.0, 0.0, 0.0, 1.0);");
  ShaderLibrary library(shaders(), spirv());
  const auto& edited = library.get("filters/nearest.frag");
  EXPECT_EQ(library.compiles(), 1);
  EXPECT_NE(edited.spirv, before);
  EXPECT_EQ(edited.spirv, library.compiler().compile("filters/nearest.frag").spirv);
  library.get("texture/copy_floor.comp");  // includes nothing of fragment_common.glsl
  EXPECT_EQ(library.prebuiltLoads(), 1);
  EXPECT_EQ(library.compiles(), 1);
}

// An edited entry point, even one whose size stays the same, compiles.
TEST_F(PrebuiltSpirvTest, AnEditedShaderOfTheSameSizeCompiles) {
  replaceIn(shaders() / "filters/nearest.frag", "nearestTexel(textureCoord(), 0)", "nearestTexel(textureCoord(), 1)");
  ShaderLibrary library(shaders(), spirv());
  library.get("filters/nearest.frag");
  EXPECT_EQ(library.compiles(), 1);
  EXPECT_EQ(library.prebuiltLoads(), 0);
}

// A new file could take the place of an include (a local "footprint.glsl" next to the shader is
// found before include/footprint.glsl): any change in the folder's files compiles everything.
TEST_F(PrebuiltSpirvTest, ANewFileInTheShaderFolderCompilesEverything) {
  std::string footprint = readFile(shaders() / "include/footprint.glsl");
  std::ofstream(shaders() / "filters/footprint.glsl", std::ios::binary) << footprint;
  ShaderLibrary library(shaders(), spirv());
  library.get("filters/nearest.frag");
  library.get("texture/copy_floor.comp");
  EXPECT_EQ(library.compiles(), 2);
  EXPECT_EQ(library.prebuiltLoads(), 0);
  EXPECT_EQ(library.get("filters/nearest.frag").dependencies[1],
            fs::weakly_canonical(shaders() / "filters/footprint.glsl"));
}

// A truncated or missing SPIR-V file, or a missing manifest, compiles; the rest still loads.
TEST_F(PrebuiltSpirvTest, DamagedOrMissingBuildFilesCompile) {
  fs::resize_file(spirv() / "filters/nearest.frag.spv", 10);
  fs::remove(spirv() / "filters/bilinear.frag.deps");
  fs::remove(spirv() / "filters/trilinear.frag.spv");
  ShaderLibrary library(shaders(), spirv());
  for (const char* name : {"filters/nearest.frag", "filters/bilinear.frag", "filters/trilinear.frag"})
    EXPECT_FALSE(library.get(name).spirv.empty()) << name;
  library.get("filters/hardware.frag");
  EXPECT_EQ(library.compiles(), 3);
  EXPECT_EQ(library.prebuiltLoads(), 1);
  ShaderLibrary none(shaders(), std::nullopt);
  none.get("filters/hardware.frag");
  EXPECT_EQ(none.compiles(), 1);
}

// A build file that is not a regular file (a FIFO: opening one for reading waits for a writer,
// for ever) is not read: the shader compiles from its source.
TEST_F(PrebuiltSpirvTest, ABuildFileThatIsAFifoCompilesWithoutWaiting) {
  fs::remove(spirv() / "filters/nearest.frag.spv");
  ASSERT_EQ(::mkfifo((spirv() / "filters/nearest.frag.spv").c_str(), 0600), 0);
  ShaderLibrary library(shaders(), spirv());
  EXPECT_FALSE(library.get("filters/nearest.frag").spirv.empty());
  EXPECT_EQ(library.compiles(), 1);
}

// A scene's shader is named by its absolute path; prebuilt SPIR-V "for" it would be a .spv and a
// .deps beside it, which whoever can write that folder could plant (here: another shader's
// SPIR-V, with a manifest that matches the scene's shader byte for byte). It always compiles
// from its source, by absolute name and by a name that leaves the shader folder.
TEST_F(PrebuiltSpirvTest, SpirvPlantedBesideAScenesShaderIsNeverLoaded) {
  const fs::path user = dir_.write("scene/mine.frag",
                                   "#version 460\nlayout(location = 0) out vec4 color;\n"
                                   "void main() { color = vec4(1, 0, 0, 1); }\n");
  const fs::path other = dir_.write("scene/other.frag",
                                    "#version 460\nlayout(location = 0) out vec4 color;\n"
                                    "void main() { color = vec4(0, 1, 0, 1); }\n");
  ShaderLibrary library(shaders(), spirv());
  CompiledShader planted{library.compiler().compile(other).spirv, {fs::weakly_canonical(user)}};
  const std::vector<uint32_t> own = library.compiler().compile(user).spirv;
  ASSERT_NE(planted.spirv, own);
  const std::string by_path = fs::weakly_canonical(user).string();
  const std::string leaving = "../scene/mine.frag";
  for (const std::string& name : {by_path, leaving}) {
    writePrebuilt(shaders(), spirv(), name, planted);
    ASSERT_TRUE(fs::exists(spirv() / (name + ".spv"))) << name;
  }
  ASSERT_TRUE(fs::exists(user.string() + ".spv"));  // the absolute name's files are beside it
  for (const std::string& name : {by_path, leaving}) {
    EXPECT_EQ(library.get(name).spirv, own) << name;
  }
  EXPECT_EQ(library.prebuiltLoads(), 0);
  EXPECT_EQ(library.compiles(), 2);
  // The shipped shaders still load.
  library.get("filters/nearest.frag");
  EXPECT_EQ(library.prebuiltLoads(), 1);
}

// Hot reload compiles, even when the file it was told about is unchanged.
TEST_F(PrebuiltSpirvTest, AfterAHotReloadEveryShaderIsCompiled) {
  ShaderLibrary library(shaders(), spirv());
  library.get("filters/nearest.frag");
  EXPECT_EQ(library.prebuiltLoads(), 1);
  EXPECT_EQ(library.invalidate(shaders() / "filters/nearest.frag"), std::vector<std::string>{"filters/nearest.frag"});
  library.get("filters/nearest.frag");
  library.get("filters/bilinear.frag");
  EXPECT_EQ(library.compiles(), 2);
  EXPECT_TRUE(library.recompile({"filters/hardware.frag"}).ok);
  EXPECT_EQ(library.compiles(), 3);
  EXPECT_EQ(library.prebuiltLoads(), 1);
}

std::vector<uint8_t> centrePixel(const fs::path& png) {
  auto in = OIIO::ImageInput::open(png.string());
  if (!in) return {};
  const auto& spec = in->spec();
  std::vector<uint8_t> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data())) return {};
  size_t at = (size_t(spec.height / 2) * spec.width + spec.width / 2) * spec.nchannels;
  return {pixels.begin() + at, pixels.begin() + at + 3};
}

// End to end: `render --verbose` says every shader came from the build; after an edit in a copied
// --shader-dir, the edited include's dependants compile, the others do not, and the image shows it.
TEST_F(PrebuiltSpirvTest, AnEditInACopiedShaderDirShowsInTheImage) {
  auto scene = dir_.write("scene.json", R"({"image": {"width": 32, "height": 24},
    "camera": {"position": [0, 0, 1.5], "target": [0, 0, 0]},
    "textures": {"t": {"pattern": "checkerboard", "size": [16, 16], "cells": 2, "color_a": [0.5, 0.5, 0.5],
                       "color_b": [0.5, 0.5, 0.5]}},
    "objects": [{"shape": "quad", "texture": "t"}], "filters": ["nearest", "hw-nearest"]})");
  auto render = [&](const std::string& out) {
    return runCli("--verbose --shader-dir '" + shaders().string() + "' render '" + scene.string() + "' -o '" +
                  (dir_ / out).string() + "'");
  };
  auto plain = render("plain");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_NE(plain.output.find("shader filters/nearest.frag: prebuilt SPIR-V"), std::string::npos) << plain.output;
  EXPECT_EQ(plain.output.find(": compiled ("), std::string::npos) << plain.output;
  auto grey = centrePixel(dir_ / "plain/scene-nearest.png");
  ASSERT_EQ(grey.size(), 3u);
  EXPECT_TRUE(grey[0] > 0 && grey[0] == grey[1] && grey[1] == grey[2]) << int(grey[0]) << " " << int(grey[1]);

  replaceIn(shaders() / "include/fragment_common.glsl", "if (!LAMBERT) return albedo;",
            "if (!LAMBERT) return vec4(1.0, 0.0, 0.0, 1.0);");
  auto edited = render("edited");
  ASSERT_EQ(edited.exit_code, 0) << edited.output;
  EXPECT_NE(edited.output.find("shader filters/nearest.frag: compiled (include/fragment_common.glsl differs"),
            std::string::npos)
      << edited.output;
  EXPECT_NE(edited.output.find("shader texture/procedural.comp: prebuilt SPIR-V"), std::string::npos) << edited.output;
  for (const char* mode : {"nearest", "hw-nearest"})
    EXPECT_EQ(centrePixel(dir_ / ("edited/scene-" + std::string(mode) + ".png")), (std::vector<uint8_t>{255, 0, 0}))
        << mode;
}

}  // namespace
}  // namespace tf::test
