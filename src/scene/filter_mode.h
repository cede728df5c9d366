// The vocabulary of filter modes: what a mode is (its registry row, src/scene/filter_registry.cpp)
// and a mode as a scene names it (the row plus its parameter, e.g. N of aniso-N). Scene-level
// data only: the renderer, the CPU twins and the evaluation read these traits instead of
// deciding per mode name.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace tf {

// Who filters: the device's sampler (hw-*), or a fragment shader of ours (custom, hwtap-*, and
// the modes a scene file declares).
enum class FilterFamily { Hardware, Custom };

// The algorithm a row implements; custom rows' CPU twins are chosen by it (filters/cpu_filters.h).
enum class FilterKind {
  Nearest,
  Bilinear,
  NearestMipNearest,
  LinearMipNearest,
  Trilinear,
  Aniso,
  Sat,
  Line,
  Ewa,
  Bicubic,
  HwTapTrilinear,
  HwTapAniso,
  HwTapLine,
  HwTapEwa,
  UserShader,  // a scene file's own GLSL filter: no CPU twin
};

// The sampler state a mode's draw binds.
enum class TexelFilter { Nearest, Linear };
enum class MipFilter { Nearest, Linear };
enum class SamplerLevels {
  Level0,      // min = max LOD 0: the mode reads level 0 only (hw-nearest, hw-bilinear)
  SceneClamp,  // the scene's lod_bias / min_lod / max_lod (hardware mip-mapped modes)
  Unclamped,   // every level, no bias: our shader picks the level (hwtap-*, textureLod)
};
struct SamplerState {
  TexelFilter texel = TexelFilter::Nearest;
  MipFilter mip = MipFilter::Nearest;
  SamplerLevels levels = SamplerLevels::Level0;
  bool anisotropic = false;  // anisotropyEnable, maxAnisotropy from the mode's N
};

// How a custom mode is judged against its hardware partner (`texfilter compare`).
enum class TwinJudgement {
  None,         // no hardware partner
  Conformance,  // every pixel within the Vulkan sampler's conformance bound (eval/sampler_tolerance.h)
  Psnr,         // PSNR at least min_psnr_db: the hardware runs another algorithm
};

// One registry row: everything the program knows about a mode, in one place.
struct FilterModeRow {
  std::string name;  // canonical name; with takes_anisotropy also the prefix of NAME-N
  FilterFamily family = FilterFamily::Custom;
  FilterKind kind = FilterKind::Nearest;
  std::string summary;  // one line for --help and the docs
  // The fragment shader, relative to the shader folder ("filters/trilinear.frag"); a scene's
  // own mode names an absolute path.
  std::filesystem::path fragment_shader;
  bool needs_mip_chain = false;
  bool needs_sat = false;
  bool two_dimensional_only = false;  // filters 2D footprints only (a 1D/3D texture is an error)
  bool takes_anisotropy = false;      // NAME (the scene's max_anisotropy) and NAME-N, N in 2..16
  SamplerState sampler;
  // The hardware mode a custom mode is compared with (the same -N suffix for aniso rows).
  std::string hardware_partner;
  TwinJudgement judgement = TwinJudgement::None;
  double min_psnr_db = 0;  // judgement Psnr
  // Position in the viewer's mode list (1 = first), 0 = offered only when the scene lists it;
  // a row that takes_anisotropy is offered as NAME-16.
  int viewer_order = 0;
  bool declared_by_scene = false;        // a scene file's `filter_modes` entry
  std::optional<double> bench_max_rmse;  // its `max_rmse` (texfilter bench's bound)
};

// A mode as a scene or a command line names it.
struct FilterMode {
  std::string name;        // canonical name ("hw-aniso-02" is hw-aniso-2), used in file names
  int max_anisotropy = 0;  // N of NAME-N; 0: the scene sampler's max_anisotropy
  std::shared_ptr<const FilterModeRow> row;

  const FilterModeRow& traits() const { return *row; }
  FilterFamily family() const { return row->family; }
  FilterKind kind() const { return row->kind; }
  bool isHardware() const { return row->family == FilterFamily::Hardware; }
  bool needsMipChain() const { return row->needs_mip_chain; }
  bool needsSat() const { return row->needs_sat; }
  bool twoDimensionalOnly() const { return row->two_dimensional_only; }
  // The N the mode filters with, given the scene sampler's max_anisotropy.
  int anisotropy(float scene_max_anisotropy) const;
  bool operator==(const FilterMode& other) const { return name == other.name; }
};

}  // namespace tf
