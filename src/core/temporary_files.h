// Files that exist only while a command works (a write's hidden temporary, the bench peer's scratch
// EXR): registered here so that SIGINT, SIGTERM or SIGHUP removes them before the process dies,
// instead of leaving hidden partial files of up to ~90 MB behind that pile up run after run.
#pragma once

#include <filesystem>

namespace tf {

// Installs the handlers that remove every registered file, then die of the same signal (the
// default action, so a shell sees 128 + the signal number: 130 for SIGINT, 143 for SIGTERM).
// watch and view install their own stop handlers over these (they finish cleanly instead).
void installTemporaryFileCleanup();

// Removes every registered file now (what the signal handler does); async-signal-safe.
void removeTemporaryFiles();

// Registers `path` while it lives; the destructor only unregisters (the owner removes the file
// on its normal path, or keeps it once it has been renamed into place).
class TemporaryFileRegistration {
 public:
  // `flat_folder`: `path` is a folder of files (no subfolders); the handler removes what is in it,
  // then the folder.
  explicit TemporaryFileRegistration(const std::filesystem::path& path, bool flat_folder = false);
  ~TemporaryFileRegistration();
  TemporaryFileRegistration(const TemporaryFileRegistration&) = delete;
  TemporaryFileRegistration& operator=(const TemporaryFileRegistration&) = delete;

 private:
  int slot_ = -1;  // -1: the table was full (the file is then only removed on the normal path)
};

}  // namespace tf
