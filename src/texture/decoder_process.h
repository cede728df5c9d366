// Runs the texture decoder program (src/decoder/main.cpp) as a child process and takes its
// answer: fork, limits (address space, CPU time), exec, the pixels back through a pipe, checked
// against what the header said. A decoder that crashes, runs past the time limit or exceeds the
// memory limit becomes an InputError naming the file ("texture decoder crashed (SIGSEGV)", "took
// longer than 120 s", "exceeded 2048 MB"), never a crash or hang of texfilter. A staged run
// (StagedDecoder) sends the header first and decodes only when told to, so one start serves the
// header check and the decode.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "texture/image_file.h"

namespace tf {

// The limits of one decode. Defaults: kDefaultDecodeSeconds of wall-clock time (CPU time: twice
// that) and, for memory, decoder_protocol.h's decoderMemoryLimitMB of the size the header states
// (1024 MB plus 4x the decoded image) under a ceiling of that for the largest image max_dimension
// allows. TEXFILTER_DECODE_TIMEOUT_S (1 to 86400) and TEXFILTER_DECODE_MEMORY_MB (1 to 2^32) override
// them (the memory one is then the ceiling and the limit).
inline constexpr uint32_t kDefaultDecodeSeconds = 120;
struct DecoderLimits {
  uint32_t seconds = kDefaultDecodeSeconds;
  uint64_t memory_mb = 0;  // 0: from the header, as above
};
DecoderLimits decoderLimitsFromEnvironment();

enum class DecodeRequest { Header, Image, Levels };

struct DecodeAnswer {
  ImageFileHeader header;
  std::vector<TexelImage> levels;  // empty for DecodeRequest::Header
};

// The program: TEXFILTER_IMAGE_DECODER when set, else the one next to the executable (a build
// tree's marker, install_paths.h, or the installed libexec/texfilter/texfilter-decode).
std::filesystem::path textureDecoderProgram();

// Throws InputError "<path>: <field>: ..." for a bad file (the program's own message) or a
// decoder that failed as above; StopRequested when a stop was requested while it ran.
DecodeAnswer runTextureDecoder(DecodeRequest request, const std::filesystem::path& path, uint32_t max_dimension,
                               const std::string& field, std::optional<TexelFormat> format,
                               const DecoderLimits& limits = decoderLimitsFromEnvironment());

// One start of the program for a header check and the decode after it: the constructor starts it
// and takes the header (the program then waits, its memory limit at the base allowance, having
// decoded no pixel); decode() tells it to go on, the destructor (without decode()) to stop. The
// time limit holds for each part on its own. Throws as runTextureDecoder.
class StagedDecoder {
 public:
  StagedDecoder(const std::filesystem::path& path, uint32_t max_dimension, const std::string& field,
                std::optional<TexelFormat> format, const DecoderLimits& limits = decoderLimitsFromEnvironment());
  ~StagedDecoder();
  StagedDecoder(const StagedDecoder&) = delete;
  StagedDecoder& operator=(const StagedDecoder&) = delete;

  const ImageFileHeader& header() const;
  // DecodeRequest::Image or Levels; once.
  DecodeAnswer decode(DecodeRequest request);

  struct Run;

 private:
  std::unique_ptr<Run> run_;
};

// How often this process started the decoder program, and how often one was let decode pixels
// (a run for an image or its levels; a staged one once told to go on). For tests.
struct DecoderCounts {
  uint64_t starts = 0;
  uint64_t decodes = 0;
};
DecoderCounts decoderCounts();

}  // namespace tf
