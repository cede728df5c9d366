// The filter modes a scene can be rendered with, parsed from their names ("hw-trilinear",
// "hw-aniso-8", ...), and what each needs built (mip chain, summed-area table).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tf {

enum class FilterFamily { Hardware, Custom };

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
};

struct FilterMode {
  std::string name;  // canonical name, used in output file names
  FilterFamily family = FilterFamily::Hardware;
  FilterKind kind = FilterKind::Nearest;
  int max_anisotropy = 1;  // Aniso: N; 0 means "the scene sampler's max_anisotropy"
  // hwtap-*: a custom mode (our level, probe placement and weights) whose probes are hardware
  // trilinear lookups (textureLod) instead of texel fetches; trilinear, aniso, line and ewa.
  bool hardware_taps = false;

  bool needsMipChain() const;
  bool needsSat() const;
};

// Parses a filter mode name; nullopt when the name is not a known mode.
std::optional<FilterMode> parseFilterMode(const std::string& name);

struct SceneDesc;
// The scene's `filters` list parsed; an unknown name is an InputError naming the scene file.
std::vector<FilterMode> filterModesOf(const SceneDesc& scene);

// The names accepted by parseFilterMode, for --help and error messages.
std::string describeFilterModes();

// Which modes are implemented in this build.
bool isFilterModeAvailable(const FilterMode& mode);

// Custom modes that filter 2D footprints only (aniso, sat, line, ewa).
bool needsTwoDimensionalTexture(const FilterMode& mode);

// The hardware mode a custom mode is compared with ("trilinear" and "hwtap-trilinear" ->
// "hw-trilinear"); none for sat, line and ewa, which the sampler does not offer.
std::optional<std::string> hardwareTwin(const FilterMode& mode);

}  // namespace tf
