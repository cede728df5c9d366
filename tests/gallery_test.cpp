// The scene gallery (scenes/gallery/) and the contact sheet `texfilter render` writes for
// several scenes.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/errors.h"
#include "scene/filter_registry.h"
#include "scene/scene_parser.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> galleryScenes() {
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::directory_iterator(fs::path(TEXFILTER_SOURCE_DIR) / "scenes" / "gallery"))
    if (entry.path().extension() == ".json") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

TEST(Gallery, EverySceneParsesWithADescriptionAndItsTopicsModes) {
  auto scenes = galleryScenes();
  ASSERT_GE(scenes.size(), 15u);
  std::set<std::string> modes;
  for (const auto& file : scenes) {
    SCOPED_TRACE(file.string());
    SceneDesc scene;
    try {
      scene = loadSceneFile(file);
    } catch (const InputError& e) {
      FAIL() << e.what() << " (photographs missing? run tools/gallery_textures.sh)";
    }
    EXPECT_GE(scene.description.size(), 40u) << "each gallery scene explains what it shows";
    for (const auto& mode : scene.filters) modes.insert(mode.name);
  }
  // Between them the scenes use every family of filter the lecture covers.
  for (const char* mode :
       {"hw-nearest", "hw-bilinear", "hw-nearest-mip-nearest", "hw-linear-mip-nearest", "hw-trilinear", "hw-aniso-16",
        "nearest", "bilinear", "trilinear", "aniso-16", "line", "ewa", "sat"})
    EXPECT_TRUE(modes.count(mode)) << mode;
}

TEST(Gallery, SimulatedAndAcquiredTexturesAreUsed) {
  bool simulated = false, acquired = false;
  for (const auto& file : galleryScenes()) {
    SceneDesc scene = loadSceneFile(file);
    for (const auto& [name, texture] : scene.textures) {
      simulated |= texture.procedural.pattern == ProceduralPattern::ReactionDiffusion &&
                   texture.source == TextureSource::Procedural;
      acquired |= texture.source == TextureSource::File && texture.path.parent_path().filename() == "textures";
    }
  }
  EXPECT_TRUE(simulated);
  EXPECT_TRUE(acquired);
}

class ContactSheetTest : public ::testing::Test {
 protected:
  fs::path scene(const std::string& name, const std::string& filters) {
    return dir_.write(name + ".json", R"({"description": "A test scene called )" + name + R"(.",
      "textures": {"c": {"pattern": "checkerboard", "size": [32, 32]}},
      "objects": [{"shape": "quad", "texture": "c"}], "filters": [)" +
                                          filters + "]}");
  }
  TempDir dir_;
};

TEST_F(ContactSheetTest, SeveralScenesGetOneSheetOfLabelledThumbnails) {
  auto a = scene("first", R"("hw-nearest", "hw-bilinear", "nearest")");
  auto b = scene("second", R"("hw-trilinear")");
  auto r = runCli("render " + quoted(a) + " " + quoted(b) + " --size 96x64 -o " + quoted(dir_ / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  fs::path sheet = dir_ / "out" / "contact-sheet.png";
  EXPECT_NE(r.output.find(sheet.string()), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("no labels"), std::string::npos) << "a font was found: " << r.output;
  auto in = OIIO::ImageInput::open(sheet.string());
  ASSERT_TRUE(in);
  // Three columns of 96-pixel thumbnails with margins; two rows, each with title and label lines.
  EXPECT_GE(in->spec().width, 3 * 96);
  EXPECT_LT(in->spec().width, 3 * 96 + 100);
  EXPECT_GE(in->spec().height, 2 * 64 + 4 * 13);
  std::vector<uint8_t> pixels(size_t(in->spec().width) * in->spec().height * in->spec().nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::UINT8, pixels.data()));
  // Labels are light text on the dark background: bright pixels exist above the first thumbnail.
  int bright = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < in->spec().width; ++x)
      bright += pixels[(size_t(y) * in->spec().width + x) * in->spec().nchannels] > 150;
  EXPECT_GT(bright, 20) << "the first scene's title is drawn";
}

TEST_F(ContactSheetTest, OneSceneWritesNoSheetUnlessAsked) {
  auto a = scene("only", R"("hw-nearest")");
  auto r = runCli("render " + quoted(a) + " --size 32x32 -o " + quoted(dir_ / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "contact-sheet.png"));
  auto asked = runCli("render " + quoted(a) + " --size 32x32 -o " + quoted(dir_ / "out") + " --contact-sheet " +
                      quoted(dir_ / "sheets" / "one.png"));
  ASSERT_EQ(asked.exit_code, 0) << asked.output;
  EXPECT_TRUE(fs::exists(dir_ / "sheets" / "one.png"));
  auto none = runCli("render " + quoted(a) + " " + quoted(scene("two", R"("hw-nearest")")) +
                     " --size 32x32 --no-contact-sheet -o " + quoted(dir_ / "out2"));
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_FALSE(fs::exists(dir_ / "out2" / "contact-sheet.png"));
}

}  // namespace
}  // namespace tf::test
