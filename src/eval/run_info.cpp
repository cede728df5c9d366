// Run facts for reports and image metadata (see run_info.h).
#include "eval/run_info.h"

#include <ctime>
#include <mutex>

#include "git_commit.h"  // generated at build time by cmake/git_describe.cmake
#include "vk/device.h"

namespace tf {

namespace {

std::mutex command_line_mutex;
std::string recorded_command_line;

std::string vulkanVersion(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

std::string driverDescription(const Device& device) {
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vkGetPhysicalDeviceProperties2(device.physical(), &properties);
  std::string text = driver.driverName;
  if (driver.driverInfo[0]) text += std::string(text.empty() ? "" : " ") + driver.driverInfo;
  return text + (text.empty() ? "" : ", ") + "Vulkan " + vulkanVersion(device.properties().apiVersion);
}

}  // namespace

std::string shellQuoted(const std::string& argument) {
  const bool plain = !argument.empty() && argument.find_first_not_of(
                                              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                              "_-+=,./:@%") == std::string::npos;
  if (plain) return argument;
  std::string out = "'";
  for (char c : argument) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void recordCommandLine(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + shellQuoted(argv[i]);
  std::lock_guard lock(command_line_mutex);
  recorded_command_line = line;
}

std::string commandLine() {
  std::lock_guard lock(command_line_mutex);
  return recorded_command_line;
}

std::string texfilterVersion() { return TEXFILTER_VERSION; }
std::string gitCommit() { return TEXFILTER_GIT_COMMIT; }
std::string softwareName() { return "texfilter " + texfilterVersion() + " (" + gitCommit() + ")"; }

std::string utcDateNow() {
  std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

RunInfo collectRunInfo(const Device* device) {
  RunInfo info;
  info.command_line = commandLine();
  info.version = texfilterVersion();
  info.git_commit = gitCommit();
  if (device) {
    info.device = device->name();
    info.driver = driverDescription(*device);
  }
  info.date = utcDateNow();
  return info;
}

nlohmann::ordered_json runInfoJson(const RunInfo& info) {
  auto orNull = [](const std::string& s) {
    return s.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(s);
  };
  return {{"command", orNull(info.command_line)}, {"version", info.version},       {"git_commit", info.git_commit},
          {"device", orNull(info.device)},        {"driver", orNull(info.driver)}, {"date", info.date}};
}

std::string runInfoMarkdown(const RunInfo& info) {
  std::string md;
  if (!info.command_line.empty()) md += "Command: `" + info.command_line + "`\n\n";
  md += "texfilter " + info.version + ", commit " + info.git_commit + "; ";
  if (!info.device.empty()) md += "device " + info.device + " (" + info.driver + "); ";
  return md + info.date + "\n";
}

void tagImageSpec(OIIO::ImageSpec& spec, const ImageTags& tags) {
  if (tags.reproducible) {
    spec.attribute("Software", "texfilter " + texfilterVersion());
    if (!tags.scene.empty()) spec.attribute("texfilter:scene", tags.scene);
    if (!tags.mode.empty()) spec.attribute("texfilter:mode", tags.mode);
    return;
  }
  spec.attribute("Software", softwareName());
  // TIFF/EXIF DateTime layout, which OpenImageIO maps into each format's own field.
  std::string date = utcDateNow();
  spec.attribute("DateTime",
                 date.substr(0, 4) + ":" + date.substr(5, 2) + ":" + date.substr(8, 2) + " " + date.substr(11, 8));
  spec.attribute("texfilter:commit", gitCommit());
  if (std::string line = commandLine(); !line.empty()) spec.attribute("texfilter:command", line);
  if (!tags.scene.empty()) spec.attribute("texfilter:scene", tags.scene);
  if (!tags.mode.empty()) spec.attribute("texfilter:mode", tags.mode);
  if (!tags.device.empty()) spec.attribute("texfilter:device", tags.device);
}

}  // namespace tf
