// texfilter-decode: the texture decoder program. texfilter runs it as a child process for every
// image file it reads (texture/decoder_process.h), with memory and CPU limits, so that a decoder
// that crashes, loops or allocates without end ends this process, not texfilter. It decodes with
// texture/image_decode.h and writes the result as texture/decoder_protocol.h's records.
#include <OpenImageIO/imageio.h>
#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <new>
#include <optional>
#include <string>

#include "core/errors.h"
#include "texture/decoder_protocol.h"
#include "texture/image_decode.h"
#include "texture/texel_format.h"

namespace {

using namespace tf;

bool writeAll(const void* data, uint64_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(STDOUT_FILENO, p, size_t(std::min<uint64_t>(bytes, 1u << 20)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    bytes -= uint64_t(n);
  }
  return true;
}

bool writeRecord(DecoderRecordHead head, const void* payload = nullptr) {
  return writeAll(&head, sizeof(head)) && (head.bytes == 0 || writeAll(payload, head.bytes));
}

// Raises the soft address-space limit to what an image of the header's size needs, at most to the
// hard limit texfilter set; reports the limit in force.
void limitMemoryTo(const ImageFileHeader& header) {
  const uint64_t level0 = uint64_t(header.width) * header.height * bytesPerTexel(header.format);
  uint64_t mb = decoderMemoryLimitMB(level0);
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_max == RLIM_INFINITY) return;  // not limited
  mb = std::min<uint64_t>(mb, limit.rlim_max >> 20);
  limit.rlim_cur = rlim_t(mb) << 20;
  ::setrlimit(RLIMIT_AS, &limit);
  DecoderRecordHead head;
  head.kind = DecoderRecord::Limit;
  head.width = uint32_t(std::min<uint64_t>(mb, UINT32_MAX));
  writeRecord(head);
}

// The staged mode's command from standard input (decoder_protocol.h): DecoderCommand::Stop, also
// for the end of the input (texfilter refused the header or ended).
DecoderCommand readCommand() {
  uint32_t command = 0;
  char* p = reinterpret_cast<char*>(&command);
  size_t got = 0;
  while (got < sizeof(command)) {
    const ssize_t n = ::read(STDIN_FILENO, p + got, sizeof(command) - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return DecoderCommand::Stop;
    got += size_t(n);
  }
  return command == uint32_t(DecoderCommand::Image) || command == uint32_t(DecoderCommand::Levels)
             ? DecoderCommand(command)
             : DecoderCommand::Stop;
}

int decode(std::string mode, const std::string& path, const std::string& field, uint32_t max_dimension,
           std::optional<TexelFormat> format) {
  const ImageFileHeader header = decodeImageFileHeader(path, field, format);
  if (mode != "header" && mode != "staged") limitMemoryTo(header);
  DecoderRecordHead head;
  head.kind = DecoderRecord::Header;
  head.width = header.width;
  head.height = header.height;
  head.depth = 1;
  head.format = uint32_t(header.format);
  if (!writeRecord(head)) return 1;
  if (mode == "staged") {
    // texfilter checks the header against the device and the scene first; no pixel is decoded
    // (and the memory limit stays at its base) unless it says to go on.
    const DecoderCommand command = readCommand();
    if (command == DecoderCommand::Stop) return 0;
    mode = command == DecoderCommand::Levels ? "levels" : "image";
    limitMemoryTo(header);
  }
  if (mode != "header") {
    std::vector<TexelImage> levels;
    if (mode == "levels")
      levels = decodeImageFileLevels(path, max_dimension, field, format);
    else
      levels.push_back(decodeImageFile(path, max_dimension, field, format));
    for (const TexelImage& level : levels) {
      head.kind = DecoderRecord::Level;
      head.width = level.width;
      head.height = level.height;
      head.depth = level.depth;
      head.format = uint32_t(level.format);
      head.bytes = level.bytes.size();
      if (!writeRecord(head, level.bytes.data())) return 1;
    }
  }
  return writeRecord(DecoderRecordHead{}) ? 0 : 1;
}

}  // namespace

// Everything is written with write(2), so nothing is buffered: the process ends with _exit,
// without running the libraries' exit handlers (OpenBLAS, loaded with OpenImageIO's
// dependencies, joined worker threads at exit that never started under the memory limit, and
// hung there).
int run(int argc, char** argv) {
  if (argc != 6) return kDecoderExitUsage;
  const std::string mode = argv[1];
  if (mode != "header" && mode != "image" && mode != "levels" && mode != "staged") return kDecoderExitUsage;
  const uint32_t max_dimension = uint32_t(std::strtoul(argv[4], nullptr, 10));
  const int format_number = std::atoi(argv[5]);
  std::optional<TexelFormat> format;
  if (format_number >= 0) format = TexelFormat(format_number);
  // One thread and one malloc arena: the address-space limit is spent on the image, not on
  // worker stacks and per-thread arenas, and the CPU limit measures one decoder.
  ::mallopt(M_ARENA_MAX, 1);
  OIIO::attribute("threads", 1);
  OIIO::attribute("exr_threads", -1);
  try {
    return decode(mode, argv[2], argv[3], max_dimension, format);
  } catch (const InputError& e) {
    const std::string message = e.what();
    DecoderRecordHead head;
    head.kind = DecoderRecord::Error;
    head.bytes = message.size();
    writeRecord(head, message.data());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    return kDecoderExitOutOfMemory;
  } catch (const std::length_error&) {  // a size no allocation could hold
    return kDecoderExitOutOfMemory;
  } catch (const std::exception& e) {
    const std::string message = std::string(argv[2]) + ": " + argv[3] + ": cannot read image: the decoder failed (" +
                                printableText(e.what(), 300) + ")";
    DecoderRecordHead head;
    head.kind = DecoderRecord::Error;
    head.bytes = message.size();
    writeRecord(head, message.data());
    return kExitBadInput;
  }
}

int main(int argc, char** argv) { ::_exit(run(argc, argv)); }
