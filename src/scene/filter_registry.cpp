// The filter-mode registry: the one table of built-in modes. A new mode is one row here, one
// fragment shader under shaders/filters/ and, for a custom mode, one CPU twin
// (filters/cpu_filters.h, chosen by the row's kind); tests/filter_registry_test.cpp walks the
// table and checks every row against what the program builds.
#include "scene/filter_registry.h"

#include <algorithm>
#include <charconv>

namespace tf {

namespace {

// The PSNR a custom anisotropic mode must reach against the hardware's anisotropic filter, which
// is another algorithm (Vulkan leaves it to the implementation): a loose similarity floor.
constexpr double kAnisoPartnerMinPsnrDb = 25.0;

constexpr SamplerState kTexelFetch{};  // custom modes: texelFetch, the sampler is unused
constexpr SamplerState kHardwareTaps{TexelFilter::Linear, MipFilter::Linear, SamplerLevels::Unclamped, false};

FilterModeRow hardware(const char* name, const char* summary, FilterKind kind, SamplerState sampler, int viewer_order,
                       bool takes_anisotropy = false) {
  FilterModeRow row;
  row.name = name;
  row.family = FilterFamily::Hardware;
  row.kind = kind;
  row.summary = summary;
  row.fragment_shader = "filters/hardware.frag";
  row.needs_mip_chain = sampler.levels != SamplerLevels::Level0;
  row.sampler = sampler;
  row.takes_anisotropy = takes_anisotropy;
  row.viewer_order = viewer_order;
  return row;
}

struct CustomTraits {
  bool mip_chain = true;
  bool sat = false;
  bool two_d = false;
  bool anisotropy = false;
  const char* partner = "";
  TwinJudgement judgement = TwinJudgement::Conformance;
  SamplerState sampler = kTexelFetch;
};

FilterModeRow custom(const char* name, const char* summary, FilterKind kind, const char* shader, int viewer_order,
                     CustomTraits traits) {
  FilterModeRow row;
  row.name = name;
  row.family = FilterFamily::Custom;
  row.kind = kind;
  row.summary = summary;
  row.fragment_shader = std::string("filters/") + shader;
  row.needs_mip_chain = traits.mip_chain;
  row.needs_sat = traits.sat;
  row.two_dimensional_only = traits.two_d;
  row.takes_anisotropy = traits.anisotropy;
  row.sampler = traits.sampler;
  row.hardware_partner = traits.partner;
  row.judgement = *traits.partner ? traits.judgement : TwinJudgement::None;
  row.min_psnr_db = row.judgement == TwinJudgement::Psnr ? kAnisoPartnerMinPsnrDb : 0.0;
  row.viewer_order = viewer_order;
  return row;
}

using Rows = std::vector<std::shared_ptr<const FilterModeRow>>;

Rows makeRows() {
  using K = FilterKind;
  using T = TexelFilter;
  using M = MipFilter;
  using L = SamplerLevels;
  const TwinJudgement psnr = TwinJudgement::Psnr;
  std::vector<FilterModeRow> rows = {
      // The device's sampler, configured per mode (render/sampler_factory.cpp).
      hardware("hw-nearest", "the sampler's nearest texel of level 0", K::Nearest, {T::Nearest, M::Nearest, L::Level0},
               2),
      hardware("hw-bilinear", "the sampler's bilinear filter on level 0", K::Bilinear,
               {T::Linear, M::Nearest, L::Level0}, 4),
      hardware("hw-nearest-mip-nearest", "the sampler's nearest texel of the nearest level", K::NearestMipNearest,
               {T::Nearest, M::Nearest, L::SceneClamp}, 6),
      hardware("hw-linear-mip-nearest", "the sampler's bilinear filter on the nearest level", K::LinearMipNearest,
               {T::Linear, M::Nearest, L::SceneClamp}, 8),
      hardware("hw-trilinear", "the sampler's trilinear filter", K::Trilinear, {T::Linear, M::Linear, L::SceneClamp},
               10),
      hardware("hw-aniso", "the sampler's anisotropic filter (N: maxAnisotropy)", K::Aniso,
               {T::Linear, M::Linear, L::SceneClamp, true}, 12, true),
      // Ours, from texel fetches: the driver-independent reference of each algorithm.
      custom("nearest", "nearest texel of level 0", K::Nearest, "nearest.frag", 1,
             {.mip_chain = false, .partner = "hw-nearest"}),
      custom("bilinear", "bilinear on level 0", K::Bilinear, "bilinear.frag", 3,
             {.mip_chain = false, .partner = "hw-bilinear"}),
      custom("nearest-mip-nearest", "nearest texel of the level the longer edge picks", K::NearestMipNearest,
             "nearest_mip_nearest.frag", 5, {.partner = "hw-nearest-mip-nearest"}),
      custom("linear-mip-nearest", "bilinear on the level the longer edge picks", K::LinearMipNearest,
             "linear_mip_nearest.frag", 7, {.partner = "hw-linear-mip-nearest"}),
      custom("trilinear", "bilinear on the two levels around the longer edge's LOD, blended", K::Trilinear,
             "trilinear.frag", 9, {.partner = "hw-trilinear"}),
      custom("aniso", "trilinear probes along the major axis at the minor axis' LOD (N: most probes)", K::Aniso,
             "aniso.frag", 11, {.two_d = true, .anisotropy = true, .partner = "hw-aniso", .judgement = psnr}),
      custom("line", "the shorter-edge line filter: probes along the longer edge at the shorter's LOD", K::Line,
             "line.frag", 13, {.two_d = true}),
      custom("ewa", "elliptical weighted average (Gaussian) over the pixel's ellipse", K::Ewa, "ewa.frag", 14,
             {.two_d = true}),
      custom("sat", "box filter over the footprint's bounding rectangle from the summed-area table", K::Sat, "sat.frag",
             15, {.mip_chain = false, .sat = true, .two_d = true}),
      custom("bicubic", "uniform cubic B-spline reconstruction of level 0 (4x4 texels)", K::Bicubic, "bicubic.frag", 20,
             {.mip_chain = false, .two_d = true}),
      // Ours, with each probe one hardware trilinear lookup (textureLod) at the level our formula picks.
      custom("hwtap-trilinear", "trilinear's level, one hardware trilinear lookup", K::HwTapTrilinear,
             "hwtap_trilinear.frag", 16, {.partner = "hw-trilinear", .sampler = kHardwareTaps}),
      custom("hwtap-aniso", "aniso with hardware probes placed as Feline does, the count from the eccentricity",
             K::HwTapAniso, "hwtap_aniso.frag", 17,
             {.two_d = true, .anisotropy = true, .partner = "hw-aniso", .judgement = psnr, .sampler = kHardwareTaps}),
      custom("hwtap-line", "line with hardware probes", K::HwTapLine, "hwtap_line.frag", 18,
             {.two_d = true, .sampler = kHardwareTaps}),
      custom("hwtap-ewa", "ewa from Gaussian-weighted hardware probes along the major axis", K::HwTapEwa,
             "hwtap_ewa.frag", 19, {.two_d = true, .sampler = kHardwareTaps}),
  };
  Rows out;
  for (auto& row : rows) out.push_back(std::make_shared<const FilterModeRow>(std::move(row)));
  return out;
}

std::optional<int> parseAnisotropy(const std::string& digits) {
  int n = 0;
  auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() || n < 2 || n > 16) return {};
  return n;
}

std::optional<FilterMode> matchRow(const std::string& name, const std::shared_ptr<const FilterModeRow>& row) {
  if (name == row->name) return modeOfRow(row);
  if (!row->takes_anisotropy || name.size() <= row->name.size() + 1 ||
      name.compare(0, row->name.size(), row->name) != 0 || name[row->name.size()] != '-')
    return {};
  auto n = parseAnisotropy(name.substr(row->name.size() + 1));
  if (!n) return {};
  FilterMode mode = modeOfRow(row);
  mode.max_anisotropy = *n;
  // One name per mode: "hw-aniso-02" is hw-aniso-2 (for the no-duplicates rule and file names).
  mode.name = row->name + "-" + std::to_string(*n);
  return mode;
}

}  // namespace

int FilterMode::anisotropy(float scene_max_anisotropy) const {
  return max_anisotropy > 0 ? max_anisotropy : std::max(1, int(scene_max_anisotropy));
}

const Rows& builtInFilterModeRows() {
  static const Rows rows = makeRows();
  return rows;
}

FilterMode modeOfRow(const std::shared_ptr<const FilterModeRow>& row) {
  FilterMode mode;
  mode.name = row->name;
  mode.row = row;
  return mode;
}

std::optional<FilterMode> parseFilterMode(const std::string& name, const Rows& declared) {
  for (const Rows* rows : {&builtInFilterModeRows(), &declared})
    for (const auto& row : *rows)
      if (auto mode = matchRow(name, row)) return mode;
  return {};
}

std::string describeFilterModes() {
  std::string out;
  for (const auto& row : builtInFilterModeRows()) {
    if (!out.empty()) out += ", ";
    out += row->name;
    if (row->takes_anisotropy) out += ", " + row->name + "-N";
  }
  return out + " (N in 2..16), and the modes a scene declares in filter_modes";
}

std::vector<std::string> filterModeNames(const Rows& declared) {
  std::vector<std::string> names;
  for (const Rows* rows : {&builtInFilterModeRows(), &declared})
    for (const auto& row : *rows) {
      names.push_back(row->name);
      if (row->takes_anisotropy)
        for (int n = 2; n <= 16; ++n) names.push_back(row->name + "-" + std::to_string(n));
    }
  return names;
}

std::optional<FilterMode> hardwarePartner(const FilterMode& mode, const Rows& declared) {
  const std::string& partner = mode.traits().hardware_partner;
  if (mode.isHardware() || partner.empty()) return {};
  std::string name = partner;
  if (mode.traits().takes_anisotropy && mode.max_anisotropy > 0) name += "-" + std::to_string(mode.max_anisotropy);
  auto hw = parseFilterMode(name, declared);
  if (!hw || !hw->isHardware()) return {};
  return hw;
}

std::optional<FilterMode> customPartnerOf(const FilterMode& hardware_mode) {
  if (!hardware_mode.isHardware()) return {};
  for (const auto& row : builtInFilterModeRows()) {
    if (row->family != FilterFamily::Custom || row->sampler.levels == SamplerLevels::Unclamped ||
        row->hardware_partner != hardware_mode.traits().name)
      continue;
    FilterMode mode = modeOfRow(row);
    if (hardware_mode.max_anisotropy > 0) {
      mode.max_anisotropy = hardware_mode.max_anisotropy;
      mode.name += "-" + std::to_string(hardware_mode.max_anisotropy);
    }
    return mode;
  }
  return {};
}

std::vector<FilterMode> viewerOfferedModes() {
  Rows offered;
  for (const auto& row : builtInFilterModeRows())
    if (row->viewer_order > 0) offered.push_back(row);
  std::stable_sort(offered.begin(), offered.end(),
                   [](const auto& a, const auto& b) { return a->viewer_order < b->viewer_order; });
  std::vector<FilterMode> modes;
  for (const auto& row : offered)
    modes.push_back(row->takes_anisotropy ? *matchRow(row->name + "-16", row) : modeOfRow(row));
  return modes;
}

}  // namespace tf
