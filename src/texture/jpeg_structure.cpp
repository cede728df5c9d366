// The walk and the metadata-free copy of jpeg_structure.h.
#include "texture/jpeg_structure.h"

#include <cstdio>

namespace tf {

namespace {

std::string markerName(uint8_t code) {
  char name[8];
  std::snprintf(name, sizeof(name), "0xFF%02X", code);
  return name;
}

bool isRestart(uint8_t code) { return code >= 0xD0 && code <= 0xD7; }

}  // namespace

JpegStructure walkJpeg(std::span<const uint8_t> file) {
  JpegStructure s;
  auto fail = [&s](std::string problem) {
    s.problem = "not a valid JPEG file: " + std::move(problem);
    return s;
  };
  const std::string truncated = "the file ends before its end-of-image marker (truncated or corrupt)";
  if (file.size() < 2 || file[0] != 0xFF || file[1] != 0xD8) return fail("no start-of-image marker");
  s.segments.push_back({0xD8, 0, 2});
  uint32_t width = 0, height = 0;
  bool huffman = false;      // arithmetic coding can spend less than a bit on a block
  uint64_t coded_bytes = 0;  // entropy-coded data, all scans
  uint32_t scans = 0;
  size_t at = 2;
  for (;;) {
    const size_t begin = at;
    if (at >= file.size()) return fail(truncated);
    // libjpeg skips such bytes with a warning and reads on: what follows must still be walked.
    if (file[at] != 0xFF) return fail("byte " + std::to_string(at) + " is not a marker where one belongs (corrupt)");
    while (at < file.size() && file[at] == 0xFF) ++at;  // fill bytes
    if (at >= file.size()) return fail(truncated);
    const uint8_t code = file[at++];
    if (code == 0xD9) {  // end of image
      // Huffman coding spends at least one bit on each 8x8 block's DC coefficient, whatever the
      // mode: data shorter than that (a header stating more pixels than were coded) is corrupt.
      const uint64_t blocks = ((uint64_t(width) + 7) / 8) * ((uint64_t(height) + 7) / 8);
      if (huffman && coded_bytes * 8 < blocks)
        return fail(std::to_string(width) + "x" + std::to_string(height) + " needs at least " +
                    std::to_string((blocks + 7) / 8) + " bytes of image data (a bit per 8x8 block), the file has " +
                    std::to_string(coded_bytes) + " (truncated or corrupt)");
      s.segments.push_back({code, begin, at});
      return s;
    }
    if (isRestart(code) || code == 0x01 || code == 0x00) {  // no length
      s.segments.push_back({code, begin, at});
      continue;
    }
    if (at + 2 > file.size()) return fail(truncated);
    const uint32_t length = uint32_t(file[at]) << 8 | file[at + 1];  // counts its own two bytes
    if (length < 2 || at + length > file.size())
      return fail("segment " + markerName(code) + " claims " + std::to_string(length) + " bytes, but the file ends " +
                  std::to_string(file.size() - at) + " bytes later (truncated or corrupt)");
    const bool frame = code >= 0xC0 && code <= 0xCF && code != 0xC4 && code != 0xC8 && code != 0xCC;
    if (frame && length >= 7) {  // start of frame: length, precision, height, width
      height = uint32_t(file[at + 3]) << 8 | file[at + 4];
      width = uint32_t(file[at + 5]) << 8 | file[at + 6];
      huffman = code < 0xC8;
    }
    at += length;
    if (code == 0xDA) {
      if (++scans > kMaxJpegScans)
        return fail("more than " + std::to_string(kMaxJpegScans) +
                    " scans (each one a pass over the whole image; a progressive file needs about 10)");
      // Entropy-coded data up to the next marker that is not a restart; a stuffed 0xFF00 is a
      // byte of data.
      while (at < file.size()) {
        if (file[at] != 0xFF) {
          ++coded_bytes;
          ++at;
        } else if (at + 1 < file.size() && (file[at + 1] == 0x00 || isRestart(file[at + 1]))) {
          coded_bytes += file[at + 1] == 0x00;
          at += 2;
        } else {
          break;
        }
      }
    }
    s.segments.push_back({code, begin, at});
  }
}

bool isJpegMetadata(uint8_t code) { return (code >= 0xE1 && code <= 0xED) || code == 0xEF || code == 0xFE; }

std::vector<uint8_t> jpegWithoutMetadata(std::span<const uint8_t> file, const JpegStructure& structure) {
  std::vector<uint8_t> out;
  out.reserve(file.size());
  for (const JpegSegment& segment : structure.segments)
    if (!isJpegMetadata(segment.code)) out.insert(out.end(), file.begin() + segment.begin, file.begin() + segment.end);
  return out;
}

}  // namespace tf
