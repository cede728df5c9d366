// The OpenEXR header walk of exr_header_guard.h (layout: the OpenEXR file format, "Header").
#include "texture/exr_header_guard.h"

#include <cstdint>
#include <cstring>
#include <fstream>

namespace tf {

namespace {

constexpr uint32_t kExrMagic = 20000630;   // 76 2f 31 01
constexpr uint32_t kMultipartFlag = 0x1000;
constexpr size_t kMaxName = 256;           // 255 characters with the long-names flag, and the null

// A null-terminated string of at most kMaxName bytes; false at the end of the file.
bool readName(std::ifstream& in, std::string& out) {
  out.clear();
  for (size_t i = 0; i < kMaxName; ++i) {
    char c;
    if (!in.get(c)) return false;
    if (c == '\0') return true;
    out.push_back(c);
  }
  return false;  // too long: not a header OpenEXR would accept; it will say so
}

}  // namespace

std::optional<std::string> exrHeaderSizeProblem(const std::filesystem::path& path) {
  std::error_code ec;
  const uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  uint32_t magic = 0, version = 0;
  if (!in.read(reinterpret_cast<char*>(&magic), 4) || !in.read(reinterpret_cast<char*>(&version), 4)) return std::nullopt;
  if (magic != kExrMagic) return std::nullopt;
  const bool multipart = (version & kMultipartFlag) != 0;
  std::string name, type;
  for (;;) {  // headers (one unless multi-part)
    for (;;) {  // attributes, up to an empty name
      if (!readName(in, name)) return std::nullopt;
      if (name.empty()) break;
      int32_t size = 0;
      if (!readName(in, type) || !in.read(reinterpret_cast<char*>(&size), 4)) return std::nullopt;
      const uint64_t at = uint64_t(in.tellg());
      if (size < 0 || at + uint64_t(size) > file_size)
        return "header attribute '" + name + "' claims " + std::to_string(size) + " bytes, but the file ends " +
               std::to_string(file_size - at) + " bytes later (truncated or corrupt)";
      in.seekg(size, std::ios::cur);
    }
    if (!multipart) return std::nullopt;
    if (in.peek() == 0 || in.peek() == std::ifstream::traits_type::eof()) return std::nullopt;  // end of the headers
  }
}

}  // namespace tf
