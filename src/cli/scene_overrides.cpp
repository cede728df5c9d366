// --filter, --size and --interp.
#include "cli/scene_overrides.h"

#include <algorithm>
#include <charconv>

#include "core/errors.h"
#include "core/nearest_name.h"

namespace tf {

namespace {

uint32_t parseDimension(const std::string& text, const std::string& whole) {
  uint32_t value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || value == 0 || value > kMaxImageSize)
    throw InputError("--size: expected WxH with W and H in 1.." + std::to_string(kMaxImageSize) + ", got '" + whole +
                     "'");
  return value;
}

}  // namespace

void addOverrideOptions(CLI::App& cmd, SceneOverrides& overrides) {
  // One value per --filter (comma-separated, the option may repeat), so that in
  // `render --filter hw-bilinear scene.json` the scene is not taken for a filter mode.
  cmd.add_option("--filter", overrides.filters,
                 "Filter modes to render instead of the scene's list, comma-separated (the option may repeat): " +
                     describeFilterModes())
      ->delimiter(',')
      ->allow_extra_args(false)
      ->type_name("MODE[,MODE...]");
  cmd.add_option("--size", overrides.size, "Image size WxH instead of the scene's image size");
  cmd.add_option("--interp", overrides.interpolation, "Texture-coordinate interpolation instead of the scene's")
      ->check(CLI::IsMember({"perspective", "affine"}));
  cmd.add_option("--derivatives", overrides.derivatives,
                 "Derivatives for the custom modes: screen (dFdx/dFdy, per 2x2 quad on lavapipe, like the "
                 "hardware) or analytic (the exact per-pixel Jacobian)")
      ->check(CLI::IsMember({"screen", "analytic"}));
}

void addSceneFilesArgument(CLI::App& cmd, std::vector<std::string>& files) {
  cmd.add_option("scenes", files, "Scene files (JSON, see scenes/README.md)")->required();
}

SceneDesc applyOverrides(SceneDesc scene, const SceneOverrides& overrides) {
  if (!overrides.filters.empty()) {
    scene.filters.clear();
    for (const auto& name : overrides.filters) {
      auto mode = parseFilterMode(name, scene.declared_filter_modes);
      if (!mode) {
        auto nearest = nearestName(name, filterModeNames(scene.declared_filter_modes));
        throw InputError("--filter: unknown filter mode '" + name + "'" +
                         (nearest ? " (did you mean '" + *nearest + "'?)" : std::string()) + "; expected one of " +
                         describeFilterModes());
      }
      if (std::find(scene.filters.begin(), scene.filters.end(), *mode) != scene.filters.end())
        throw InputError("--filter: filter mode '" + name + "'" + (name == mode->name ? "" : " (" + mode->name + ")") +
                         " is listed twice");
      scene.filters.push_back(*mode);
    }
  }
  if (!overrides.size.empty()) {
    auto x = overrides.size.find('x');
    if (x == std::string::npos) throw InputError("--size: expected WxH, got '" + overrides.size + "'");
    scene.width = parseDimension(overrides.size.substr(0, x), overrides.size);
    scene.height = parseDimension(overrides.size.substr(x + 1), overrides.size);
  }
  if (!overrides.derivatives.empty())
    scene.derivatives = overrides.derivatives == "analytic" ? DerivativeSource::Analytic : DerivativeSource::Screen;
  if (!overrides.interpolation.empty())
    scene.interpolation = overrides.interpolation == "affine" ? Interpolation::Affine : Interpolation::Perspective;
  return scene;
}

}  // namespace tf
