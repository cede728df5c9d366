// The stat-first check for files texfilter reads (see regular_file.h).
#include "core/regular_file.h"

#include <fstream>
#include <iterator>

namespace tf {

std::string notRegularFileReason(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  switch (status.type()) {
    case fs::file_type::regular: return "";
    case fs::file_type::not_found: return "does not exist";
    case fs::file_type::directory: return "is a directory, not a regular file";
    case fs::file_type::fifo: return "is a FIFO (named pipe), not a regular file";
    case fs::file_type::socket: return "is a socket, not a regular file";
    case fs::file_type::character: return "is a character device, not a regular file";
    case fs::file_type::block: return "is a block device, not a regular file";
    default: return ec ? "cannot be accessed: " + ec.message() : "is not a regular file";
  }
}

bool readFileBytes(const std::filesystem::path& path, std::vector<uint8_t>& bytes) {
  bytes.clear();
  if (!notRegularFileReason(path).empty()) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    bytes.clear();
    return false;
  }
  return true;
}

}  // namespace tf
