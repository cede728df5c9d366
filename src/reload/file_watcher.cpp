// inotify directory watches with coalescing of event bursts.
#include "reload/file_watcher.h"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/errors.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

// Written in place (close after write), renamed into place or away, deleted. IN_CREATE only
// matters for folders: a new file's content arrives with its IN_CLOSE_WRITE.
constexpr uint32_t kEvents = IN_CLOSE_WRITE | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE | IN_ONLYDIR;

std::runtime_error systemError(const std::string& what) {
  return std::runtime_error("inotify: " + what + ": " + std::strerror(errno));
}

fs::path canonicalDir(const fs::path& dir) {
  std::error_code ec;
  fs::path canonical = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(canonical, ec)) throw InputError(dir.string() + ": not a directory");
  return canonical;
}

}  // namespace

FileWatcher::FileWatcher(std::chrono::milliseconds settle)
    : settle_(settle), max_hold_(std::max(settle * 10, std::chrono::milliseconds(500))) {
  fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) throw systemError("inotify_init1");
}

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) ::close(fd_);
}

void FileWatcher::addWatch(const fs::path& dir, bool recursive, const std::string& file) {
  int wd = inotify_add_watch(fd_, dir.c_str(), kEvents);
  if (wd < 0) throw systemError("cannot watch " + dir.string());
  WatchedDir& watched = dirs_[wd];  // the same folder added twice gives the same descriptor
  watched.path = dir;
  watched.recursive = watched.recursive || recursive;
  if (!file.empty()) watched.files.insert(file);
}

void FileWatcher::addTree(const fs::path& dir) {
  addWatch(dir, true, "");
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec)) addWatch(it->path(), true, "");
}

void FileWatcher::addRoot(const fs::path& dir, bool recursive, const std::string& file) {
  auto it = std::find_if(roots_.begin(), roots_.end(), [&](const Root& r) { return r.path == dir; });
  if (it == roots_.end()) it = roots_.insert(roots_.end(), Root{dir, false, {}});
  it->recursive = it->recursive || recursive;
  if (!file.empty()) it->files.insert(file);
  // The parent, for the folder's own removal and return (nothing in it is reported).
  if (dir.has_parent_path() && dir.parent_path() != dir) {
    int wd = inotify_add_watch(fd_, dir.parent_path().c_str(), kEvents);
    if (wd >= 0 && !dirs_.count(wd)) dirs_[wd].path = dir.parent_path();
  }
}

void FileWatcher::forget(const fs::path& dir) {
  for (auto it = dirs_.begin(); it != dirs_.end();) {
    auto rel = it->second.path.lexically_relative(dir);
    if (!rel.empty() && *rel.begin() != "..") {
      inotify_rm_watch(fd_, it->first);
      it = dirs_.erase(it);
    } else {
      ++it;
    }
  }
}

bool FileWatcher::isWatched(const fs::path& dir) const {
  return std::any_of(dirs_.begin(), dirs_.end(), [&](const auto& entry) { return entry.second.path == dir; });
}

void FileWatcher::rearm(const fs::path& dir) {
  for (const Root& root : roots_) {
    if (root.path != dir) continue;
    std::error_code ec;
    if (root.recursive) {
      addTree(dir);
      for (fs::recursive_directory_iterator f(dir, ec), end; !ec && f != end; f.increment(ec))
        if (f->is_regular_file(ec)) markChanged(f->path());
    }
    for (const auto& name : root.files) {
      addWatch(dir, false, name);
      if (fs::exists(dir / name, ec)) markChanged(dir / name);
    }
  }
}

void FileWatcher::watchTree(const fs::path& dir) {
  fs::path canonical = canonicalDir(dir);
  addTree(canonical);
  addRoot(canonical, true, "");
}

void FileWatcher::watchFile(const fs::path& file) {
  fs::path absolute = fs::absolute(file);
  fs::path dir = canonicalDir(absolute.parent_path());
  addWatch(dir, false, absolute.filename().string());
  addRoot(dir, false, absolute.filename().string());
}

bool FileWatcher::readEvents() {
  alignas(inotify_event) char buffer[16 * 1024];
  bool any = false;
  for (;;) {
    ssize_t n = ::read(fd_, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) return any;
    if (n < 0) throw systemError("read");
    if (n == 0) return any;
    for (ssize_t offset = 0; offset < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + offset);
      offset += sizeof(inotify_event) + event->len;
      any = true;
      if (event->mask & IN_Q_OVERFLOW) {
        // Events were lost: report everything watched as changed.
        for (const auto& [wd, dir] : dirs_) {
          std::error_code ec;
          if (dir.recursive) {
            for (fs::directory_iterator it(dir.path, ec), end; !ec && it != end; it.increment(ec))
              if (it->is_regular_file(ec)) markChanged(it->path());
          } else {
            for (const auto& name : dir.files) markChanged(dir.path / name);
          }
        }
        continue;
      }
      auto it = dirs_.find(event->wd);
      if (it == dirs_.end()) continue;
      if (event->mask & IN_IGNORED) {  // the folder itself went away
        dirs_.erase(it);
        continue;
      }
      if (event->len == 0) continue;
      const WatchedDir& dir = it->second;
      std::string name = event->name;
      fs::path path = dir.path / name;
      if (event->mask & IN_ISDIR) {
        if (event->mask & (IN_MOVED_FROM | IN_DELETE)) forget(path);  // a moved folder keeps its watch
        if ((event->mask & (IN_CREATE | IN_MOVED_TO)) && !isWatched(path)) rearm(path);
        if (dir.recursive && (event->mask & (IN_CREATE | IN_MOVED_TO))) {
          std::error_code ec;
          addTree(path);
          for (fs::recursive_directory_iterator f(path, ec), end; !ec && f != end; f.increment(ec))
            if (f->is_regular_file(ec)) markChanged(f->path());
        }
        continue;
      }
      if (event->mask & IN_CREATE) continue;
      if (dir.recursive || dir.files.count(name)) markChanged(path);
    }
  }
}

void FileWatcher::markChanged(const fs::path& path) {
  const auto now = std::chrono::steady_clock::now();
  if (pending_.empty()) first_pending_ = now;
  pending_.insert(path);
  last_event_ = now;
}

std::vector<fs::path> FileWatcher::poll(std::chrono::milliseconds timeout) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + timeout;
  for (;;) {
    readEvents();
    auto now = clock::now();
    // Settled, or held back for max_hold_ by writes that go on (a file rewritten 100 times a
    // second): report what is pending now rather than wait for the writes to stop.
    if (!pending_.empty() && (now - last_event_ >= settle_ || now - first_pending_ >= max_hold_)) {
      std::vector<fs::path> changed(pending_.begin(), pending_.end());
      pending_.clear();
      return changed;
    }
    if (now >= deadline) return {};  // unsettled changes stay pending for the next call
    auto until = pending_.empty() ? deadline : std::min({deadline, last_event_ + settle_, first_pending_ + max_hold_});
    auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count() + 1;
    pollfd pfd{fd_, POLLIN, 0};
    if (::poll(&pfd, 1, int(std::max<long long>(wait, 0))) < 0) {
      if (errno == EINTR) return {};  // a signal: let the caller look at why
      throw systemError("poll");
    }
  }
}

}  // namespace tf
