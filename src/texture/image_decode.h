// Decoding an image file with OpenImageIO in the calling process. texfilter does not call this
// itself: image_file.h runs it in the texture decoder program (src/decoder/), a child process
// with memory and time limits, so that a decoder that crashes, loops or allocates without end
// costs a one-line error. The fuzzer and the decoder program call it directly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "texture/image_file.h"
#include "texture/image_formats.h"

namespace tf {

// OpenImageIO's "limits:imagesize_MB": the largest texture, 16384^2 RGBA float, is 4096 MB.
inline constexpr uint32_t kOiioImageSizeLimitMB = 4096;

// What is checked before any decoder runs: a regular, non-empty file of an accepted format
// (image_formats.h) whose structure's sizes fit the file (header_size_guard.h). Returns the
// format; throws InputError `where` + what is wrong.
ImageFileFormat checkImageFileBeforeDecoding(const std::filesystem::path& path, const std::string& where);

// As loadImageFile, readImageFileHeader and loadImageFileLevels (image_file.h), in this process.
TexelImage decodeImageFile(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                           std::optional<TexelFormat> format = std::nullopt);
ImageFileHeader decodeImageFileHeader(const std::filesystem::path& path, const std::string& field,
                                      std::optional<TexelFormat> format = std::nullopt);
std::vector<TexelImage> decodeImageFileLevels(const std::filesystem::path& path, uint32_t max_dimension,
                                              const std::string& field,
                                              std::optional<TexelFormat> format = std::nullopt);

}  // namespace tf
