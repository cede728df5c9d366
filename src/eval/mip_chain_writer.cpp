// Multi-level TIFF/EXR output through OpenImageIO's ImageOutput::AppendMIPLevel.
#include "eval/mip_chain_writer.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstring>

#include "core/color.h"
#include "core/errors.h"
#include "eval/output_file.h"
#include "texture/texel_format.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Linear float RGBA of an 8- or 16-bit level, for EXR.
std::vector<float> linearFloats(const TexelImage& level, ColorSpace color_space) {
  const size_t count = size_t(level.width) * level.height * level.depth * 4;
  std::vector<float> out(count);
  const bool srgb = level.format == TexelFormat::Rgba8 && color_space == ColorSpace::Srgb;
  for (size_t i = 0; i < count; ++i) {
    double v;
    if (level.format == TexelFormat::Rgba8) {
      v = level.bytes[i] / 255.0;
      if (srgb && i % 4 != 3) v = srgbToLinear(v);
    } else {
      uint16_t u;
      std::memcpy(&u, &level.bytes[i * 2], 2);
      v = u / 65535.0;
    }
    out[i] = float(v);
  }
  return out;
}

}  // namespace

bool isMipChainFileType(const fs::path& path) {
  std::string ext = lowerExtension(path);
  return ext == ".tif" || ext == ".tiff" || ext == ".exr";
}

void writeMipChainFile(const fs::path& path, const std::vector<TexelImage>& levels, ColorSpace color_space,
                       bool uncompressed) {
  if (!isMipChainFileType(path))
    throw InputError(path.string() + ": -o: a mip chain is written as .tif or .exr, not '" + path.extension().string() +
                     "'");
  if (levels.empty()) throw InputError(path.string() + ": no levels to write");
  const bool exr = lowerExtension(path) == ".exr";
  const TexelFormat format = levels.front().format;
  const bool float_data = format == TexelFormat::Rgba16F || format == TexelFormat::Rgba32F;
  // EXR: linear values; 8/16-bit unorm become float (half cannot hold 16 bits).
  const OIIO::TypeDesc file_type = !exr || format == TexelFormat::Rgba16F ? channelType(format) : OIIO::TypeDesc::FLOAT;

  ImageEncoder encoder(path);
  // OpenEXR has MIP levels proper. OIIO's TIFF writer appends them as subimages; its reader (and
  // maketx's) reads a "Plain Texture" TIFF's subimages of halving size back as MIP levels.
  OIIO::ImageOutput::OpenMode append = OIIO::ImageOutput::AppendMIPLevel;
  if (!encoder.supports("mipmap")) {
    if (!encoder.supports("appendsubimage")) encoder.fail("this file type cannot hold MIP levels");
    append = OIIO::ImageOutput::AppendSubimage;
  }
  for (size_t l = 0; l < levels.size(); ++l) {
    const TexelImage& level = levels[l];
    OIIO::ImageSpec spec(int(level.width), int(level.height), 4, file_type);
    spec.tile_width = 64;  // tiled, every level alike, as maketx writes textures
    spec.tile_height = 64;
    spec.attribute("oiio:ColorSpace", exr || float_data || color_space == ColorSpace::Linear ? "Linear" : "sRGB");
    spec.attribute("textureformat", "Plain Texture");
    if (exr) spec.attribute("openexr:roundingmode", 0);  // ROUND_DOWN: level sizes floor(size/2), as in Vulkan
    if (uncompressed) spec.attribute("compression", "none");
    encoder.open(spec, l == 0 ? OIIO::ImageOutput::Create : append);
    bool ok;
    if (exr && !float_data) {
      std::vector<float> values = linearFloats(level, color_space);
      ok = encoder.output().write_image(OIIO::TypeDesc::FLOAT, values.data());
    } else {
      ok = encoder.output().write_image(channelType(format), level.bytes.data());
    }
    encoder.check(ok);
  }
  // Encoded in memory first: OpenEXR's threaded tile writer never returns from writeTiles once a
  // write to its file fails (OpenEXR 3.1.5), so it never writes to a file.
  std::vector<unsigned char> bytes = encoder.finish();
  writeFileSafely(path, bytes.data(), bytes.size());
}

}  // namespace tf
