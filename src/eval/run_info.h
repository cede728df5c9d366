// The facts a report records so that it can be rerun and traced: the command line exactly as
// given, texfilter's version and git commit, the device and its driver, and the date.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace tf {

class Device;

struct RunInfo {
  std::string command_line;  // argv, shell-quoted where needed, as this process was started
  std::string version;       // TEXFILTER_VERSION
  std::string git_commit;    // short hash, "-dirty" with uncommitted changes, "unknown" outside git
  std::string device;        // Vulkan device name
  std::string driver;        // driver name and info (VkPhysicalDeviceDriverProperties), Vulkan API version
  std::string date;          // UTC, ISO 8601
};

// `device` may be null (a command that opened none): device and driver are then empty.
RunInfo collectRunInfo(const Device* device);

// The command line of this process from /proc/self/cmdline, each argument shell-quoted when it
// holds anything but letters, digits and -_./=:,+@%.
std::string processCommandLine();

nlohmann::json runInfoJson(const RunInfo& info);
// "Command: `...`  \nVersion: ... (commit ...). Device: ... (driver ...). Date: ...", Markdown.
std::string runInfoMarkdown(const RunInfo& info);

}  // namespace tf
