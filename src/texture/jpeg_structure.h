// A JPEG file's markers (ITU T.81, annex B) in memory: the walk that checks a file's stated
// sizes before libjpeg sees it (header_size_guard.h), and the copy of a file without its
// metadata segments that the decoder hands to OpenImageIO. OpenImageIO 2.4's JPEG reader parses
// APP1 (Exif, XMP), APP2 (ICC profile), APP13 (Photoshop IPTC) and comments with offsets and
// sizes it takes from the data unchecked: a fuzzed 151-byte APP13 segment whose IPTC block states
// more bytes than the segment holds made it read past the segment (decode_iptc_iim, a heap
// overflow under AddressSanitizer; tests/data/fuzz/image/oiio-jpeg-iptc-size-overflow). A
// texture needs none of that metadata, and libjpeg decodes the same pixels without it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tf {

struct JpegSegment {
  uint8_t code = 0;  // the marker's second byte: 0xD8 start of image, 0xE1 APP1, 0xDA start of scan
  size_t begin = 0;  // the marker's first byte (its fill bytes included)
  size_t end = 0;    // one past its data; a start of scan's entropy-coded data included
};

struct JpegStructure {
  std::vector<JpegSegment> segments;   // in file order, start of image first
  std::optional<std::string> problem;  // "not a valid JPEG file: ..."; segments then stop before it
};

// Walks `file` from its start-of-image marker to its end-of-image marker. A problem is a
// segment that runs past the end, a file that ends before its end-of-image marker, bytes that
// are not a marker where one belongs, more than kMaxJpegScans scans, or a frame that states
// more 8x8 blocks than its Huffman-coded data has bits.
JpegStructure walkJpeg(std::span<const uint8_t> file);

// Each scan is a pass over the whole image: libjpeg decoded a progressive file of thousands of
// repeated scans for 56 s. libjpeg's own progressive script has 10 scans for three components
// (jpeg_simple_progression); a file needs far fewer than this bound.
inline constexpr uint32_t kMaxJpegScans = 256;

// Whether a segment is metadata a decoder may drop: APP1 to APP13, APP15 and comments. APP0
// (JFIF) and APP14 (Adobe, which tells libjpeg the colour transform) are kept.
bool isJpegMetadata(uint8_t code);

// `file` without its metadata segments; `structure` is walkJpeg(file) without a problem.
std::vector<uint8_t> jpegWithoutMetadata(std::span<const uint8_t> file, const JpegStructure& structure);

}  // namespace tf
