// No data lost (issue 15, docs/hardening-data.md): on a full disk every writer fails with exit 4
// and one line naming the file, keeps the previous file and leaves no temporary, and mips fails
// instead of hanging (the full disk: a small tmpfs filled to the last page as root, else a file
// size limit, RLIMIT_FSIZE with SIGXFSZ ignored); scene names cannot lead outside the output or
// golden folder nor collide; symbolic links, devices and pipes are written through or into, never
// replaced; SIGINT/SIGTERM leave no hidden temporary or scratch file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <future>
#include <map>
#include <set>

#include "child_process.h"
#include "core/errors.h"
#include "core/output_error.h"
#include "core/temporary_files.h"
#include "eval/image_writer.h"
#include "eval/mip_chain_writer.h"
#include "test_util.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

// 256x256 noise: its PNG (tens of KB) does not fit in a 1 KB file size limit.
const char* kNoiseScene = R"({
  "image": {"width": 256, "height": 256},
  "camera": {"position": [0, 0, 2.2], "target": [0, 0, 0]},
  "textures": {"t": {"type": "procedural", "pattern": "noise", "size": [128, 128], "seed": SEED}},
  "objects": [{"shape": "quad", "texture": "t"}],
  "filters": ["hw-nearest", "hw-bilinear"]
})";

std::string noiseScene(int seed) {
  std::string text = kNoiseScene;
  text.replace(text.find("SEED"), 4, std::to_string(seed));
  return text;
}

// A folder whose file system is full once fill() has run: an 8 MiB tmpfs mounted on it when
// this process may mount, else commands run under a 1 KiB file size limit.
class FullFolder {
 public:
  explicit FullFolder(fs::path dir) : dir_(std::move(dir)) {
    fs::create_directories(dir_);
    // TEXFILTER_TEST_NO_TMPFS=1 exercises the file size limit where mounting works too.
    mounted_ = std::getenv("TEXFILTER_TEST_NO_TMPFS") == nullptr &&
               ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, "size=8m") == 0;
  }
  ~FullFolder() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  const fs::path& path() const { return dir_; }
  bool mounted() const { return mounted_; }

  // Takes every free byte (tmpfs); nothing to do under a file size limit.
  void fill() {
    if (!mounted_) return;
    std::ofstream filler(dir_ / "filler", std::ios::binary);
    std::string chunk(4096, 'f');
    while (filler.write(chunk.data(), std::streamsize(chunk.size()))) filler.flush();
  }
  // Shell words before a command that makes it see the full disk.
  std::string shellPrefix() const { return mounted_ ? "" : "trap '' XFSZ; ulimit -f 1; "; }
  // While it lives, this process's regular files cannot grow past 1 KiB when there is no tmpfs
  // (the soft limit only, so it can be lifted again; SIGXFSZ ignored meanwhile).
  class SizeLimit {
   public:
    explicit SizeLimit(bool active) : active_(active) {
      if (!active_) return;
      old_handler_ = ::signal(SIGXFSZ, SIG_IGN);
      ::getrlimit(RLIMIT_FSIZE, &old_);
      rlimit limit{1024, old_.rlim_max};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~SizeLimit() {
      if (!active_) return;
      ::setrlimit(RLIMIT_FSIZE, &old_);
      ::signal(SIGXFSZ, old_handler_);
    }

   private:
    bool active_;
    rlimit old_{};
    sighandler_t old_handler_ = SIG_DFL;
  };
  SizeLimit limitThisProcess() const { return SizeLimit(!mounted_); }
  // Names in the folder other than the filler (hidden temporaries included).
  std::set<std::string> names() const {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename() != "filler") out.insert(e.path().filename().string());
    return out;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// Runs `body` on a thread and returns what it returns; a body still running after `timeout` (a
// writer that hangs) ends the whole test process with a message, since a thread cannot be killed.
std::string runWithDeadline(const std::function<std::string()>& body, std::chrono::seconds timeout,
                            const std::string& what) {
  auto task = std::async(std::launch::async, body);
  if (task.wait_for(timeout) != std::future_status::ready) {
    std::fprintf(stderr, "FAILED: %s did not return within %lld s\n", what.c_str(), (long long)timeout.count());
    std::_Exit(1);
  }
  return task.get();
}

// The contents of every file in `dir` but the filler.
std::map<std::string, std::string> contents(const FullFolder& folder) {
  std::map<std::string, std::string> out;
  for (const auto& name : folder.names()) out[name] = readFile(folder.path() / name);
  return out;
}

TEST(DataSafety, EveryWriterOnAFullDiskThrowsOutputErrorKeepsThePreviousFileAndLeavesNoTemporary) {
  TempDir dir;
  FullFolder full(dir / "full");
  std::vector<float> rgba(size_t(128) * 128 * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = float((i * 2654435761u) % 1000) / 1000.0f;  // incompressible
  TexelImage level;
  level.width = level.height = 128;
  level.depth = 1;
  level.format = TexelFormat::Rgba32F;
  level.bytes.resize(rgba.size() * 4);
  std::memcpy(level.bytes.data(), rgba.data(), level.bytes.size());
  std::vector<TexelImage> chain{level};
  for (uint32_t size = 64; size >= 1; size /= 2) {
    TexelImage next = level;
    next.width = next.height = size;
    next.bytes.resize(size_t(size) * size * 16);
    chain.push_back(next);
  }
  const std::map<std::string, std::function<void(const fs::path&)>> writers = {
      {"image.png", [&](const fs::path& p) { writePngSrgb(p, 128, 128, rgba); }},
      {"image.exr", [&](const fs::path& p) { writeExrLinear(p, 128, 128, rgba); }},
      {"image.tif",
       [&](const fs::path& p) {
         writeImageAtomically(p, OIIO::ImageSpec(128, 128, 4, OIIO::TypeDesc::FLOAT), OIIO::TypeDesc::FLOAT,
                              rgba.data());
       }},
      {"report.json", [&](const fs::path& p) { writeTextAtomically(p, std::string(200000, 'j')); }},
      {"report.md", [&](const fs::path& p) { writeTextAtomically(p, std::string(200000, 'm')); }},
      {"chain.exr", [&](const fs::path& p) { writeMipChainFile(p, chain, ColorSpace::Linear); }},
      {"chain-uncompressed.exr", [&](const fs::path& p) { writeMipChainFile(p, chain, ColorSpace::Linear, true); }},
      {"chain.tif", [&](const fs::path& p) { writeMipChainFile(p, chain, ColorSpace::Linear); }},
  };
  // The previous files: small, so they fit before the disk is filled.
  for (const auto& [name, write] : writers) std::ofstream(full.path() / name) << "previous " << name;
  const auto before = contents(full);
  full.fill();
  for (const auto& [name, write] : writers) {
    const fs::path target = full.path() / name;
    std::string result = runWithDeadline(
        [&]() -> std::string {
          auto limit = full.limitThisProcess();
          try {
            write(target);
          } catch (const OutputError& e) {
            std::string message = e.what();
            if (message.find('\n') != std::string::npos) return "a message of several lines: " + message;
            if (message.find(target.string()) == std::string::npos)
              return "the message does not name the file: " + message;
            return "";
          }
          return "no OutputError";
        },
        std::chrono::seconds(60), "writing " + name);
    EXPECT_EQ(result, "") << name;
  }
  EXPECT_EQ(contents(full), before) << "a previous file changed, or a temporary stayed";
}

TEST(DataSafety, RenderOnAFullDiskExits4AndKeepsTheImages) {
  TempDir dir;
  FullFolder full(dir / "out");
  auto scene = dir.write("noise.json", noiseScene(1));
  auto first = runCli("render " + quoted(scene) + " --exr -o " + quoted(full.path()));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto before = contents(full);
  ASSERT_EQ(before.size(), 4u);
  dir.write("noise.json", noiseScene(2));
  full.fill();
  auto second =
      runShell(full.shellPrefix() + TEXFILTER_CLI + " render " + quoted(scene) + " --exr -o " + quoted(full.path()));
  EXPECT_EQ(second.exit_code, kExitWriteFailed) << second.output;
  EXPECT_EQ(lineCount(second.output), 1u) << second.output;
  EXPECT_NE(second.output.find("texfilter: " + (full.path() / "noise-hw-nearest.png").string()), std::string::npos)
      << second.output;
  EXPECT_EQ(contents(full), before) << "an image changed, or a temporary stayed";
}

TEST(DataSafety, CheckUpdateOnAFullDiskExits4ApprovesNothingAndKeepsTheGoldens) {
  TempDir dir;
  FullFolder golden(dir / "golden");
  auto scene = dir.write("noise.json", noiseScene(1));
  auto first =
      runCli("check " + quoted(scene) + " --update --golden " + quoted(golden.path()) + " -o " + quoted(dir / "check"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const fs::path folder = golden.path() / "noise";
  const std::string nearest = readFile(folder / "hw-nearest.png");
  ASSERT_FALSE(nearest.empty());
  dir.write("noise.json", noiseScene(2));
  golden.fill();
  auto second = runShell(golden.shellPrefix() + TEXFILTER_CLI + " check " + quoted(scene) + " --update --golden " +
                         quoted(golden.path()) + " -o " + quoted(dir / "check"));
  EXPECT_EQ(second.exit_code, kExitWriteFailed) << second.output;
  EXPECT_EQ(second.output.find("approved"), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("texfilter: " + (folder / "hw-nearest.png").string()), std::string::npos)
      << second.output;
  EXPECT_EQ(readFile(folder / "hw-nearest.png"), nearest);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"hw-bilinear.png", "hw-nearest.png", "tolerance.json"}));
}

TEST(DataSafety, MipsOfATiledExrOnAFullDiskFailsInsteadOfHanging) {
  TempDir dir;
  FullFolder full(dir / "out");
  // A noisy 512x512 PNG (about 1 MB as float EXR levels), from a render.
  auto scene = dir.write("noise.json", noiseScene(3));
  auto made = runCli("render " + quoted(scene) + " -o " + quoted(dir / "images"));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const fs::path image = dir / "images" / "noise-hw-bilinear.png";
  std::ofstream(full.path() / "chain.exr") << "previous";
  full.fill();
  // `timeout` turns a hang into exit 124 instead of a stuck test.
  auto r = runShell(full.shellPrefix() + "timeout 60 " + TEXFILTER_CLI + " mips " + quoted(image) + " -o " +
                    quoted(full.path() / "chain.exr"));
  EXPECT_EQ(r.exit_code, kExitWriteFailed) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_EQ(readFile(full.path() / "chain.exr"), "previous");
  EXPECT_EQ(full.names(), (std::set<std::string>{"chain.exr"}));
}

// A small scene of the given modes (a 32x32 checkerboard quad).
std::string smallScene(const std::string& filters) {
  return R"({"image": {"width": 32, "height": 32}, "textures": {"t": {"type": "procedural", "pattern": "checkerboard",
    "size": [16, 16]}}, "objects": [{"shape": "quad", "texture": "t"}], "filters": [)" +
         filters + "]}";
}

std::set<std::string> namesIn(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

void writeSomePng(const fs::path& path) {
  fs::create_directories(path.parent_path());
  writePngRgba8(path, 4, 4, std::vector<uint8_t>(64, 200));
}

TEST(DataSafety, CheckRefusesScenesNamedDotOrDotDotAndWritesOrRemovesNothingOutsideTheGoldenFolder) {
  TempDir dir;
  const fs::path golden = dir / "parent" / "golden";
  writeSomePng(dir / "parent" / "holiday.png");       // beside --golden: not texfilter's
  writeSomePng(golden / "other" / "hw-nearest.png");  // another scene's golden
  writeSomePng(golden / "hw-bilinear.png");           // a PNG directly in --golden
  const auto parent_before = namesIn(dir / "parent");
  const auto golden_before = namesIn(golden);
  // "...json" is named ".." (GOLDEN/.. is the parent), "..json" is named "." (GOLDEN itself).
  for (const std::string file : {"...json", "..json"}) {
    auto scene = dir.write("scenes/" + file, smallScene(R"("hw-nearest")"));
    auto r = runCli("check " + quoted(scene) + " --update --golden " + quoted(golden) + " -o " + quoted(dir / "check"));
    EXPECT_EQ(r.exit_code, kExitBadInput) << file << ": " << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << r.output;
    EXPECT_NE(r.output.find(scene.string()), std::string::npos) << r.output;
    EXPECT_EQ(namesIn(dir / "parent"), parent_before) << file;
    EXPECT_EQ(namesIn(golden), golden_before) << file;
    EXPECT_TRUE(fs::exists(dir / "parent" / "holiday.png"));
  }
}

TEST(DataSafety, CheckUpdateRemovesOnlyGoldensOfModesItNoLongerRenders) {
  TempDir dir;
  const fs::path folder = dir / "golden" / "board";
  writeSomePng(folder / "hw-trilinear.png");  // a golden of a mode the scene no longer lists
  writeSomePng(folder / "notes.png");         // not a mode: the user's
  writeSomePng(folder / "HW-NEAREST.png");    // not a mode's canonical name
  std::ofstream(folder / "readme.txt") << "mine";
  auto scene = dir.write("board.json", smallScene(R"("hw-nearest")"));
  auto r = runCli("check " + quoted(scene) + " --update --golden " + quoted(dir / "golden") + " -o " +
                  quoted(dir / "check") + " --size 32x32");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("removed 1 stale"), std::string::npos) << r.output;
  EXPECT_EQ(namesIn(folder),
            (std::set<std::string>{"HW-NEAREST.png", "hw-nearest.png", "notes.png", "readme.txt", "tolerance.json"}));
  // And a plain check neither compares nor calls stale what is not a golden.
  auto again =
      runCli("check " + quoted(scene) + " --golden " + quoted(dir / "golden") + " -o " + quoted(dir / "check"));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find("STALE"), std::string::npos) << again.output;
}

TEST(DataSafety, ScenesWithTheSameNameAreRefusedNamingBothFiles) {
  TempDir dir;
  auto a = dir.write("a/x.json", smallScene(R"("hw-nearest", "trilinear")"));
  auto b = dir.write("b/x.json", smallScene(R"("hw-nearest", "trilinear")"));
  const std::string both = quoted(a) + " " + quoted(b);
  const std::map<std::string, std::string> commands = {
      {"render", "render " + both + " -o " + quoted(dir / "out")},
      {"check", "check " + both + " --update --golden " + quoted(dir / "golden") + " -o " + quoted(dir / "out")},
      {"compare", "compare " + both + " -o " + quoted(dir / "out")},
      {"bench", "bench " + both + " --runs 1 -o " + quoted(dir / "out")},
  };
  for (const auto& [name, args] : commands) {
    auto r = runCli(args);
    EXPECT_EQ(r.exit_code, kExitBadInput) << name << ": " << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << name << ": " << r.output;
    EXPECT_NE(r.output.find(a.string()), std::string::npos) << name << ": " << r.output;
    EXPECT_NE(r.output.find(b.string()), std::string::npos) << name << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << name;
    EXPECT_FALSE(fs::exists(dir / "golden")) << name;
  }
}

TEST(DataSafety, WritingThroughASymbolicLinkReplacesItsTargetAndKeepsTheLink) {
  TempDir dir;
  std::ofstream(dir / "real.json") << "old";
  fs::create_symlink("real.json", dir / "link.json");
  writeTextAtomically(dir / "link.json", "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(readFile(dir / "real.json"), "new");
  EXPECT_EQ(namesIn(dir.path()), (std::set<std::string>{"link.json", "real.json"}));
  // A link to nothing is refused (exit 2) and stays as it was.
  fs::create_symlink("missing.json", dir / "dangling.json");
  EXPECT_THROW(writeTextAtomically(dir / "dangling.json", "x"), InputError);
  EXPECT_TRUE(fs::is_symlink(dir / "dangling.json"));
  EXPECT_FALSE(fs::exists(dir / "missing.json"));
  // A folder is no output file either.
  fs::create_directories(dir / "folder.json");
  EXPECT_THROW(writeTextAtomically(dir / "folder.json", "x"), InputError);
  EXPECT_TRUE(fs::is_directory(dir / "folder.json"));
}

TEST(DataSafety, APipeIsWrittenIntoNotReplacedAndOneWithoutAReaderFailsAtOnce) {
  TempDir dir;
  const fs::path fifo = dir / "pipe.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No reader: an error, not a write that blocks for ever.
  EXPECT_THROW(writeTextAtomically(fifo, "nobody reads this"), OutputError);
  // A reader (opened without waiting for a writer); the pipe holds the few bytes until read.
  int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  EXPECT_NO_THROW(writeTextAtomically(fifo, "through the pipe"));
  char buffer[64] = {};
  ssize_t n = ::read(reader, buffer, sizeof(buffer) - 1);
  ::close(reader);
  EXPECT_EQ(std::string(buffer, n > 0 ? size_t(n) : 0), "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(namesIn(dir.path()), (std::set<std::string>{"pipe.json"}));
}

TEST(DataSafety, JsonToACharacterDeviceIsWrittenIntoAndTheDeviceNodeStays) {
  TempDir dir;
  auto scene = dir.write("board.json", smallScene(R"("hw-nearest")"));
  const std::string check = "check " + quoted(scene) + " --update --golden " + quoted(dir / "golden") + " -o " +
                            quoted(dir / "check") + " --json ";
  // Private copies of /dev/null and /dev/full (root only), so a regression cannot replace the real ones.
  const fs::path null_device = dir / "null";
  const fs::path full_device = dir / "full";
  if (::mknod(null_device.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 ||
      ::mknod(full_device.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
    GTEST_SKIP() << "mknod is not allowed here (not root): no private device nodes to write into";
  auto r = runCli(check + quoted(null_device));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_character_file(null_device));
  // A device whose write fails (/dev/full: ENOSPC) is exit 4, and stays a device.
  r = runCli(check + quoted(full_device));
  EXPECT_EQ(r.exit_code, kExitWriteFailed) << r.output;
  EXPECT_NE(r.output.find("texfilter: " + full_device.string() + ": cannot write the file (write): No space left"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_character_file(full_device));
  EXPECT_EQ(namesIn(dir.path()), (std::set<std::string>{"board.json", "check", "full", "golden", "null"}));
}

TEST(DataSafety, SigtermRemovesRegisteredTemporariesAndTheProcessDiesOfIt) {
  TempDir dir;
  const fs::path partial = dir / ".image.partial-1.png";
  const fs::path finished = dir / "image.png";
  for (int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      installTemporaryFileCleanup();
      std::ofstream(partial) << "half";
      std::ofstream(finished) << "whole";
      TemporaryFileRegistration registered(partial);
      { TemporaryFileRegistration done(finished); }  // unregistered again: a finished file stays
      ::kill(::getpid(), signal_number);
      ::_exit(0);  // not reached: the handler dies of the signal
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << "status " << status;
    EXPECT_FALSE(fs::exists(partial)) << "signal " << signal_number;
    EXPECT_EQ(readFile(finished), "whole") << "signal " << signal_number;
  }
}

TEST(DataSafety, BenchStoppedBySigintOrSigtermLeavesNoScratchFile) {
  TempDir dir;
  auto scene = dir.write("board.json", R"({
    "image": {"width": 192, "height": 128},
    "camera": {"position": [0, 0.5, 4], "target": [0, 0, -4], "fov_y": 60, "near": 0.05},
    "textures": {"checker": {"pattern": "checkerboard", "size": [1024, 1024], "cells": 8}},
    "objects": [{"shape": "plane", "texture": "checker", "transform": {"scale": [20, 1, 20]}, "uv_scale": [20, 20]}],
    "filters": ["hw-trilinear", "trilinear"],
    "bench": {"max_rmse": {"default": 0.5}}})");
  for (int signal_number : {SIGINT, SIGTERM}) {
    const fs::path out = dir / ("out-" + std::to_string(signal_number));
    ChildProcess bench({TEXFILTER_CLI, "bench", scene.string(), "--runs", "50", "-o", out.string()},
                       {"TEXFILTER_VALIDATE=1", "LP_NUM_THREADS=2"});
    ASSERT_TRUE(bench.started());
    // The OpenImageIO peer's mip chain (an uncompressed float EXR) lives while the peer filters.
    bool seen = false;
    for (int i = 0; i < 12000 && !seen && bench.running(); ++i) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(out, ec))
        if (e.path().filename().string().rfind(".oiio-peer-", 0) == 0) seen = true;
      if (!seen) ::usleep(5000);
    }
    ASSERT_TRUE(seen) << "the peer's scratch file never appeared: " << bench.output();
    ::kill(bench.pid(), signal_number);
    EXPECT_EQ(bench.wait(std::chrono::seconds(30)), 128 + signal_number) << bench.output();
    std::set<std::string> hidden;
    for (const auto& name : namesIn(out))
      if (name[0] == '.') hidden.insert(name);
    EXPECT_TRUE(hidden.empty()) << "left behind: " << *hidden.begin();
  }
}

}  // namespace
}  // namespace tf::test
