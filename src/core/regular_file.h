// Whether a path names a regular file, decided by stat before anything opens it: opening a FIFO
// for reading blocks until a writer comes (for ever, in practice), and a device or a socket is
// no texture, shader or scene either.
#pragma once

#include <filesystem>
#include <string>

namespace tf {

// Empty when `path` is a regular file (symlinks followed); otherwise why not, as a phrase that
// follows the file name: "is a FIFO (named pipe), not a regular file", "does not exist", ...
std::string notRegularFileReason(const std::filesystem::path& path);

}  // namespace tf
