// A guard in front of OpenEXR 3.1: its header reader allocates each attribute at the size the
// file states before checking that the file holds that many bytes, so a 567-byte file (found by
// fuzzing, tests/data/fuzz/image/) made it allocate 1.77 GB. This walks the header(s) of an
// OpenEXR file (name, type, size, skip the value) and reports a size that runs past the end of the
// file; everything else about the file is left to OpenEXR.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace tf {

// For a file that starts with the OpenEXR magic number: what is wrong with its header's
// attribute sizes, if anything. std::nullopt for other files and for headers that fit.
std::optional<std::string> exrHeaderSizeProblem(const std::filesystem::path& path);

}  // namespace tf
