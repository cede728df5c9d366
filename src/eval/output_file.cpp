// Checked write-then-rename of finished bytes, and OpenImageIO encoders writing into memory.
#include "eval/output_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>

#include "core/errors.h"
#include "core/output_error.h"
#include "core/temporary_files.h"
#include "eval/image_writer.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

// OpenImageIO joins several errors with newlines (libtiff adds one per call): one line.
std::string joinedLines(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
  return text.empty() ? "unknown error" : text;
}

[[noreturn]] void failWrite(const fs::path& path, const char* what, int error) {
  throw OutputError(path.string() + ": cannot write the file (" + what + "): " + std::strerror(error) +
                    "; the previous file, if any, is unchanged");
}

// Writes all of `data` to `fd`, retrying short writes and EINTR; false with errno set otherwise.
bool writeAll(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    ssize_t n = ::write(fd, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (n == 0) {
      errno = EIO;
      return false;
    }
    p += n;
    size -= size_t(n);
  }
  return true;
}

// A file in memory for encoders that write through OpenImageIO's IOProxy: unlike its IOVecOutput
// it can be read back too. Guarded by a mutex, as OpenEXR writes from its worker threads.
class MemoryFile final : public OIIO::Filesystem::IOProxy {
 public:
  MemoryFile() : IOProxy("", IOProxy::Write) {}
  const char* proxytype() const override { return "texfilter-memory"; }
  size_t read(void* buf, size_t size) override {
    size_t n = pread(buf, size, m_pos);
    m_pos += int64_t(n);
    return n;
  }
  size_t write(const void* buf, size_t size) override {
    size_t n = pwrite(buf, size, m_pos);
    m_pos += int64_t(n);
    return n;
  }
  size_t pread(void* buf, size_t size, int64_t offset) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (offset < 0 || size_t(offset) >= bytes_.size()) return 0;
    size_t n = std::min(size, bytes_.size() - size_t(offset));
    std::memcpy(buf, bytes_.data() + offset, n);
    return n;
  }
  size_t pwrite(const void* buf, size_t size, int64_t offset) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (offset < 0) return 0;
    if (bytes_.size() < size_t(offset) + size) bytes_.resize(size_t(offset) + size);
    std::memcpy(bytes_.data() + offset, buf, size);
    return size;
  }
  size_t size() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return bytes_.size();
  }
  std::vector<unsigned char> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(bytes_);
  }

 private:
  mutable std::mutex mutex_;
  std::vector<unsigned char> bytes_;
};

// Where the bytes go. A regular file (or none yet) is replaced by rename; through a symbolic
// link that is its target, so the link stays a link. A character device or a pipe (/dev/null,
// /dev/stdout, a FIFO) is written into: renaming onto it would replace the device node. Anything
// else (a folder, a block device, a socket, a link to nothing) is refused: exit 2.
struct OutputTarget {
  fs::path path;
  bool write_into = false;  // no temporary, no rename
};

OutputTarget resolveOutputTarget(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) failWrite(path, "examine the output path", errno);
    struct stat link {};
    if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
      throw InputError(path.string() + ": is a symbolic link to nothing (" + fs::read_symlink(path).string() +
                       "); texfilter writes through a link only to a file that exists");
    return {path, false};
  }
  if (S_ISREG(st.st_mode)) {
    std::error_code ec;
    fs::path real = fs::canonical(path, ec);
    return {ec ? path : real, false};
  }
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return {path, true};
  throw InputError(path.string() + ": is " +
                   (S_ISDIR(st.st_mode) ? "a folder" : "neither a regular file nor a character device or pipe") +
                   "; an output file must be a regular file (or /dev/null, a pipe)");
}

void writeInto(const fs::path& path, const void* data, size_t size) {
  // O_NONBLOCK: a FIFO with no reader fails (ENXIO) instead of blocking for ever.
  int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) failWrite(path, errno == ENXIO ? "no process reads this pipe" : "open", errno);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  if (!writeAll(fd, data, size)) {
    int error = errno;
    ::close(fd);
    failWrite(path, "write", error);
  }
  if (::close(fd) != 0) failWrite(path, "close", errno);
}

}  // namespace

void writeFileSafely(const fs::path& requested, const void* data, size_t size) {
  const OutputTarget target = resolveOutputTarget(requested);
  if (target.write_into) return writeInto(target.path, data, size);
  const fs::path& path = target.path;
  const fs::path temp = partialPathFor(path);
  TemporaryFileRegistration registration(temp);  // removed by SIGINT/SIGTERM until renamed
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) failWrite(path, "create a temporary beside it", errno);
  auto abandon = [&](const char* what) {
    int error = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    failWrite(path, what, error);
  };
  if (!writeAll(fd, data, size)) abandon("write");
  // tmpfs and local disks report a full disk at write(); network and delayed-allocation file
  // systems may report it only at fsync() or close().
  if (::fsync(fd) != 0) abandon("fsync");
  int closed = ::close(fd);
  fd = -1;
  if (closed != 0) abandon("close");
  moveIntoPlace(temp, path);
}

ImageEncoder::ImageEncoder(const fs::path& path) : path_(path) {
  out_ = OIIO::ImageOutput::create(path.string());
  if (!out_) throw InputError(path.string() + ": cannot write this image type: " + joinedLines(OIIO::geterror()));
  // TIFF: a memfd file opened by its name, since OpenImageIO 2.4.7's TIFF writer keeps only the
  // last subimage of a mip chain written through a proxy (and libtiff reports failed writes, so
  // a memory limit on the memfd is an error, not a hang). Every other format: a proxy, which no
  // file size limit or full disk can touch, so OpenEXR's tile writer never sees a failed write.
  if (std::string(out_->format_name()) == "tiff") {
    memory_fd_ = ::memfd_create("texfilter-encode", MFD_CLOEXEC);
    if (memory_fd_ < 0) failWrite(path, "create an in-memory file to encode into", errno);
    memory_name_ = "/proc/self/fd/" + std::to_string(memory_fd_);
  } else {
    if (!out_->supports("ioproxy")) throw InputError(path.string() + ": this image type cannot be encoded in memory");
    proxy_ = std::make_unique<MemoryFile>();
    memory_name_ = path.string();
  }
}

ImageEncoder::~ImageEncoder() {
  out_.reset();  // closes the encoder's own descriptor first
  if (memory_fd_ >= 0) ::close(memory_fd_);
}

void ImageEncoder::open(const OIIO::ImageSpec& spec, OIIO::ImageOutput::OpenMode mode) {
  if (proxy_ && mode == OIIO::ImageOutput::Create) check(out_->set_ioproxy(proxy_.get()));
  check(out_->open(memory_name_, spec, mode));
}

void ImageEncoder::check(bool ok) {
  if (!ok) fail(out_->geterror());
}

void ImageEncoder::fail(const std::string& message) {
  throw OutputError(path_.string() + ": cannot encode the image: " + joinedLines(message));
}

std::vector<unsigned char> ImageEncoder::finish() {
  check(out_->close());
  if (proxy_) return static_cast<MemoryFile&>(*proxy_).take();
  struct stat st {};
  if (::fstat(memory_fd_, &st) != 0) failWrite(path_, "read back the encoded image", errno);
  std::vector<unsigned char> bytes(size_t(st.st_size));
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::pread(memory_fd_, bytes.data() + done, bytes.size() - done, off_t(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) failWrite(path_, "read back the encoded image", n < 0 ? errno : EIO);
    done += size_t(n);
  }
  return bytes;
}

}  // namespace tf
