// The options shared by all commands.
#include "cli/global_options.h"

#include <cstdlib>
#include <string_view>

#include "cli/number_checks.h"
#include "core/errors.h"

namespace tf {

namespace {

bool validationRequestedByEnvironment() {
  const char* value = std::getenv("TEXFILTER_VALIDATE");
  return value && *value != '\0' && std::string_view(value) != "0";
}

bool featureHiddenByEnvironment(std::string_view feature) {
  const char* hide = std::getenv("TEXFILTER_TEST_HIDE_FEATURES");
  return hide && std::string_view(hide).find(feature) != std::string_view::npos;
}

}  // namespace

DeviceOptions GlobalOptions::deviceOptions() const {
  DeviceOptions options;
  options.device_selector = device;
  options.verbose = verbose;
  options.validation = validate || validationRequestedByEnvironment();
  options.untrusted_draw_limit_s = draw_timeout;
  options.hide_sampler_anisotropy = featureHiddenByEnvironment("samplerAnisotropy");
  options.hide_push_descriptors = featureHiddenByEnvironment("pushDescriptors");
  return options;
}

void addGlobalOptions(CLI::App& app, GlobalOptions& options) {
  app.add_option("--device", options.device,
                 "Vulkan device: an index or part of its name (default: lavapipe when present; "
                 "'texfilter devices' lists them)");
  app.add_flag("-v,--verbose", options.verbose, "Print the chosen device and what was built, with sizes and times");
  app.add_flag("--validate", options.validate,
               "Enable the Khronos validation layer; any message makes the run fail (exit 3). "
               "TEXFILTER_VALIDATE=1 does the same");
  app.add_option("--shader-dir", options.shader_dir,
                 "Folder of GLSL shaders (default: share/texfilter/shaders next to an installed texfilter, "
                 "the source tree's shaders/ in a build tree)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--draw-timeout", options.draw_timeout,
                 "Seconds a draw of a scene's own filter (filter_modes) may take before the program stops "
                 "with exit 3 (default 60)")
      ->check(finiteRange(0.001, 86400.0));
}

void checkValidationClean(const Device& device) {
  if (device.validationEnabled() && device.validationMessageCount() > 0)
    throw DeviceError("the validation layer reported " + std::to_string(device.validationMessageCount()) +
                      " message(s) (printed above)");
}

}  // namespace tf
