// The facts that make a report rerunnable and an image traceable: the command line as given,
// texfilter's version and git commit, the device and its driver, and the date. check and compare
// write them into their JSON ("run"), and every image texfilter writes carries them as metadata.
#pragma once

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <string>

namespace tf {

class Device;

// The version of the JSON layout bench, check and compare write (top-level "format_version").
// Conventions shared by all three: an object with "format_version" and "run" (runInfoJson), the
// results in an array, numbers as JSON numbers, null where a number is not finite or not known.
inline constexpr int kReportFormatVersion = 1;

// main() records its arguments once; commandLine() gives them back as one shell line (arguments
// quoted where the shell would split or expand them), "" when nothing was recorded (tests).
void recordCommandLine(int argc, const char* const* argv);
std::string commandLine();
std::string shellQuoted(const std::string& argument);

std::string texfilterVersion();  // the project version, e.g. "0.1.0"
std::string gitCommit();         // `git describe --always --dirty` at build time, or "unknown"
std::string softwareName();      // "texfilter 0.1.0 (commit)", for the images' Software field
std::string utcDateNow();        // ISO 8601, e.g. "2026-12-15T14:30:05Z"

struct RunInfo {
  std::string command_line;
  std::string version;
  std::string git_commit;
  std::string device;  // the Vulkan device's name, "" without one
  std::string driver;  // driver name, version text and Vulkan API version, "" without a device
  std::string date;
};

RunInfo collectRunInfo(const Device* device);
nlohmann::ordered_json runInfoJson(const RunInfo& info);
std::string runInfoMarkdown(const RunInfo& info);  // a few "Key: value" lines

// What an output image shows; written as texfilter:scene, texfilter:mode, texfilter:device.
struct ImageTags {
  std::string scene;
  std::string mode;
  std::string device;
  // Only what the pixels depend on (Software without the commit, scene, mode): for files kept in
  // git, such as goldens, whose bytes must not change when nothing but the date or commit did.
  bool reproducible = false;
};

// Sets Software, DateTime, texfilter:commit, texfilter:command and the non-empty tags (with
// `reproducible`: Software as "texfilter VERSION", scene and mode only).
void tagImageSpec(OIIO::ImageSpec& spec, const ImageTags& tags);

}  // namespace tf
