// OpenImageIO-based image decoding in this process, expanded to RGBA (the texture decoder
// program runs it; texfilter itself goes through image_file.h's child process).
#include "texture/image_decode.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "core/errors.h"
#include "core/regular_file.h"
#include "texture/header_size_guard.h"
#include "texture/image_formats.h"
#include "texture/jpeg_structure.h"
#include "texture/texel_format.h"

namespace tf {

namespace {

TexelFormat formatFor(OIIO::TypeDesc type) {
  switch (type.basetype) {
    case OIIO::TypeDesc::UINT8:
    case OIIO::TypeDesc::INT8: return TexelFormat::Rgba8;
    case OIIO::TypeDesc::UINT16:
    case OIIO::TypeDesc::INT16: return TexelFormat::Rgba16;
    case OIIO::TypeDesc::HALF: return TexelFormat::Rgba16F;
    default: return TexelFormat::Rgba32F;
  }
}

// The bit pattern of "1.0" (opaque alpha) in each format.
void writeOne(uint8_t* dst, TexelFormat format) {
  switch (format) {
    case TexelFormat::Rgba8: *dst = 255; break;
    case TexelFormat::Rgba16: {
      uint16_t v = 65535;
      std::memcpy(dst, &v, 2);
      break;
    }
    case TexelFormat::Rgba16F: {
      uint16_t v = 0x3c00;
      std::memcpy(dst, &v, 2);
      break;
    }
    case TexelFormat::Rgba32F: {
      float v = 1.0f;
      std::memcpy(dst, &v, 4);
      break;
    }
  }
}

// A decoder's message as one line of at most kMaxDecoderMessageBytes (a crafted PSD made
// OpenImageIO's 738 KB long); the rest of the error names the file and field.
constexpr size_t kMaxDecoderMessageBytes = 300;

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (s.size() > kMaxDecoderMessageBytes) s = printableText(s, kMaxDecoderMessageBytes);
  return s.empty() ? "unknown error" : s;
}

// An open image: the reader, and for JPEG the metadata-free copy it reads from memory
// (jpeg_structure.h). The reader is declared last, so it is destroyed before what it reads.
struct OpenImage {
  std::vector<uint8_t> bytes;
  std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;
  std::unique_ptr<OIIO::ImageInput> input;
  OIIO::ImageInput* operator->() const { return input.get(); }
  OIIO::ImageInput& operator*() const { return *input; }
};

// The checks of checkImageFileBeforeDecoding that come before the header guard's: a non-empty
// regular file of an accepted format (recognised by its first bytes).
ImageFileFormat checkFileAndFormat(const std::filesystem::path& path, const std::string& where) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(where + "not a readable file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(where + "the file is empty");
  return acceptedImageFormat(path, where);
}

// Opens `path` after checking it is a non-empty file of an accepted format whose header passes the
// guard (checkImageFileBeforeDecoding); throws InputError with `where`. A JPEG is read and its
// markers walked once, here: the guard's check of a JPEG is that walk (header_size_guard.h).
OpenImage openImage(const std::filesystem::path& path, const std::string& where) {
  const ImageFileFormat format = checkFileAndFormat(path, where);
  if (format != ImageFileFormat::Jpeg)
    if (auto problem = headerSizeProblem(path)) throw InputError(where + *problem);
  // OpenImageIO's own bound on an image's decoded size, a second line behind the device limits.
  static const bool limited = OIIO::attribute("limits:imagesize_MB", int(kOiioImageSizeLimitMB));
  (void)limited;
  OpenImage image;
  OIIO::ImageSpec config;
  if (format == ImageFileFormat::Jpeg) {
    std::vector<uint8_t> file;
    if (!readFileBytes(path, file)) throw InputError(where + "cannot read image: the file cannot be read");
    const JpegStructure structure = walkJpeg(file);
    if (structure.problem) throw InputError(where + *structure.problem);
    image.bytes = jpegWithoutMetadata(file, structure);
    image.memory = std::make_unique<OIIO::Filesystem::IOMemReader>(image.bytes.data(), image.bytes.size());
    OIIO::Filesystem::IOProxy* proxy = image.memory.get();
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  }
  try {
    // The reader of the file's format only: OpenImageIO would try every other reader on a file
    // its named reader refuses.
    image.input = OIIO::ImageInput::create(oiioReaderName(format));
    OIIO::ImageSpec spec;
    if (image.input && !image.input->open(path.string(), spec, config)) {
      const std::string message = image.input->geterror();
      throw InputError(where + "cannot read image: " + oneLine(message));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // A decoder that throws instead of reporting an error (OpenImageIO's GIF reader did, before
    // GIF was refused): one line naming the file, not an "internal error".
    throw InputError(where + "cannot read image: the decoder failed (" + oneLine(e.what()) + ")");
  }
  if (!image.input) throw InputError(where + "cannot read image: " + oneLine(OIIO::geterror()));
  return image;
}

// Reads the current subimage and MIP level of `input` (seek_subimage chose it), expanded to RGBA.
TexelImage readCurrentLevel(OIIO::ImageInput& input, uint32_t max_dimension, const std::string& where,
                            std::optional<TexelFormat> format) {
  const OIIO::ImageSpec& spec = input.spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw InputError(where + "the image header has no pixels");
  if (spec.depth > 1)
    throw InputError(where + "volume images are not supported (depth " + std::to_string(spec.depth) + ")");
  if (static_cast<uint64_t>(spec.width) > max_dimension || static_cast<uint64_t>(spec.height) > max_dimension)
    throw InputError(where + "image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                     ", larger than the device limit of " + std::to_string(max_dimension) + " per axis");

  TexelImage image;
  image.width = static_cast<uint32_t>(spec.width);
  image.height = static_cast<uint32_t>(spec.height);
  image.format = format ? *format : formatFor(spec.format);
  OIIO::TypeDesc type = channelType(image.format);
  const int channels = spec.nchannels;
  const int used = std::min(channels, 4);
  const size_t channel_bytes = type.size();
  const size_t pixels = size_t(image.width) * image.height;
  // Not zero-filled: the pages are touched only as they are decoded, so a header that promises
  // more pixels than the file holds (a 69-byte HDR file stating 16000x16000) fails at the first
  // missing scanline instead of filling 3 GB first.
  auto raw = std::make_unique_for_overwrite<uint8_t[]>(pixels * used * channel_bytes);
  if (!input.read_image(input.current_subimage(), input.current_miplevel(), 0, used, type, raw.get()))
    throw InputError(where + "cannot decode image (corrupt or truncated): " + oneLine(input.geterror()));

  // Expand to RGBA: grey -> (g,g,g,1), grey+alpha -> (g,g,g,a), RGB -> (r,g,b,1).
  image.bytes.resize(pixels * 4 * channel_bytes);
  for (size_t p = 0; p < pixels; ++p) {
    const uint8_t* src = raw.get() + p * used * channel_bytes;
    uint8_t* dst = image.bytes.data() + p * 4 * channel_bytes;
    auto channel = [&](int c) { return src + c * channel_bytes; };
    const uint8_t* rgb[3] = {channel(0), used >= 3 ? channel(1) : channel(0), used >= 3 ? channel(2) : channel(0)};
    for (int c = 0; c < 3; ++c) std::memcpy(dst + c * channel_bytes, rgb[c], channel_bytes);
    if (used == 4 || used == 2)
      std::memcpy(dst + 3 * channel_bytes, channel(used - 1), channel_bytes);
    else
      writeOne(dst + 3 * channel_bytes, image.format);
  }
  return image;
}

}  // namespace

ImageFileFormat checkImageFileBeforeDecoding(const std::filesystem::path& path, const std::string& where) {
  const ImageFileFormat format = checkFileAndFormat(path, where);
  if (auto problem = headerSizeProblem(path)) throw InputError(where + *problem);
  return format;
}

TexelImage decodeImageFile(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                           std::optional<TexelFormat> format) {
  std::string where = path.string() + ": " + field + ": ";
  auto input = openImage(path, where);
  TexelImage image = readCurrentLevel(*input, max_dimension, where, format);
  input->close();
  return image;
}

ImageFileHeader decodeImageFileHeader(const std::filesystem::path& path, const std::string& field,
                                      std::optional<TexelFormat> format) {
  std::string where = path.string() + ": " + field + ": ";
  auto input = openImage(path, where);
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw InputError(where + "the image header has no pixels");
  ImageFileHeader header;
  header.width = uint32_t(spec.width);
  header.height = uint32_t(spec.height);
  header.format = format ? *format : formatFor(spec.format);
  input->close();
  return header;
}

std::vector<TexelImage> decodeImageFileLevels(const std::filesystem::path& path, uint32_t max_dimension,
                                              const std::string& field, std::optional<TexelFormat> format) {
  std::string where = path.string() + ": " + field + ": ";
  auto input = openImage(path, where);
  std::vector<TexelImage> levels;
  levels.push_back(readCurrentLevel(*input, max_dimension, where, format));
  // Every level takes level 0's format, so the levels fit one image.
  const TexelFormat chain_format = levels.front().format;
  const uint32_t width = levels.front().width, height = levels.front().height;
  uint32_t full = 1;
  for (uint32_t largest = std::max(width, height); largest > 1; largest >>= 1) ++full;
  for (int miplevel = 1; input->seek_subimage(0, miplevel); ++miplevel) {
    const uint32_t expect_w = std::max(1u, width >> std::min(miplevel, 31));
    const uint32_t expect_h = std::max(1u, height >> std::min(miplevel, 31));
    const OIIO::ImageSpec& spec = input->spec();
    if (uint32_t(miplevel) >= full)
      throw InputError(where + "the file has more MIP levels than the " + std::to_string(full) +
                       " of a full chain for " + std::to_string(width) + "x" + std::to_string(height));
    if (spec.width != int(expect_w) || spec.height != int(expect_h) || spec.depth > 1)
      throw InputError(where + "MIP level " + std::to_string(miplevel) + " is " + std::to_string(spec.width) + "x" +
                       std::to_string(spec.height) + ", but a chain from " + std::to_string(width) + "x" +
                       std::to_string(height) + " needs " + std::to_string(expect_w) + "x" + std::to_string(expect_h) +
                       " (each level max(1, floor(size/2)) of the one above)");
    levels.push_back(
        readCurrentLevel(*input, max_dimension, where + "MIP level " + std::to_string(miplevel) + ": ", chain_format));
  }
  input->close();
  return levels;
}

}  // namespace tf
