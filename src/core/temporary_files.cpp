// A fixed table of paths, so the signal handler needs neither locks nor allocation: a slot is
// claimed with an atomic exchange, filled, then published; the handler unlinks published slots.
#include "core/temporary_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>

namespace tf {

namespace {

constexpr int kSlots = 64;  // files in progress at once: a few writes plus one scratch file per texture

enum SlotState : int { kFree = 0, kFilling = 1, kPublished = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  bool flat_folder = false;
  char path[PATH_MAX];
};

// Empties and removes a folder of files with system calls alone (getdents64, unlinkat, rmdir):
// nothing here allocates or locks, so a signal handler may call it.
void removeFlatFolder(const char* path) {
  int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buffer[4096];
    for (;;) {
      long n = ::syscall(SYS_getdents64, fd, buffer, sizeof(buffer));
      if (n <= 0) break;
      for (long offset = 0; offset < n;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + offset);
        const char* name = entry->d_name;
        if (!(name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0)))) ::unlinkat(fd, name, 0);
        offset += entry->d_reclen;
      }
    }
    ::close(fd);
  }
  ::rmdir(path);
}

Slot g_slots[kSlots];

void onFatalSignal(int signal_number) {
  removeTemporaryFiles();
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  sigaction(signal_number, &action, nullptr);
  raise(signal_number);  // delivered when this handler returns: the process dies of it
}

}  // namespace

void installTemporaryFileCleanup() {
  struct sigaction action {};
  action.sa_handler = onFatalSignal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, s);  // one cleanup at a time
  action.sa_flags = 0;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;  // started with it ignored (nohup): keep it so
    sigaction(s, &action, nullptr);
  }
}

void removeTemporaryFiles() {
  for (Slot& slot : g_slots)
    if (slot.state.load(std::memory_order_acquire) == kPublished) {
      if (slot.flat_folder)
        removeFlatFolder(slot.path);
      else
        ::unlink(slot.path);
    }
}

TemporaryFileRegistration::TemporaryFileRegistration(const std::filesystem::path& path, bool flat_folder) {
  const std::string& text = path.native();
  if (text.size() >= PATH_MAX) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling, std::memory_order_acq_rel)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].flat_folder = flat_folder;
    g_slots[i].state.store(kPublished, std::memory_order_release);
    slot_ = i;
    return;
  }
}

TemporaryFileRegistration::~TemporaryFileRegistration() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree, std::memory_order_release);
}

}  // namespace tf
