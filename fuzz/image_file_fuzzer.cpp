// libFuzzer target: any bytes as an image file, decoded in this process (image_decode.h, what
// the texture decoder program runs). The first byte picks the file name's extension (the reader
// is chosen by the content, image_formats.h, so a name must not matter), the rest is the file,
// written to a per-process file under /dev/shm. decodeImageFileLevels must return levels whose
// byte counts match their sizes, or throw InputError. max_dimension is 4096 here so a header that claims the
// largest size the loader accepts still fits libFuzzer's memory limit.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/errors.h"
#include "texture/image_decode.h"
#include "texture/texel_format.h"

namespace {

const char* const kExtensions[] = {".png", ".exr", ".tif", ".jpg", ".hdr", ".tga", ".bmp", ".dds", ".psd", ".pnm"};

std::filesystem::path scratchFile(const char* extension) {
  const char* dir = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
  return std::filesystem::path(dir) / ("texfilter-fuzz-" + std::to_string(::getpid()) + extension);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const char* extension = kExtensions[data[0] % (sizeof(kExtensions) / sizeof(kExtensions[0]))];
  const std::filesystem::path file = scratchFile(extension);
  if (FILE* out = std::fopen(file.c_str(), "wb")) {
    if (size > 1) std::fwrite(data + 1, 1, size - 1, out);
    std::fclose(out);
  } else {
    return 0;
  }
  try {
    auto levels = tf::decodeImageFileLevels(file, 4096, "textures.fuzz.path");
    if (levels.empty()) __builtin_trap();
    for (const tf::TexelImage& level : levels)
      if (level.width == 0 || level.height == 0 ||
          level.bytes.size() != size_t(level.width) * level.height * level.depth * tf::bytesPerTexel(level.format))
        __builtin_trap();
  } catch (const tf::InputError&) {
  }
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return 0;
}
