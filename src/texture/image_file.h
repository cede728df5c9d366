// Reads an image file (PNG, JPEG, EXR, TIFF, HDR, ... through OpenImageIO) into RGBA texels of
// the closest device format: 8-bit, 16-bit, half or float.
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

// Throws InputError "<path>: <field>: ..." when the file is missing, corrupt, truncated, or
// larger than max_dimension on an axis (checked from the header, before any pixel is read).
// `format` (when given) converts the pixels to that format instead of the file's own.
TexelImage loadImageFile(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                         std::optional<TexelFormat> format = std::nullopt);

}  // namespace tf
