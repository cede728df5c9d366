// The up-front output folder check of mips and sat (see output_file_check.h).
#include "cli/output_file_check.h"

#include "core/errors.h"
#include "eval/image_writer.h"

namespace tf {

void checkOutputFileFolder(const std::filesystem::path& file, const char* option) {
  namespace fs = std::filesystem;
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(file.string() + ": " + option + ": the folder " + folder.string() +
                     (fs::exists(folder, ec) ? " is not a folder" : " does not exist"));
  ensureWritableDirectory(folder);  // it exists, so this only probes that a file can be made there
}

}  // namespace tf
