// Whether a path lies inside a folder: the one test behind every "only inside this folder" rule
// (a scene shader's includes, the build's SPIR-V sources, check --update's goldens, hot reload's
// shader folder).
#pragma once

#include <filesystem>

namespace tf {

// True when `path` is `folder` itself or lies below it, compared lexically after
// lexically_normal() ("a/../b" is "b"; a leading ".." leaves). Symbolic links are not followed:
// give canonical paths where a link must not lead out. Both absolute, or both relative.
bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace tf
