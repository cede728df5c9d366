// Small helpers for tests: a temporary folder removed at the end, files written into it, and
// running the texfilter command line with its exit code and output.
#pragma once

#include <grp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

namespace tf::test {

// A path in single quotes for a shell command line (the tests' paths hold no quote).
inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// The number of lines of `text` (its newlines).
inline size_t lineCount(const std::string& text) { return size_t(std::count(text.begin(), text.end(), '\n')); }

inline nlohmann::json readJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("texfilter-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// The bytes of a file; empty when it cannot be read.
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A file the fuzzer found (tests/data/fuzz/image/NAME), without the first byte, which picked the
// extension.
inline std::string fuzzedImage(const std::string& name) {
  std::string data = readFile(std::filesystem::path(TEXFILTER_TEST_DATA) / "fuzz/image" / name);
  return data.empty() ? data : data.substr(1);
}

// Runs `body` as the unprivileged user nobody (uid/gid 65534) in a child process when this one is
// root, since root passes every permission check; directly otherwise. Returns what `body` returns
// ("" for success, else what went wrong), or why the child could not run it.
// An image file's pixels as 8-bit values (all channels), empty when it cannot be read: what a
// comparison of renders should look at (the files also carry metadata such as the scene's name).
inline std::vector<uint8_t> readPixels(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return {};
  const auto& spec = in->spec();
  std::vector<uint8_t> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data())) return {};
  return pixels;
}

inline std::string runUnprivileged(const std::function<std::string()>& body) {
  if (::geteuid() != 0) return body();
  int fds[2];
  if (::pipe(fds) != 0) return "pipe failed";
  pid_t pid = ::fork();
  if (pid < 0) return "fork failed";
  if (pid == 0) {
    ::close(fds[0]);
    std::string result;
    if (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0) {
      result = "cannot become nobody";
    } else {
      try {
        result = body();
      } catch (const std::exception& e) {
        result = std::string("exception: ") + e.what();
      }
    }
    if (!result.empty() && ::write(fds[1], result.data(), result.size()) < 0) ::_exit(2);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string text;
  char buffer[1024];
  ssize_t n;
  while ((n = ::read(fds[0], buffer, sizeof(buffer))) > 0) text.append(buffer, size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) text += " (the child failed)";
  return text;
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, stdout and stderr together.
inline CommandResult runShell(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
  int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Runs `texfilter <args>` (args are passed to the shell as written).
inline CommandResult runCli(const std::string& args) {
  std::string command = TEXFILTER_CLI;  // appended in place: GCC 12 warns (wrongly) on literal + " " + args
  command += ' ';
  command += args;
  return runShell(command);
}

}  // namespace tf::test
