// The lexical "inside a folder" test (folder_path.h).
#include "core/folder_path.h"

namespace tf {

bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder) {
  const std::filesystem::path relative = path.lexically_normal().lexically_relative(folder.lexically_normal());
  return !relative.empty() && *relative.begin() != "..";
}

}  // namespace tf
