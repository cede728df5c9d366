// Reads an image file (PNG, JPEG, OpenEXR, TIFF or Radiance HDR, image_formats.h; through
// OpenImageIO) into RGBA texels of the closest device format: 8-bit, 16-bit, half or float. The
// decoding runs in the texture decoder program, a child process with memory and time limits
// (decoder_process.h): a decoder that crashes, hangs or allocates without end is an InputError.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tf {

struct TexelImage {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t depth = 1;
  TexelFormat format = TexelFormat::Rgba8;
  std::vector<uint8_t> bytes;  // tightly packed RGBA rows
};

// Throws InputError "<path>: <field>: ..." when the file is missing, not of an accepted format,
// corrupt, truncated, larger than max_dimension on an axis (checked from the header, before any
// pixel is read), or its decoder crashed or ran past its limits.
// `format` (when given) converts the pixels to that format instead of the file's own.
TexelImage loadImageFile(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                         std::optional<TexelFormat> format = std::nullopt);

// What an image file's header states, read without decoding a pixel (texture sizes are checked
// against the device before a file of gigabytes is decoded). Throws InputError as loadImageFile.
struct ImageFileHeader {
  uint32_t width = 0;
  uint32_t height = 0;
  TexelFormat format = TexelFormat::Rgba8;  // the device format the pixels would be loaded as
};
ImageFileHeader readImageFileHeader(const std::filesystem::path& path, const std::string& field,
                                    std::optional<TexelFormat> format = std::nullopt);

// Texels with a NaN or Inf channel (RGBA16F and RGBA32F images; integer formats have none).
uint64_t countNonFiniteTexels(const TexelImage& image);
// Sets every NaN or Inf channel to 0 (a texture's `sanitize: true`); returns the texels changed.
uint64_t replaceNonFiniteTexels(TexelImage& image);

// Every MIP level the file stores (a multi-level TIFF/EXR as maketx writes), level 0
// first; a plain image gives one level. Every level gets level 0's format. Throws InputError
// naming the file when the levels do not form a chain: level k must be max(1, floor(w/2^k)) x
// max(1, floor(h/2^k)), and there may be no more levels than a full chain down to 1x1 (fewer
// are allowed: the rest are built on the device).
std::vector<TexelImage> loadImageFileLevels(const std::filesystem::path& path, uint32_t max_dimension,
                                            const std::string& field, std::optional<TexelFormat> format = std::nullopt);

}  // namespace tf
