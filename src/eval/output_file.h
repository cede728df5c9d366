// The one place output files are written: the finished bytes go to a hidden temporary beside the
// destination with every write(), fsync() and close() checked, then rename() puts it in place. A
// failure (full disk, quota, I/O error) removes the temporary, keeps the previous file and throws
// OutputError naming the file (exit 4). Image encoders write into a file in memory first
// (ImageEncoder), so no library's own file handling (OpenImageIO's PNG writer ignores a failed
// write; OpenEXR's threaded tile writer waits for ever after one) ever sees a failing disk.
#pragma once

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace tf {

void writeFileSafely(const std::filesystem::path& path, const void* data, size_t size);
inline void writeFileSafely(const std::filesystem::path& path, const std::string& text) {
  writeFileSafely(path, text.data(), text.size());
}

// An image encoder writing into memory, in the format `path`'s extension names. Open it (with
// `open`, which opens the in-memory file), write, then `finish()` closes it and returns the
// bytes; errors throw OutputError naming `path` (one line).
class ImageEncoder {
 public:
  explicit ImageEncoder(const std::filesystem::path& path);
  ~ImageEncoder();
  ImageEncoder(const ImageEncoder&) = delete;
  ImageEncoder& operator=(const ImageEncoder&) = delete;

  OIIO::ImageOutput& output() { return *out_; }
  bool supports(const std::string& feature) const { return out_->supports(feature) != 0; }
  // ImageOutput::open on the proxy; `mode` Create for the first subimage or level.
  void open(const OIIO::ImageSpec& spec, OIIO::ImageOutput::OpenMode mode = OIIO::ImageOutput::Create);
  void check(bool ok);  // throws OutputError with the encoder's message when !ok
  std::vector<unsigned char> finish();
  [[noreturn]] void fail(const std::string& message);

 private:
  std::filesystem::path path_;
  std::unique_ptr<OIIO::Filesystem::IOProxy> proxy_;  // outlives out_, which may still write on close
  std::unique_ptr<OIIO::ImageOutput> out_;
  int memory_fd_ = -1;  // TIFF: the memfd the encoder writes into, by the name /proc/self/fd/N
  std::string memory_name_;
};

}  // namespace tf
