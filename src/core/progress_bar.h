// A one-line progress bar for long runs (the benchmark's ground truth), redrawn in place with
// '\r'. Give it a stream only when that stream is a terminal (see progressStreamOrNull).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <ostream>
#include <string>

namespace tf {

// std::cerr when standard error is a terminal, else nullptr (no bar in logs and pipes).
inline std::ostream* progressStreamOrNull() { return ::isatty(STDERR_FILENO) ? &std::cerr : nullptr; }

class ProgressBar {
 public:
  ProgressBar(std::ostream* out, std::string label, uint64_t total)
      : out_(out), label_(std::move(label)), total_(total ? total : 1) {
    update(0);
  }
  ~ProgressBar() {
    if (out_) *out_ << "\n" << std::flush;
  }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(uint64_t done) {
    if (!out_) return;
    constexpr int kWidth = 30;
    int filled = int(kWidth * double(done) / double(total_));
    std::string bar(size_t(filled), '#');
    bar.resize(kWidth, '.');
    char tail[64];
    std::snprintf(tail, sizeof(tail), "] %3d%% (%llu/%llu)", int(100.0 * double(done) / double(total_)),
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_));
    *out_ << "\r" << label_ << " [" << bar << tail << std::flush;
  }

 private:
  std::ostream* out_;
  std::string label_;
  uint64_t total_;
};

}  // namespace tf
