// Whether a path names a regular file, decided by stat before anything opens it: opening a FIFO
// for reading blocks until a writer comes (for ever, in practice), and a device or a socket is
// no texture, shader or scene either. And a regular file's bytes, read whole.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tf {

// Empty when `path` is a regular file (symlinks followed); otherwise why not, as a phrase that
// follows the file name: "is a FIFO (named pipe), not a regular file", "does not exist", ...
std::string notRegularFileReason(const std::filesystem::path& path);

// Replaces `bytes` by the whole of the regular file `path`; false (and `bytes` empty) where it is
// not a regular file or cannot be read.
bool readFileBytes(const std::filesystem::path& path, std::vector<uint8_t>& bytes);

}  // namespace tf
