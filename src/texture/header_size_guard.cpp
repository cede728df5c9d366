// The walks of header_size_guard.h: OpenEXR headers (the OpenEXR file format, "Header"), PNG
// chunks (PNG specification, section 5.3), JPEG markers (ITU T.81, annex B) and TIFF directories
// (TIFF 6.0, BigTIFF).
#include "texture/header_size_guard.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include "core/regular_file.h"
#include "texture/jpeg_structure.h"

namespace tf {

namespace {

constexpr uint32_t kExrMagic = 20000630;  // 76 2f 31 01
constexpr uint32_t kExrMultipartFlag = 0x1000;
constexpr size_t kExrMaxName = 256;  // 255 characters with the long-names flag, and the null
const char kPngSignature[8] = {char(0x89), 'P', 'N', 'G', '\r', '\n', char(0x1a), '\n'};

// "not a valid FORMAT file: WHAT claims N bytes, but the file ends M bytes later ...".
std::string pastTheEnd(const std::string& format, const std::string& what, int64_t claimed, uint64_t left) {
  return "not a valid " + format + " file: " + what + " claims " + std::to_string(claimed) +
         " bytes, but the file ends " + std::to_string(left) + " bytes later (truncated or corrupt)";
}

// A null-terminated string of at most kExrMaxName bytes; false at the end of the file.
bool readName(std::ifstream& in, std::string& out) {
  out.clear();
  for (size_t i = 0; i < kExrMaxName; ++i) {
    char c;
    if (!in.get(c)) return false;
    if (c == '\0') return true;
    out.push_back(c);
  }
  return false;  // too long: not a header OpenEXR would accept; it will say so
}

// The size of each attribute type OpenEXR 3.1 reads a fixed number of bytes of, whatever size
// the file states (TypedAttribute<T>::readValueFrom).
std::optional<uint32_t> exrFixedSize(const std::string& type) {
  static const std::map<std::string, uint32_t> sizes = {{"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
                                                        {"compression", 1}, {"double", 8},   {"envmap", 1},
                                                        {"float", 4},       {"int", 4},      {"keycode", 28},
                                                        {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
                                                        {"m44f", 64},       {"m44d", 128},   {"rational", 8},
                                                        {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
                                                        {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
                                                        {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
  auto it = sizes.find(type);
  if (it == sizes.end()) return std::nullopt;
  return it->second;
}

// The bytes a channel list takes: (name, 16 bytes) entries up to an empty name. OpenEXR reads
// them without looking at the stated size; std::nullopt where the list does not end inside it.
std::optional<uint32_t> exrChannelListSize(std::ifstream& in, uint32_t size) {
  uint32_t used = 0;
  std::string channel;
  for (;;) {
    if (!readName(in, channel)) return std::nullopt;
    used += uint32_t(channel.size()) + 1;
    if (used > size) return std::nullopt;
    if (channel.empty()) return used;
    used += 16;  // pixel type, pLinear, 3 reserved bytes, x and y sampling
    in.seekg(16, std::ios::cur);
  }
}

// OpenEXR 3.1 reads the next attribute where the value reader stopped, not where the stated size
// ends. For the types whose reader takes a number of bytes of its own (the fixed-size types, the
// channel list, the float vector), a size that differs puts OpenEXR and this walk at different
// places: the next "size" OpenEXR reads is bytes this walk skipped (a fuzzed file whose
// channel list was shorter than stated made it allocate 2.0 GB). Such a file is corrupt.
std::optional<std::string> exrValueProblem(std::ifstream& in, const std::string& name, const std::string& type,
                                           uint32_t size) {
  const std::string what = "not a valid OpenEXR file: header attribute '" + name + "' (" + type + ") ";
  std::optional<uint32_t> used;
  if (type == "chlist") {
    used = exrChannelListSize(in, size);
    if (!used) return what + "does not end within its " + std::to_string(size) + " bytes (corrupt)";
  } else if (type == "floatvector") {
    used = size - size % 4;
  } else {
    used = exrFixedSize(type);
  }
  if (!used || *used == size) return std::nullopt;  // other types read the size they state
  return what + "states " + std::to_string(size) + " bytes but holds " + std::to_string(*used) + " (corrupt)";
}

std::optional<std::string> exrProblem(std::ifstream& in, uint64_t file_size) {
  uint32_t version = 0;
  if (!in.read(reinterpret_cast<char*>(&version), 4)) return std::nullopt;
  const bool multipart = (version & kExrMultipartFlag) != 0;
  std::string name, type;
  for (;;) {    // headers (one unless multi-part)
    for (;;) {  // attributes, up to an empty name
      if (!readName(in, name)) return std::nullopt;
      if (name.empty()) break;
      int32_t size = 0;
      if (!readName(in, type) || !in.read(reinterpret_cast<char*>(&size), 4)) return std::nullopt;
      const uint64_t at = uint64_t(in.tellg());
      if (size < 0 || at + uint64_t(size) > file_size)
        return pastTheEnd("OpenEXR", "header attribute '" + name + "'", size, file_size - at);
      if (auto problem = exrValueProblem(in, name, type, uint32_t(size))) return problem;
      in.seekg(std::streamoff(at) + size);
    }
    if (!multipart) return std::nullopt;
    if (in.peek() == 0 || in.peek() == std::ifstream::traits_type::eof()) return std::nullopt;  // end of the headers
  }
}

std::optional<std::string> pngProblem(std::ifstream& in, uint64_t file_size) {
  for (;;) {
    unsigned char head[8];  // length (big-endian), type
    if (!in.read(reinterpret_cast<char*>(head), 8)) return std::nullopt;
    const uint32_t length = uint32_t(head[0]) << 24 | uint32_t(head[1]) << 16 | uint32_t(head[2]) << 8 | head[3];
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    const uint64_t at = uint64_t(in.tellg());
    if (at + uint64_t(length) + 4 > file_size) {  // data and CRC
      std::string shown;
      for (char c : type) shown += (c >= 32 && c < 127) ? c : '?';
      return pastTheEnd("PNG", "chunk '" + shown + "'", length, file_size - at);
    }
    if (type == "IEND") return std::nullopt;
    in.seekg(std::streamoff(length) + 4, std::ios::cur);
  }
}

// A JPEG file's markers (jpeg_structure.h), read whole: the decoder reads all of it anyway.
std::optional<std::string> jpegProblem(const std::filesystem::path& path) {
  std::vector<uint8_t> bytes;
  if (!readFileBytes(path, bytes)) return std::nullopt;  // unreadable: the decoder will say so
  return walkJpeg(bytes).problem;
}

// A TIFF file's image file directories (TIFF 6.0 section 2; BigTIFF's 8-byte offsets), each
// directory's strips or tiles (offsets and byte counts, tags 273/279 and 324/325) checked against
// the file's size. libtiff fails to read a strip that runs past the end, but OpenImageIO 2.4 then
// reports success with the missing rows left as they were.
class TiffReader {
 public:
  TiffReader(std::ifstream& in, uint64_t file_size, bool big_endian, bool big_tiff)
      : in_(in), file_size_(file_size), big_endian_(big_endian), big_tiff_(big_tiff) {}

  // An unsigned integer of `bytes` bytes at `at`; false past the end of the file.
  bool read(uint64_t at, int bytes, uint64_t& value) {
    if (at + uint64_t(bytes) > file_size_) return false;
    unsigned char b[8];
    in_.seekg(std::streamoff(at));
    if (!in_.read(reinterpret_cast<char*>(b), bytes)) return false;
    value = 0;
    for (int i = 0; i < bytes; ++i) value |= uint64_t(b[big_endian_ ? bytes - 1 - i : i]) << (8 * i);
    return true;
  }
  int offsetBytes() const { return big_tiff_ ? 8 : 4; }

  // The values of a SHORT, LONG or LONG8 entry (an array stored in place when it fits).
  bool values(uint64_t entry, std::vector<uint64_t>& out) {
    uint64_t type = 0, count = 0;
    if (!read(entry + 2, 2, type) || !read(entry + 4, offsetBytes(), count)) return false;
    const int size = type == 3 ? 2 : type == 4 ? 4 : type == 16 ? 8 : 0;
    if (size == 0 || count > file_size_ / uint64_t(size)) return false;
    uint64_t at = entry + 4 + uint64_t(offsetBytes());
    if (count * uint64_t(size) > uint64_t(offsetBytes()) && !read(at, offsetBytes(), at)) return false;
    out.resize(count);
    for (uint64_t i = 0; i < count; ++i)
      if (!read(at + i * uint64_t(size), size, out[i])) return false;
    return true;
  }

 private:
  std::ifstream& in_;
  uint64_t file_size_;
  bool big_endian_, big_tiff_;
};

std::optional<std::string> tiffProblem(std::ifstream& in, uint64_t file_size, bool big_endian, bool big_tiff) {
  TiffReader tiff(in, file_size, big_endian, big_tiff);
  const int offset_bytes = tiff.offsetBytes();
  const int count_bytes = big_tiff ? 8 : 2, entry_bytes = big_tiff ? 20 : 12;
  uint64_t directory = 0;
  if (!tiff.read(big_tiff ? 8 : 4, offset_bytes, directory)) return std::nullopt;
  for (int index = 0; directory != 0 && index < 1000; ++index) {  // a loop of directories ends too
    uint64_t entries = 0;
    if (!tiff.read(directory, count_bytes, entries) || entries > file_size / uint64_t(entry_bytes))
      return std::nullopt;  // libtiff will say what is wrong
    std::vector<uint64_t> offsets, counts;
    for (uint64_t e = 0; e < entries; ++e) {
      const uint64_t entry = directory + uint64_t(count_bytes) + e * uint64_t(entry_bytes);
      uint64_t tag = 0;
      if (!tiff.read(entry, 2, tag)) return std::nullopt;
      if (tag == 273 || tag == 324) tiff.values(entry, offsets);
      if (tag == 279 || tag == 325) tiff.values(entry, counts);
    }
    for (size_t i = 0; i < std::min(offsets.size(), counts.size()); ++i)
      if (offsets[i] > file_size || counts[i] > file_size - offsets[i])
        return "not a valid TIFF file: directory " + std::to_string(index) + ", strip or tile " + std::to_string(i) +
               " (" + std::to_string(counts[i]) + " bytes at " + std::to_string(offsets[i]) +
               ") runs past the end of the file at " + std::to_string(file_size) + " (truncated or corrupt)";
    if (!tiff.read(directory + uint64_t(count_bytes) + entries * uint64_t(entry_bytes), offset_bytes, directory))
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> headerSizeProblem(const std::filesystem::path& path) {
  std::error_code ec;
  const uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  char start[8];
  if (!in.read(start, 4)) return std::nullopt;
  uint32_t magic;
  std::memcpy(&magic, start, 4);
  if (magic == kExrMagic) return exrProblem(in, file_size);
  const bool little = std::memcmp(start, "II", 2) == 0, big = std::memcmp(start, "MM", 2) == 0;
  if (little || big) {  // TIFF: byte order, then 42 (BigTIFF: 43)
    const int version =
        little ? uint8_t(start[2]) | uint8_t(start[3]) << 8 : uint8_t(start[2]) << 8 | uint8_t(start[3]);
    if (version == 42 || version == 43) return tiffProblem(in, file_size, big, version == 43);
  }
  if (uint8_t(start[0]) == 0xFF && uint8_t(start[1]) == 0xD8) {  // JPEG start of image
    return jpegProblem(path);
  }
  if (!in.read(start + 4, 4) || std::memcmp(start, kPngSignature, 8) != 0) return std::nullopt;
  return pngProblem(in, file_size);
}

}  // namespace tf
