// A child process for tests of long-running commands (watch, view, an X server): started with
// extra environment variables, its stdout and stderr read line by line with timeouts, its memory
// and open descriptors inspected through /proc, stopped with SIGTERM, killed if still running.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tf::test {

class ChildProcess {
 public:
  // argv[0] is the program path. `env` entries ("NAME=value") are added to this process's
  // environment. `extra_fd_target` >= 0: a pipe's write end is given to the child as that
  // descriptor and its read end kept (Xvfb -displayfd writes the display number there).
  explicit ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& env = {},
                        int extra_fd_target = -1) {
    int out[2];
    int extra[2] = {-1, -1};
    if (::pipe2(out, O_CLOEXEC) != 0) return;
    if (extra_fd_target >= 0 && ::pipe2(extra, O_CLOEXEC) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::dup2(out[1], 2);
      if (extra_fd_target >= 0) ::dup2(extra[1], extra_fd_target);  // dup2 clears CLOEXEC
      ::setpgid(0, 0);  // its own group, so a stray child of it can be killed with it
      for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      std::fprintf(stderr, "exec %s failed: %s\n", args[0], std::strerror(errno));
      ::_exit(127);
    }
    ::close(out[1]);
    out_ = out[0];
    ::fcntl(out_, F_SETFL, O_NONBLOCK);
    if (extra_fd_target >= 0) {
      ::close(extra[1]);
      extra_ = extra[0];
    }
  }
  ~ChildProcess() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    if (out_ >= 0) ::close(out_);
    if (extra_ >= 0) ::close(extra_);
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

  bool running() {
    if (pid_ <= 0 || exit_code_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return false;
    }
    return true;
  }

  // Reads output until a complete line (searched from the line after the last one returned)
  // satisfies `match`, the child exits, or the timeout passes.
  std::optional<std::string> waitForLine(const std::function<bool(const std::string&)>& match,
                                         std::chrono::milliseconds timeout) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      size_t end;
      while ((end = output_.find('\n', scan_)) != std::string::npos) {
        std::string line = output_.substr(scan_, end - scan_);
        scan_ = end + 1;
        if (match(line)) return line;
      }
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      if (!readSome(left) && !running()) {
        readSome(std::chrono::milliseconds(0));
        if (output_.find('\n', scan_) == std::string::npos) return std::nullopt;
      }
    }
  }
  std::optional<std::string> waitForPrefix(const std::string& prefix, std::chrono::milliseconds timeout) {
    return waitForLine([&](const std::string& l) { return l.rfind(prefix, 0) == 0; }, timeout);
  }

  // Reads the extra pipe (see the constructor) until it holds a line.
  std::optional<std::string> readExtraLine(std::chrono::milliseconds timeout) {
    std::string text;
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (text.find('\n') == std::string::npos) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0 || extra_ < 0) return std::nullopt;
      pollfd pfd{extra_, POLLIN, 0};
      if (::poll(&pfd, 1, int(left.count())) <= 0) continue;
      char buffer[64];
      ssize_t n = ::read(extra_, buffer, sizeof(buffer));
      if (n <= 0) return std::nullopt;
      text.append(buffer, size_t(n));
    }
    return text.substr(0, text.find('\n'));
  }

  // SIGTERM, then the exit code (128 + signal when killed; -1 if it did not exit in time).
  int terminate(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    if (running()) ::kill(pid_, SIGTERM);
    return wait(timeout);
  }
  int wait(std::chrono::milliseconds timeout) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (running()) {
      if (std::chrono::steady_clock::now() > deadline) return -1;
      readSome(std::chrono::milliseconds(20));
    }
    while (readSome(std::chrono::milliseconds(0))) {
    }
    return exit_code_ ? *exit_code_ : -1;
  }

  // Resident memory in KiB (VmRSS), 0 when unknown.
  long rssKiB() const {
    std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
    return 0;
  }
  // The descriptors open at this instant, transient ones included (a file a driver or layer
  // thread opens for a moment); to compare counts use settledOpenFds.
  size_t openFds() const {
    std::error_code ec;
    size_t n = 0;
    for (std::filesystem::directory_iterator it("/proc/" + std::to_string(pid_) + "/fd", ec), end; !ec && it != end;
         it.increment(ec))
      ++n;
    return n;
  }
  // The descriptors that stay open: the smallest of `samples` counts taken `interval` apart. A
  // descriptor open only for a moment is missing from some sample, a leaked one from none, so a
  // leak still raises the result while a transient descriptor cannot.
  size_t settledOpenFds(int samples = 20, std::chrono::milliseconds interval = std::chrono::milliseconds(5)) {
    size_t least = openFds();
    for (int i = 1; i < samples; ++i) {
      ::poll(nullptr, 0, int(interval.count()));  // a sleep
      least = std::min(least, openFds());
    }
    return least;
  }

 private:
  bool readSome(std::chrono::milliseconds timeout) {
    pollfd pfd{out_, POLLIN, 0};
    if (out_ < 0 || ::poll(&pfd, 1, int(timeout.count())) <= 0) return false;
    char buffer[8192];
    ssize_t n = ::read(out_, buffer, sizeof(buffer));
    if (n <= 0) return false;
    output_.append(buffer, size_t(n));
    return true;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  int extra_ = -1;
  std::optional<int> exit_code_;
  std::string output_;
  size_t scan_ = 0;
};

}  // namespace tf::test
