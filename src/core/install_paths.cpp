// Locating the shaders, prebuilt SPIR-V and plotting scripts from the executable's own path.
#include "core/install_paths.h"

#include <fstream>

#include "core/errors.h"

#ifndef TEXFILTER_DATA_FROM_BINDIR
#define TEXFILTER_DATA_FROM_BINDIR "../share/texfilter"
#endif
#ifndef TEXFILTER_DECODER_FROM_BINDIR
#define TEXFILTER_DECODER_FROM_BINDIR "../libexec/texfilter/texfilter-decode"
#endif

namespace tf {

namespace fs = std::filesystem;

namespace {

fs::path executableDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot find the texfilter executable's folder (/proc/self/exe: " + ec.message() + ")");
  return exe.parent_path();
}

// The marker holds `key=value` lines (shaders, spirv, tools, decoder); '#' starts a comment.
DataPaths readMarker(const fs::path& marker) {
  std::ifstream in(marker);
  if (!in) throw InputError(marker.string() + ": cannot read the build tree's path file");
  DataPaths paths;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    auto eq = line.find('=');
    if (eq == std::string::npos) throw InputError(marker.string() + ": expected key=value, got '" + line + "'");
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "shaders")
      paths.shaders = value;
    else if (key == "spirv")
      paths.spirv = value;
    else if (key == "tools")
      paths.tools = value;
    else if (key == "decoder")
      paths.decoder = value;
    else
      throw InputError(marker.string() + ": unknown key '" + key + "'");
  }
  if (paths.shaders.empty() || paths.tools.empty())
    throw InputError(marker.string() + ": shaders= and tools= are required");
  paths.origin = "the build tree (" + marker.string() + ")";
  return paths;
}

}  // namespace

DataPaths findDataPaths(const fs::path& exe_dir) {
  std::error_code ec;
  fs::path marker = exe_dir / kBuildTreeMarker;
  if (fs::is_regular_file(marker, ec)) return readMarker(marker);
  fs::path share = (exe_dir / TEXFILTER_DATA_FROM_BINDIR).lexically_normal();
  if (!fs::is_directory(share / "shaders", ec))
    throw InputError("cannot find texfilter's shaders: " + (share / "shaders").string() +
                     " does not exist (an installed texfilter keeps them there; a build tree has " +
                     (exe_dir / kBuildTreeMarker).string() + "); give --shader-dir DIR");
  DataPaths paths;
  paths.shaders = share / "shaders";
  paths.spirv = share / "spirv";
  paths.tools = share / "tools";
  paths.decoder = (exe_dir / TEXFILTER_DECODER_FROM_BINDIR).lexically_normal();
  paths.origin = "the installed files (" + share.string() + ")";
  return paths;
}

const DataPaths& dataPaths() {
  static const DataPaths paths = findDataPaths(executableDir());
  return paths;
}

}  // namespace tf
