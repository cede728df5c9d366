// Where texfilter finds the files it reads at run time (the GLSL shaders, the SPIR-V the build
// compiled, the plotting scripts), found from the program's own location so that an installed
// copy runs from anywhere: next to a build tree's executable a marker file the build writes
// (kBuildTreeMarker) names the source and build folders; otherwise the installed layout
// <prefix>/bin/texfilter -> <prefix>/share/texfilter/{shaders,spirv,tools} and
// <prefix>/libexec/texfilter/texfilter-decode is used. An installed
// copy has no marker, so it never reads the source tree, even when that still exists.
#pragma once

#include <filesystem>
#include <string>

namespace tf {

struct DataPaths {
  std::filesystem::path shaders;  // GLSL sources (--shader-dir overrides it)
  std::filesystem::path spirv;    // SPIR-V compiled by the build, <shader>.spv (may be missing)
  std::filesystem::path tools;    // the plotting scripts
  std::filesystem::path decoder;  // the texture decoder program (texture/decoder_process.h)
  std::string origin;             // how they were found, for messages
};

// The marker's file name, next to a build tree's executables (CMakeLists.txt writes it).
inline constexpr const char* kBuildTreeMarker = "texfilter-paths.txt";

// Resolved once per process. Throws InputError naming the executable when neither a marker nor
// an installed share/texfilter folder is found.
const DataPaths& dataPaths();

// Exposed for tests: the paths for an executable in `exe_dir`, by the same rules.
DataPaths findDataPaths(const std::filesystem::path& exe_dir);

}  // namespace tf
