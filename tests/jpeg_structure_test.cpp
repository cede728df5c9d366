// JPEG files reach OpenImageIO without their metadata segments (texture/jpeg_structure.h): the
// walk tiles the file with its segments, the copy keeps every pixel, a fuzzed Photoshop IPTC block
// that states more bytes than its segment holds decodes (OpenImageIO 2.4 read past the segment,
// which the AddressSanitizer build of this suite reports), and bytes that are not a marker where
// one belongs are refused.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <span>

#include "core/errors.h"
#include "test_util.h"
#include "texture/image_decode.h"
#include "texture/jpeg_structure.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

std::span<const uint8_t> jpegBytes(const std::string& data) {
  return {reinterpret_cast<const uint8_t*>(data.data()), data.size()};
}

std::vector<uint8_t> jpegCodes(const JpegStructure& structure) {
  std::vector<uint8_t> codes;
  for (const JpegSegment& s : structure.segments) codes.push_back(s.code);
  return codes;
}

bool jpegHasCode(const JpegStructure& structure, uint8_t code) {
  const std::vector<uint8_t> codes = jpegCodes(structure);
  return std::find(codes.begin(), codes.end(), code) != codes.end();
}

// What OpenImageIO reads from `path` itself, metadata and all: RGB, 8 bits.
std::vector<uint8_t> oiioRgb8(const fs::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<uint8_t> pixels(size_t(spec.width) * spec.height * 3);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data())) return {};
  return pixels;
}

// The RGB of decodeImageFile's RGBA texels.
std::vector<uint8_t> decoderRgb8(const fs::path& path) {
  const TexelImage image = decodeImageFile(path, 4096, "textures.t.path");
  std::vector<uint8_t> rgb;
  for (size_t i = 0; i < image.bytes.size(); ++i)
    if (i % 4 != 3) rgb.push_back(image.bytes[i]);
  return rgb;
}

class JpegStructureTest : public ::testing::Test {
 protected:
  // A 40x24 JPEG of hashed noise with an Exif block (APP1), an ICC profile (APP2), IPTC (APP13)
  // and a comment, written by OpenImageIO; its bytes.
  std::string jpegWithMetadata(const std::string& name) {
    const fs::path path = dir_ / name;
    OIIO::ImageSpec spec(40, 24, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("ImageDescription", "a comment OpenImageIO writes as COM and in IPTC");
    spec.attribute("Exif:ExposureTime", 0.01f);
    spec.attribute("IPTC:Caption", "caption");
    const std::vector<uint8_t> icc(200, 7);
    spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, int(icc.size())), icc.data());
    std::vector<uint8_t> pixels(size_t(40) * 24 * 3);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t((i * 2654435761u) >> 13);
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out || !out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
        !out->close())
      return {};
    return readFile(path);
  }
  TempDir dir_;
};

TEST_F(JpegStructureTest, TheSegmentsTileTheFileAndTheCopyKeepsEveryPixel) {
  const std::string data = jpegWithMetadata("meta.jpg");
  ASSERT_FALSE(data.empty());
  const JpegStructure structure = walkJpeg(jpegBytes(data));
  ASSERT_FALSE(structure.problem) << *structure.problem;
  // Start of image to end of image, each segment beginning where the one before ends.
  ASSERT_GE(structure.segments.size(), 4u);
  EXPECT_EQ(structure.segments.front().code, 0xD8);
  EXPECT_EQ(structure.segments.back().code, 0xD9);
  EXPECT_EQ(structure.segments.back().end, data.size());
  for (size_t i = 1; i < structure.segments.size(); ++i)
    EXPECT_EQ(structure.segments[i].begin, structure.segments[i - 1].end) << "segment " << i;
  for (uint8_t code : {0xE1, 0xE2, 0xED, 0xFE, 0xDA})
    EXPECT_TRUE(jpegHasCode(structure, code)) << "no segment 0xFF" << std::hex << int(code) << " in the test file";

  const std::vector<uint8_t> copy = jpegWithoutMetadata(jpegBytes(data), structure);
  const JpegStructure kept = walkJpeg(copy);
  ASSERT_FALSE(kept.problem) << *kept.problem;
  for (uint8_t code : jpegCodes(kept)) EXPECT_FALSE(isJpegMetadata(code)) << "0xFF" << std::hex << int(code) << " kept";
  EXPECT_EQ(kept.segments.size(), structure.segments.size() - 4);  // Exif, ICC, IPTC, comment
  EXPECT_TRUE(jpegHasCode(kept, 0xE0)) << "the JFIF segment was dropped";

  // The decoder reads the copy; its pixels are the ones OpenImageIO reads from the whole file.
  const std::vector<uint8_t> whole = oiioRgb8(dir_ / "meta.jpg");
  ASSERT_EQ(whole.size(), size_t(40) * 24 * 3);
  EXPECT_EQ(decoderRgb8(dir_ / "meta.jpg"), whole);
}

// tools/fuzz.sh found it: an 8x8 JPEG with an APP13 segment of 41 bytes whose IPTC block states
// 256 and a dataset of 240. The pixels are those of the same file without the segment.
TEST_F(JpegStructureTest, AnIptcBlockLargerThanItsSegmentIsNeverParsed) {
  const std::string data = fuzzedImage("oiio-jpeg-iptc-size-overflow");
  const JpegStructure structure = walkJpeg(jpegBytes(data));
  ASSERT_FALSE(structure.problem) << *structure.problem;
  ASSERT_TRUE(jpegHasCode(structure, 0xED));
  const fs::path crafted = dir_.write("iptc.jpg", data);
  const std::vector<uint8_t> copy = jpegWithoutMetadata(jpegBytes(data), structure);
  const fs::path plain = dir_.write("plain.jpg", std::string(copy.begin(), copy.end()));
  const std::vector<uint8_t> expected = oiioRgb8(plain);
  ASSERT_EQ(expected.size(), size_t(8) * 8 * 3);
  EXPECT_EQ(decoderRgb8(crafted), expected);
}

// libjpeg skips bytes between segments with a warning and goes on to parse what follows them.
TEST_F(JpegStructureTest, BytesWhereAMarkerBelongsAreRefusedNamingTheirOffset) {
  std::string data = jpegWithMetadata("ok.jpg");
  ASSERT_FALSE(data.empty());
  const JpegStructure structure = walkJpeg(jpegBytes(data));
  ASSERT_GE(structure.segments.size(), 3u);
  const size_t at = structure.segments[2].begin;
  data.insert(at, "junk");
  const JpegStructure junk = walkJpeg(jpegBytes(data));
  ASSERT_TRUE(junk.problem);
  EXPECT_EQ(*junk.problem,
            "not a valid JPEG file: byte " + std::to_string(at) + " is not a marker where one belongs (corrupt)");
  const fs::path path = dir_.write("junk.jpg", data);
  try {
    decodeImageFile(path, 4096, "textures.t.path");
    ADD_FAILURE() << "decoded a file with bytes where a marker belongs";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": textures.t.path: " + *junk.problem);
  }
}

}  // namespace
}  // namespace tf::test
