// Checks, before any work, that an output file (-o of mips and sat) can be written where it is
// named: its folder exists and takes files. Found only at the end, a missing folder threw away
// the whole build.
#pragma once

#include <filesystem>

namespace tf {

// Throws InputError naming `file` and the option when its folder is missing or not writable.
void checkOutputFileFolder(const std::filesystem::path& file, const char* option);

}  // namespace tf
