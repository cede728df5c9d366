// Every input the fuzzers (fuzz/, tools/fuzz.sh) ever found a problem with, kept under
// tests/data/fuzz/<target>/ and replayed here in the normal suite: each must load or fail with a
// one-line InputError, nothing else.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "core/errors.h"
#include "scene/scene_parser.h"
#include "test_util.h"
#include "texture/image_file.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> files;
  fs::path dir = fs::path(TEXFILTER_TEST_DATA) / "fuzz" / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void expectOneLine(const InputError& e) {
  std::string message = e.what();
  EXPECT_FALSE(message.empty());
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(FuzzRegression, SceneInputsParseOrFailWithOneLine) {
  for (const auto& file : inputs("scene")) {
    SCOPED_TRACE(file.string());
    try {
      parseSceneText(bytes(file), "/nonexistent-texfilter-fuzz/scene.json");
    } catch (const InputError& e) {
      expectOneLine(e);
    }
  }
}

TEST(FuzzRegression, ImageInputsLoadOrFailWithOneLine) {
  // As in fuzz/image_file_fuzzer.cpp: the first byte picks the extension, the rest is the file.
  const char* const extensions[] = {".png", ".exr", ".tif", ".jpg", ".hdr", ".tga", ".bmp", ".dds", ".psd", ".pnm"};
  auto files = inputs("image");
  EXPECT_FALSE(files.empty());
  TempDir dir;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    std::string data = bytes(file);
    if (data.empty()) continue;
    fs::path image = dir.write(std::string("input") + extensions[uint8_t(data[0]) % 10], data.substr(1));
    try {
      auto levels = loadImageFileLevels(image, 4096, "textures.fuzz.path");
      EXPECT_FALSE(levels.empty());
    } catch (const InputError& e) {
      expectOneLine(e);
    }
  }
}

}  // namespace
}  // namespace tf::test
