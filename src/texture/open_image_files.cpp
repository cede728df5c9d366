// The waiting decoders of open_image_files.h.
#include "texture/open_image_files.h"

#include "texture/image_decode.h"

namespace tf {

OpenImageFiles::OpenImageFiles() = default;
OpenImageFiles::~OpenImageFiles() = default;

ImageFileHeader OpenImageFiles::readHeader(const std::filesystem::path& path, uint32_t max_dimension,
                                           const std::string& field, std::optional<TexelFormat> format) {
  checkImageFileBeforeDecoding(path, path.string() + ": " + field + ": ");
  auto decoder = std::make_unique<StagedDecoder>(path, max_dimension, field, format);
  const ImageFileHeader header = decoder->header();
  if (waiting_.size() < kMaxWaiting) waiting_.push_back({path, max_dimension, field, format, std::move(decoder)});
  return header;
}

std::unique_ptr<StagedDecoder> OpenImageFiles::take(const std::filesystem::path& path, uint32_t max_dimension,
                                                    const std::string& field, std::optional<TexelFormat> format) {
  for (auto it = waiting_.begin(); it != waiting_.end(); ++it)
    if (it->path == path && it->max_dimension == max_dimension && it->field == field && it->format == format) {
      std::unique_ptr<StagedDecoder> decoder = std::move(it->decoder);
      waiting_.erase(it);
      return decoder;
    }
  return nullptr;
}

TexelImage OpenImageFiles::loadImage(const std::filesystem::path& path, uint32_t max_dimension,
                                     const std::string& field, std::optional<TexelFormat> format) {
  if (auto decoder = take(path, max_dimension, field, format))
    return std::move(decoder->decode(DecodeRequest::Image).levels.front());
  return loadImageFile(path, max_dimension, field, format);
}

std::vector<TexelImage> OpenImageFiles::loadLevels(const std::filesystem::path& path, uint32_t max_dimension,
                                                   const std::string& field, std::optional<TexelFormat> format) {
  if (auto decoder = take(path, max_dimension, field, format)) return decoder->decode(DecodeRequest::Levels).levels;
  return loadImageFileLevels(path, max_dimension, field, format);
}

}  // namespace tf
