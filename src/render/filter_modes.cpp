// Filter mode names and the resources each mode needs.
#include "render/filter_modes.h"

#include <charconv>

#include "core/errors.h"
#include "scene/scene.h"

namespace tf {

bool FilterMode::needsMipChain() const {
  switch (kind) {
    case FilterKind::Nearest:
    case FilterKind::Bilinear:
    case FilterKind::Sat:
      return false;
    default:
      return true;
  }
}

bool FilterMode::needsSat() const { return kind == FilterKind::Sat; }

static std::optional<int> parseAnisotropy(const std::string& digits) {
  int n = 0;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (ec != std::errc() || ptr != digits.data() + digits.size() || n < 2 || n > 16) return {};
  return n;
}

std::optional<FilterMode> parseFilterMode(const std::string& name) {
  FilterMode mode;
  mode.name = name;
  std::string rest = name;
  if (rest.rfind("hwtap-", 0) == 0) {
    mode.family = FilterFamily::Custom;
    mode.hardware_taps = true;
    rest = rest.substr(6);
    if (rest != "trilinear" && rest != "line" && rest != "ewa" && rest.rfind("aniso", 0) != 0) return {};
  } else if (rest.rfind("hw-", 0) == 0) {
    mode.family = FilterFamily::Hardware;
    rest = rest.substr(3);
  } else {
    mode.family = FilterFamily::Custom;
  }
  static const std::pair<const char*, FilterKind> kSimple[] = {
      {"nearest", FilterKind::Nearest},
      {"bilinear", FilterKind::Bilinear},
      {"nearest-mip-nearest", FilterKind::NearestMipNearest},
      {"linear-mip-nearest", FilterKind::LinearMipNearest},
      {"trilinear", FilterKind::Trilinear},
      {"sat", FilterKind::Sat},
      {"line", FilterKind::Line},
      {"ewa", FilterKind::Ewa},
  };
  for (const auto& [text, kind] : kSimple) {
    if (rest == text) {
      mode.kind = kind;
      bool hwOnlyForbidden = kind == FilterKind::Sat || kind == FilterKind::Line || kind == FilterKind::Ewa;
      if (mode.family == FilterFamily::Hardware && hwOnlyForbidden) return {};
      return mode;
    }
  }
  if (rest == "aniso") {
    mode.kind = FilterKind::Aniso;
    mode.max_anisotropy = 0;
    return mode;
  }
  if (rest.rfind("aniso-", 0) == 0) {
    auto n = parseAnisotropy(rest.substr(6));
    if (!n) return {};
    mode.kind = FilterKind::Aniso;
    mode.max_anisotropy = *n;
    // One name per mode: "hw-aniso-02" is hw-aniso-2 (for the no-duplicates rule and file names).
    mode.name = name.substr(0, name.size() - rest.size()) + "aniso-" + std::to_string(*n);
    return mode;
  }
  return {};
}

std::string describeFilterModes() {
  return "hw-nearest, hw-bilinear, hw-nearest-mip-nearest, hw-linear-mip-nearest, hw-trilinear, "
         "hw-aniso, hw-aniso-N (N in 2..16); custom: nearest, bilinear, nearest-mip-nearest, "
         "linear-mip-nearest, trilinear, aniso, aniso-N, sat, line, ewa; custom with hardware taps: "
         "hwtap-trilinear, hwtap-aniso, hwtap-aniso-N, hwtap-line, hwtap-ewa";
}

bool isFilterModeAvailable(const FilterMode&) { return true; }

bool needsTwoDimensionalTexture(const FilterMode& mode) {
  if (mode.family == FilterFamily::Hardware) return false;
  return mode.kind == FilterKind::Aniso || mode.kind == FilterKind::Sat || mode.kind == FilterKind::Line ||
         mode.kind == FilterKind::Ewa;
}

std::optional<std::string> hardwareTwin(const FilterMode& mode) {
  if (mode.family != FilterFamily::Custom) return {};
  if (mode.kind == FilterKind::Sat || mode.kind == FilterKind::Line || mode.kind == FilterKind::Ewa) return {};
  return "hw-" + (mode.hardware_taps ? mode.name.substr(6) : mode.name);
}

std::vector<FilterMode> filterModesOf(const SceneDesc& scene) {
  std::vector<FilterMode> modes;
  for (const auto& name : scene.filters) {
    auto mode = parseFilterMode(name);
    if (!mode) throw InputError(scene.file.string() + ": filters: unknown filter mode '" + name + "'");
    modes.push_back(*mode);
  }
  return modes;
}

}  // namespace tf
