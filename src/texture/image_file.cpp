// Image loading through the texture decoder program, and the NaN/Inf checks of decoded texels.
#include "texture/image_file.h"

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "texture/decoder_process.h"
#include "texture/image_decode.h"

namespace tf {

namespace {

// Visits every channel of a float image; `fix` may rewrite it. Returns texels with a non-finite channel.
template <typename Fix>
uint64_t forNonFinite(TexelImage& image, Fix fix) {
  if (image.format != TexelFormat::Rgba16F && image.format != TexelFormat::Rgba32F) return 0;
  const size_t channel = image.format == TexelFormat::Rgba16F ? 2 : 4;
  uint64_t texels = 0;
  for (size_t t = 0; t + 4 * channel <= image.bytes.size(); t += 4 * channel) {
    bool bad = false;
    for (size_t c = 0; c < 4; ++c) {
      uint8_t* p = image.bytes.data() + t + c * channel;
      bool finite;
      if (channel == 2) {
        uint16_t h;
        std::memcpy(&h, p, 2);
        finite = (h & 0x7c00u) != 0x7c00u;
      } else {
        float f;
        std::memcpy(&f, p, 4);
        finite = std::isfinite(f);
      }
      if (!finite) {
        bad = true;
        fix(p, channel);
      }
    }
    texels += bad;
  }
  return texels;
}

std::string whereOf(const std::filesystem::path& path, const std::string& field) {
  return path.string() + ": " + field + ": ";
}

}  // namespace

uint64_t countNonFiniteTexels(const TexelImage& image) {
  return forNonFinite(const_cast<TexelImage&>(image), [](uint8_t*, size_t) {});
}

uint64_t replaceNonFiniteTexels(TexelImage& image) {
  return forNonFinite(image, [](uint8_t* p, size_t bytes) { std::memset(p, 0, bytes); });
}

// The checks that need no decoder run here first (not a file, empty, a format not accepted, sizes
// past the end of the file), so those files never reach a decoder at all.
TexelImage loadImageFile(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                         std::optional<TexelFormat> format) {
  checkImageFileBeforeDecoding(path, whereOf(path, field));
  return std::move(runTextureDecoder(DecodeRequest::Image, path, max_dimension, field, format).levels.front());
}

ImageFileHeader readImageFileHeader(const std::filesystem::path& path, const std::string& field,
                                    std::optional<TexelFormat> format) {
  checkImageFileBeforeDecoding(path, whereOf(path, field));
  return runTextureDecoder(DecodeRequest::Header, path, UINT32_MAX >> 2, field, format).header;
}

std::vector<TexelImage> loadImageFileLevels(const std::filesystem::path& path, uint32_t max_dimension,
                                            const std::string& field, std::optional<TexelFormat> format) {
  checkImageFileBeforeDecoding(path, whereOf(path, field));
  return runTextureDecoder(DecodeRequest::Levels, path, max_dimension, field, format).levels;
}

}  // namespace tf
