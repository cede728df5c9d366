// Image files whose decoder has read the header and waits: a scene's header checks
// (render/device_fit.h) open them, its texture builds (texture/gpu_texture.h) decode them, so each
// file texture starts the decoder program once (a start loads OpenImageIO, about 0.45 s), while
// the header is still checked against the device and the scene's budget before a pixel is
// decoded. Destroying the set stops the decoders nobody asked to go on.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "texture/decoder_process.h"
#include "texture/image_file.h"

namespace tf {

class OpenImageFiles {
 public:
  // At most this many decoders wait at once; the header of a file past them is read by a decoder
  // that stops after it, and its decode starts another.
  static constexpr size_t kMaxWaiting = 16;

  OpenImageFiles();
  ~OpenImageFiles();
  OpenImageFiles(const OpenImageFiles&) = delete;
  OpenImageFiles& operator=(const OpenImageFiles&) = delete;

  // As readImageFileHeader (image_file.h), the decoder started for a decode up to `max_dimension`
  // per axis and kept waiting for loadImage/loadLevels with the same arguments.
  ImageFileHeader readHeader(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                             std::optional<TexelFormat> format);
  // As loadImageFile and loadImageFileLevels, through the waiting decoder of these arguments when
  // there is one (it is used once), else through a new one.
  TexelImage loadImage(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                       std::optional<TexelFormat> format);
  std::vector<TexelImage> loadLevels(const std::filesystem::path& path, uint32_t max_dimension,
                                     const std::string& field, std::optional<TexelFormat> format);

  size_t waiting() const { return waiting_.size(); }

 private:
  struct Waiting {
    std::filesystem::path path;
    uint32_t max_dimension;
    std::string field;
    std::optional<TexelFormat> format;
    std::unique_ptr<StagedDecoder> decoder;
  };
  std::unique_ptr<StagedDecoder> take(const std::filesystem::path& path, uint32_t max_dimension,
                                      const std::string& field, std::optional<TexelFormat> format);
  std::vector<Waiting> waiting_;
};

}  // namespace tf
