// The child process of decoder_process.h: fork and exec with limits, the records read with a
// deadline, the exit status turned into a message; a staged run's command to go on or stop.
#include "texture/decoder_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "core/errors.h"
#include "core/install_paths.h"
#include "core/stop_request.h"
#include "texture/decoder_protocol.h"
#include "texture/texel_format.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<uint64_t> g_starts{0}, g_decodes{0};

// A whole number from 1 to `max` (`what` names its unit in the message).
std::optional<uint64_t> positiveEnv(const char* name, uint64_t max, const char* what) {
  const char* text = std::getenv(name);
  if (!text || !*text) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (*end != '\0' || errno == ERANGE || value == 0 || value > max || !std::isdigit(uint8_t(text[0])))
    throw InputError(std::string(name) + ": expected a whole number of " + what + " from 1 to " + std::to_string(max) +
                     ", got '" + text + "'");
  return value;
}

// Why the program did not answer, for the message.
enum class Failure { None, Timeout };

// The read end of the program's standard output, read against a deadline.
class RecordReader {
 public:
  RecordReader(int fd, Clock::time_point deadline) : fd_(fd), deadline_(deadline) {}
  // False at the end of the data (the program ended) or when the deadline passed (timed_out()).
  bool read(void* out, uint64_t bytes) {
    char* p = static_cast<char*>(out);
    while (bytes > 0) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now()).count();
      if (left <= 0) {
        timed_out_ = true;
        return false;
      }
      struct pollfd pfd {
        fd_, POLLIN, 0
      };
      const int ready = ::poll(&pfd, 1, int(std::min<int64_t>(left, 250)));
      throwIfStopRequested();  // SIGINT/SIGTERM interrupt poll (no SA_RESTART), or a 250 ms tick
      if (ready <= 0) continue;
      const ssize_t n = ::read(fd_, p, size_t(std::min<uint64_t>(bytes, 1u << 20)));
      if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      if (n <= 0) return false;
      p += n;
      bytes -= uint64_t(n);
    }
    return true;
  }
  bool timedOut() const { return timed_out_; }

 private:
  int fd_;
  Clock::time_point deadline_;
  bool timed_out_ = false;
};

// The child: nothing but async-signal-safe calls between fork and exec.
[[noreturn]] void execChild(const char* program, char* const argv[], char* const envp[], int out_fd, int command_fd,
                            pid_t parent, const rlimit& memory, const rlimit& cpu, bool limit_memory) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // texfilter killed by a signal: the decoder goes too
  if (::getppid() != parent) ::_exit(127);
  ::dup2(out_fd, STDOUT_FILENO);
  const int null_fd = ::open("/dev/null", O_RDWR);
  if (null_fd >= 0) {
    ::dup2(null_fd, STDIN_FILENO);
    ::dup2(null_fd, STDERR_FILENO);  // a decoder's warnings and glibc's crash reports stay out of texfilter's one line
  }
  if (command_fd >= 0) ::dup2(command_fd, STDIN_FILENO);  // a staged run's commands
  if (limit_memory) ::setrlimit(RLIMIT_AS, &memory);
  ::setrlimit(RLIMIT_CPU, &cpu);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::execve(program, argv, envp);
  ::_exit(127);
}

std::string signalName(int signal_number) {
  const char* abbrev = ::sigabbrev_np(signal_number);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal_number);
}

}  // namespace

DecoderLimits decoderLimitsFromEnvironment() {
  DecoderLimits limits;
  // A day, as --draw-timeout's bound: the CPU limit is twice the seconds, and 2^31 or 2^32 of them
  // wrapped a 32-bit count to a limit of 0.
  if (auto seconds = positiveEnv("TEXFILTER_DECODE_TIMEOUT_S", 86400, "seconds")) limits.seconds = uint32_t(*seconds);
  if (auto mb = positiveEnv("TEXFILTER_DECODE_MEMORY_MB", uint64_t(1) << 32, "MB")) limits.memory_mb = *mb;
  return limits;
}

fs::path textureDecoderProgram() {
  if (const char* program = std::getenv("TEXFILTER_IMAGE_DECODER"); program && *program) return program;
  return dataPaths().decoder;
}

// One run of the program: started by the constructor, its records read by readRecords, its end
// turned into a message by checkEnd(). The destructor ends the program when still running.
struct StagedDecoder::Run {
  DecodeRequest request;
  bool staged;
  fs::path path;
  uint32_t max_dimension;
  std::string field;
  DecoderLimits limits;
  std::string where;
  fs::path program;
  uint64_t start_mb = 0;
  pid_t pid = -1;
  int out_fd = -1;      // the program's standard output
  int command_fd = -1;  // staged: its standard input (a socket, so that a write never raises SIGPIPE)
  int status = 0;
  bool reaped = false;
  std::optional<RecordReader> reader;
  DecodeAnswer answer;
  uint64_t limit_mb = 0;
  std::string error;
  bool complete = false, have_header = false;

  Run(DecodeRequest request_, bool staged_, const fs::path& path_, uint32_t max_dimension_, const std::string& field_,
      std::optional<TexelFormat> format, const DecoderLimits& limits_)
      : request(request_), staged(staged_), path(path_), max_dimension(max_dimension_), field(field_), limits(limits_) {
    where = path.string() + ": " + field + ": ";
    program = textureDecoderProgram();
    // The memory limit while the header is read: the base allowance (or the override). The hard
    // limit, up to which the program raises it once the header states the image's size: what the
    // largest image this call accepts needs (or the override).
    const uint64_t largest = uint64_t(max_dimension) * max_dimension * 16;
    const uint64_t ceiling_mb = limits.memory_mb                              ? limits.memory_mb
                                : !staged && request == DecodeRequest::Header ? kDecoderBaseMemoryMB
                                                                              : decoderMemoryLimitMB(largest);
    start_mb = std::min(ceiling_mb, limits.memory_mb ? limits.memory_mb : kDecoderBaseMemoryMB);
    limit_mb = start_mb;
    const rlimit memory{rlim_t(start_mb) << 20, rlim_t(ceiling_mb) << 20};
    const rlimit cpu{rlim_t(2) * limits.seconds, rlim_t(2) * limits.seconds + 1};
#if defined(__SANITIZE_ADDRESS__)
    const bool limit_memory = false;  // AddressSanitizer reserves terabytes of address space
#else
    const bool limit_memory = true;
#endif

    const std::string mode = staged                             ? "staged"
                             : request == DecodeRequest::Header ? "header"
                             : request == DecodeRequest::Image  ? "image"
                                                                : "levels";
    std::vector<std::string> args = {program.string(),
                                     mode,
                                     path.string(),
                                     field,
                                     std::to_string(max_dimension),
                                     format ? std::to_string(int(*format)) : "-1"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // The environment, with the thread pools of the libraries OpenImageIO loads (OpenBLAS, OpenMP)
    // at one thread: their workers' stacks and arenas would spend the address-space limit.
    std::vector<std::string> env_strings = {"OPENBLAS_NUM_THREADS=1", "OMP_NUM_THREADS=1"};
    for (char** e = environ; *e; ++e)
      if (std::strncmp(*e, "OPENBLAS_NUM_THREADS=", 21) != 0 && std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0)
        env_strings.push_back(*e);
    std::vector<char*> envp;
    for (std::string& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);

    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
      throw InputError(where + "cannot start the texture decoder: pipe: " + std::strerror(errno));
    int commands[2] = {-1, -1};
    if (staged && ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, commands) != 0) {
      const int error_number = errno;
      ::close(fds[0]);
      ::close(fds[1]);
      throw InputError(where + "cannot start the texture decoder: socketpair: " + std::strerror(error_number));
    }
    const pid_t parent = ::getpid();
    pid = ::fork();
    if (pid < 0) {
      const int error_number = errno;
      for (int fd : {fds[0], fds[1], commands[0], commands[1]})
        if (fd >= 0) ::close(fd);
      throw InputError(where + "cannot start the texture decoder: fork: " + std::strerror(error_number));
    }
    if (pid == 0) execChild(argv[0], argv.data(), envp.data(), fds[1], commands[1], parent, memory, cpu, limit_memory);
    ++g_starts;
    if (!staged && request != DecodeRequest::Header) ++g_decodes;
    ::close(fds[1]);
    out_fd = fds[0];
    if (staged) {
      ::close(commands[1]);
      command_fd = commands[0];
    }
    reader.emplace(out_fd, Clock::now() + std::chrono::seconds(limits.seconds));
  }

  ~Run() {
    if (command_fd >= 0) ::close(command_fd);  // a waiting staged program reads the end: stop
    ::close(out_fd);
    wait(true);
  }

  // Ends the program (when still running) and collects its status.
  int wait(bool kill_first) {
    if (reaped) return status;
    if (kill_first) ::kill(pid, SIGKILL);
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    reaped = true;
    return status;
  }

  // Reads records up to the Header (`until_header`) or the End. False when the output ended (or
  // the deadline passed) first.
  bool readRecords(bool until_header) {
    const std::string corrupt = where + "the texture decoder's answer is inconsistent (";
    for (;;) {
      DecoderRecordHead head;
      if (!reader->read(&head, sizeof(head))) return false;
      if (head.magic != kDecoderRecordMagic) throw InputError(corrupt + "no record mark)");
      if (head.kind == DecoderRecord::End) {
        complete = true;
        return true;
      }
      if (head.kind == DecoderRecord::Limit) {
        limit_mb = head.width;
      } else if (head.kind == DecoderRecord::Error) {
        if (head.bytes > 4096) throw InputError(corrupt + "a message of " + std::to_string(head.bytes) + " bytes)");
        error.resize(head.bytes);
        if (!reader->read(error.data(), head.bytes)) return false;
      } else if (head.kind == DecoderRecord::Header) {
        if (have_header || head.format > uint32_t(TexelFormat::Rgba32F) || head.width == 0 || head.height == 0)
          throw InputError(corrupt + "header)");
        answer.header = {head.width, head.height, TexelFormat(head.format)};
        have_header = true;
        if (until_header) return true;
      } else if (head.kind == DecoderRecord::Level) {
        // Every level as the header said: within the limit per axis, the header's format, the size
        // a chain from level 0 gives it, and exactly its texels' bytes.
        const uint32_t index = uint32_t(answer.levels.size());
        const uint32_t expect_w =
            index == 0 ? answer.header.width : std::max(1u, answer.header.width >> std::min(index, 31u));
        const uint32_t expect_h =
            index == 0 ? answer.header.height : std::max(1u, answer.header.height >> std::min(index, 31u));
        const bool fits = have_header && !until_header && request != DecodeRequest::Header && index < 32 &&
                          (request == DecodeRequest::Levels || index == 0) && head.width == expect_w &&
                          head.height == expect_h && head.depth == 1 && head.width <= max_dimension &&
                          head.height <= max_dimension && head.format == uint32_t(answer.header.format) &&
                          head.bytes == uint64_t(head.width) * head.height * bytesPerTexel(answer.header.format);
        if (!fits)
          throw InputError(corrupt + "level " + std::to_string(index) + " is " + std::to_string(head.width) + "x" +
                           std::to_string(head.height) + ", " + std::to_string(head.bytes) +
                           " bytes, against a header of " + std::to_string(answer.header.width) + "x" +
                           std::to_string(answer.header.height) + ")");
        TexelImage level;
        level.width = head.width;
        level.height = head.height;
        level.depth = 1;
        level.format = answer.header.format;
        level.bytes.resize(head.bytes);
        if (!reader->read(level.bytes.data(), head.bytes)) return false;
        answer.levels.push_back(std::move(level));
      } else {
        throw InputError(corrupt + "record " + std::to_string(uint32_t(head.kind)) + ")");
      }
    }
  }

  // The program's answer ended (complete or not): its exit status, and for a complete answer the
  // levels it gave, as an error when anything is wrong.
  void checkEnd() {
    if (reader->timedOut()) {
      wait(true);
      throw InputError(where + "texture decoder took longer than " + std::to_string(limits.seconds) +
                       " s (stopped; TEXFILTER_DECODE_TIMEOUT_S sets the limit)");
    }
    const int exit_status = wait(false);  // the output ended: the program has ended or is ending
    if (WIFSIGNALED(exit_status)) {
      const int sig = WTERMSIG(exit_status);
      if (sig == SIGXCPU)
        throw InputError(where + "texture decoder took longer than " + std::to_string(2 * limits.seconds) +
                         " s of CPU time (stopped; TEXFILTER_DECODE_TIMEOUT_S sets the limit)");
      throw InputError(where + "texture decoder crashed (" + signalName(sig) + "); the file is corrupt or hostile");
    }
    const int code = WIFEXITED(exit_status) ? WEXITSTATUS(exit_status) : -1;
    if (code == kDecoderExitOutOfMemory)
      throw InputError(where + "texture decoder exceeded " + std::to_string(limit_mb) +
                       " MB (stopped; TEXFILTER_DECODE_MEMORY_MB sets the limit)");
    if (code == kExitBadInput && !error.empty()) throw InputError(error);
    if (code == 127 && !have_header && error.empty())
      throw InputError(where + "cannot run the texture decoder " + program.string() +
                       " (missing, or its libraries did not fit in its " + std::to_string(start_mb) + " MB)");
    if (code != 0 || !complete || !have_header)
      throw InputError(where + "texture decoder failed (exit status " + std::to_string(code) + ")");
    const std::string corrupt = where + "the texture decoder's answer is inconsistent (";
    const size_t want = request == DecodeRequest::Header ? 0 : 1;
    if (request != DecodeRequest::Levels && answer.levels.size() != want)
      throw InputError(corrupt + std::to_string(answer.levels.size()) + " levels)");
    if (request == DecodeRequest::Levels && answer.levels.empty()) throw InputError(corrupt + "no level)");
  }
};

DecodeAnswer runTextureDecoder(DecodeRequest request, const fs::path& path, uint32_t max_dimension,
                               const std::string& field, std::optional<TexelFormat> format,
                               const DecoderLimits& limits) {
  StagedDecoder::Run run(request, false, path, max_dimension, field, format, limits);
  run.readRecords(false);
  run.checkEnd();
  return std::move(run.answer);
}

StagedDecoder::StagedDecoder(const fs::path& path, uint32_t max_dimension, const std::string& field,
                             std::optional<TexelFormat> format, const DecoderLimits& limits)
    : run_(std::make_unique<Run>(DecodeRequest::Header, true, path, max_dimension, field, format, limits)) {
  if (!run_->readRecords(true) || !run_->have_header) {
    run_->checkEnd();  // throws: the program ended (or failed) before its header
    throw InputError(run_->where + "texture decoder failed (no header)");
  }
}

StagedDecoder::~StagedDecoder() = default;

const ImageFileHeader& StagedDecoder::header() const { return run_->answer.header; }

DecodeAnswer StagedDecoder::decode(DecodeRequest request) {
  if (request == DecodeRequest::Header || run_->request != DecodeRequest::Header)
    throw std::logic_error("StagedDecoder::decode: Image or Levels, once");
  run_->request = request;
  // The time limit starts again: the program waited (for other textures' checks and decodes).
  run_->reader.emplace(run_->out_fd, Clock::now() + std::chrono::seconds(run_->limits.seconds));
  const uint32_t command = uint32_t(request == DecodeRequest::Levels ? DecoderCommand::Levels : DecoderCommand::Image);
  ++g_decodes;
  // A program that has died cannot take it; its status says why below.
  (void)::send(run_->command_fd, &command, sizeof(command), MSG_NOSIGNAL);
  run_->readRecords(false);
  run_->checkEnd();
  return std::move(run_->answer);
}

DecoderCounts decoderCounts() { return {g_starts.load(), g_decodes.load()}; }

}  // namespace tf
