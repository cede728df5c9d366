// The run facts of a report (see run_info.h).
#include "eval/run_info.h"

#include <vulkan/vulkan.h>

#include <ctime>
#include <fstream>
#include <iterator>

#include "git_commit.h"
#include "vk/device.h"

namespace tf {

namespace {

std::string quoteArgument(const std::string& arg) {
  if (arg.empty()) return "''";
  bool plain = true;
  for (char c : arg)
    plain = plain && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      std::string("-_./=:,+@%").find(c) != std::string::npos);
  if (plain) return arg;
  std::string out = "'";
  for (char c : arg) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string driverText(const Device& device) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vkGetPhysicalDeviceProperties2(device.physical(), &properties);
  const uint32_t api = properties.properties.apiVersion;
  std::string text = driver.driverName;
  if (driver.driverInfo[0]) text += std::string(text.empty() ? "" : " ") + driver.driverInfo;
  text += (text.empty() ? "" : ", ") + std::string("Vulkan ") + std::to_string(VK_API_VERSION_MAJOR(api)) + "." +
          std::to_string(VK_API_VERSION_MINOR(api)) + "." + std::to_string(VK_API_VERSION_PATCH(api));
  return text;
}

}  // namespace

std::string processCommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string line;
  size_t start = 0;
  while (start < raw.size()) {
    size_t end = raw.find('\0', start);
    if (end == std::string::npos) end = raw.size();
    line += (line.empty() ? "" : " ") + quoteArgument(raw.substr(start, end - start));
    start = end + 1;
  }
  return line;
}

RunInfo collectRunInfo(const Device* device) {
  RunInfo info;
  info.command_line = processCommandLine();
  info.version = TEXFILTER_VERSION;
  info.git_commit = TEXFILTER_GIT_COMMIT;
  if (device) {
    info.device = device->name();
    info.driver = driverText(*device);
  }
  std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", &utc);
  info.date = date;
  return info;
}

nlohmann::json runInfoJson(const RunInfo& info) {
  return {{"command_line", info.command_line}, {"version", info.version}, {"git_commit", info.git_commit},
          {"device", info.device},             {"driver", info.driver},   {"date", info.date}};
}

std::string runInfoMarkdown(const RunInfo& info) {
  std::string md = "Command: `" + info.command_line + "`  \n";
  md += "texfilter " + info.version + " (commit " + info.git_commit + ")";
  if (!info.device.empty()) md += ", device " + info.device + " (driver " + info.driver + ")";
  md += ", " + info.date + ".\n";
  return md;
}

}  // namespace tf
