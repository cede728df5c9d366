// OpenImageIO-based image output with write-then-rename.
#include "eval/image_writer.h"

#include <OpenImageIO/imageio.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "core/color.h"
#include "core/errors.h"
#include "core/output_error.h"
#include "eval/output_file.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

void writeAtomically(const fs::path& path, uint32_t width, uint32_t height, OIIO::TypeDesc file_type,
                     OIIO::TypeDesc data_type, const void* data, const ImageTags& tags) {
  OIIO::ImageSpec spec(int(width), int(height), 4, file_type);
  tagImageSpec(spec, tags);
  writeImageAtomically(path, spec, data_type, data);
}

}  // namespace

fs::path partialPathFor(const fs::path& path) {
  return path.parent_path() /
         ("." + path.stem().string() + ".partial-" + std::to_string(::getpid()) + path.extension().string());
}

void moveIntoPlace(const fs::path& temp, const fs::path& path) {
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw OutputError(path.string() + ": cannot move the finished file into place: " + ec.message() +
                      "; the previous file, if any, is unchanged");
  }
}

void writeImageAtomically(const fs::path& path, const OIIO::ImageSpec& given_spec, OIIO::TypeDesc data_type,
                          const void* data) {
  OIIO::ImageSpec spec = given_spec;
  if (!spec.extra_attribs.contains("Software")) tagImageSpec(spec, {});
  ImageEncoder encoder(path);
  encoder.open(spec);
  encoder.check(encoder.output().write_image(data_type, data));
  std::vector<unsigned char> bytes = encoder.finish();
  writeFileSafely(path, bytes.data(), bytes.size());
}

std::vector<uint8_t> encodeSrgb8(const std::vector<float>& rgba) {
  std::vector<uint8_t> bytes(rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) {
    float v = rgba[i];
    if (!std::isfinite(v)) v = 0.0f;
    float encoded = (i % 4 == 3) ? std::clamp(v, 0.0f, 1.0f) : linearToSrgb(v);
    bytes[i] = static_cast<uint8_t>(std::lround(encoded * 255.0f));
  }
  return bytes;
}

void writePngRgba8(const fs::path& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
                   const ImageTags& tags) {
  writeAtomically(path, width, height, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8, rgba.data(), tags);
}

void writePngSrgb(const fs::path& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                  const ImageTags& tags) {
  writePngRgba8(path, width, height, encodeSrgb8(rgba), tags);
}

void writeExrLinear(const fs::path& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                    const ImageTags& tags) {
  writeAtomically(path, width, height, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::FLOAT, rgba.data(), tags);
}

void writeTextAtomically(const fs::path& path, const std::string& text) { writeFileSafely(path, text); }

void ensureWritableDirectory(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir.string() + ": output path exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create output directory: " + ec.message());
  // access() says yes to root for any directory, so actually create (and remove) a file: that
  // also catches read-only mounts and pseudo file systems such as /proc.
  fs::path probe = dir / (".texfilter-probe-" + std::to_string(::getpid()));
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw InputError(dir.string() + ": output directory is not writable: " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace tf
