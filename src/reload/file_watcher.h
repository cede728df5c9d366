// Change notification for hot reload, with inotify on directories (not files): an editor that
// saves by writing a temporary file and renaming it over the original replaces the inode, which
// a watch on the file itself would lose, while the directory sees IN_MOVED_TO with the name.
// Bursts of events (one save is often several) are coalesced until the folder has been quiet
// for a settle time.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace tf {

class FileWatcher {
 public:
  explicit FileWatcher(std::chrono::milliseconds settle = std::chrono::milliseconds(50));
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Watches `dir` and every folder below it, including folders created later. Throws InputError
  // if `dir` is not a directory.
  void watchTree(const std::filesystem::path& dir);
  // Watches one file (through its folder, so rename-saves are seen). The file need not exist yet.
  void watchFile(const std::filesystem::path& file);

  // Waits up to `timeout` for changes and returns the files (canonical absolute paths, sorted)
  // that were written, created, renamed into place or deleted, once no event has come for the
  // settle time, or once the first of them has waited max(10 x settle, 500 ms) while events for
  // watched files go on. Events for files nobody watches (a log written beside the scene) never
  // hold a change back. Returns an empty list when nothing settled within the timeout.
  std::vector<std::filesystem::path> poll(std::chrono::milliseconds timeout);

  // The inotify descriptor (to wait on it together with other descriptors).
  int fd() const { return fd_; }

 private:
  struct WatchedDir {
    std::filesystem::path path;
    bool recursive = false;
    std::set<std::string> files;  // for a non-recursive watch: the only names of interest
  };
  // A folder watchTree or watchFile was asked for. Its parent is watched as well, so that when
  // the folder is removed and made again (a checkout, `rm -r` and a copy) the watch is re-armed
  // and what the new folder holds is reported as changed.
  struct Root {
    std::filesystem::path path;
    bool recursive = false;
    std::set<std::string> files;
  };
  void addWatch(const std::filesystem::path& dir, bool recursive, const std::string& file);
  void addTree(const std::filesystem::path& dir);
  void addRoot(const std::filesystem::path& dir, bool recursive, const std::string& file);
  void rearm(const std::filesystem::path& dir);   // a folder appeared: re-watch the roots it is
  void forget(const std::filesystem::path& dir);  // a folder went away: drop it and those below
  bool isWatched(const std::filesystem::path& dir) const;
  bool readEvents();                                    // false when nothing was there to read
  void markChanged(const std::filesystem::path& path);  // pending, and the settle clock restarts

  int fd_ = -1;
  std::chrono::milliseconds settle_;
  std::chrono::milliseconds max_hold_;  // the longest a pending change waits for writes to stop
  std::map<int, WatchedDir> dirs_;      // by inotify watch descriptor
  std::vector<Root> roots_;
  std::set<std::filesystem::path> pending_;
  std::chrono::steady_clock::time_point last_event_{};     // the last event for a watched file
  std::chrono::steady_clock::time_point first_pending_{};  // when pending_ last became non-empty
};

}  // namespace tf
