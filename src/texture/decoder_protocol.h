// What the texture decoder program (src/decoder/main.cpp) and texfilter (decoder_process.cpp)
// exchange. Arguments: `texfilter-decode header|image|levels|staged PATH FIELD MAX_DIMENSION FORMAT`,
// FORMAT the TexelFormat to convert to (its number) or -1 for the file's own. Standard output:
// records, each a RecordHead and `bytes` bytes: a Limit record (the memory limit the program set
// itself from the header, in MB), a Header, then a Level per MIP level (tightly packed RGBA
// texels), or an Error (a one-line message); End closes a complete answer. `staged` sends the
// Header and then reads a DecoderCommand (a uint32_t) from standard input: Image or Levels go on
// as those modes, Stop (or the end of the input) ends the program without decoding a pixel.
#pragma once

#include <cstdint>

namespace tf {

inline constexpr uint32_t kDecoderRecordMagic = 0x31444654;  // "TFD1"

enum class DecoderRecord : uint32_t { Limit = 1, Header = 2, Level = 3, Error = 4, End = 5 };
enum class DecoderCommand : uint32_t { Stop = 0, Image = 1, Levels = 2 };

struct DecoderRecordHead {
  uint32_t magic = kDecoderRecordMagic;
  DecoderRecord kind = DecoderRecord::End;
  uint32_t width = 0, height = 0, depth = 0, format = 0;
  uint64_t bytes = 0;  // what follows the head
};

// The program's exit codes besides 0 and 2 (bad input, with an Error record).
inline constexpr int kDecoderExitOutOfMemory = 12;  // an allocation failed under its memory limit
inline constexpr int kDecoderExitUsage = 64;

// The memory a decode of a level-0 image of `level0_bytes` (RGBA, the device format) may take: a
// fixed allowance for the libraries, plus 4x the image (the read buffer, the RGBA copy and the
// smaller MIP levels).
inline constexpr uint64_t kDecoderBaseMemoryMB = 1024;
inline uint64_t decoderMemoryLimitMB(uint64_t level0_bytes) {
  return kDecoderBaseMemoryMB + (4 * level0_bytes + (1u << 20) - 1) / (1u << 20);
}

}  // namespace tf
