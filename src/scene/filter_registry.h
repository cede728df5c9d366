// The filter-mode registry: one row per built-in mode (src/scene/filter_registry.cpp) and the
// queries every layer asks of it (parse a name, list the modes, the hardware partner, the
// viewer's order). A scene file's own modes (`filter_modes`) are rows too, held by the scene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/filter_mode.h"

namespace tf {

// The built-in rows, in the registry's order.
const std::vector<std::shared_ptr<const FilterModeRow>>& builtInFilterModeRows();

// Parses a mode name against the built-in rows and then `declared` (a scene's own rows);
// nullopt when no row has that name.
std::optional<FilterMode> parseFilterMode(const std::string& name,
                                          const std::vector<std::shared_ptr<const FilterModeRow>>& declared = {});

// The mode a row names with no parameter (NAME; for an aniso row the scene's max_anisotropy).
FilterMode modeOfRow(const std::shared_ptr<const FilterModeRow>& row);

// The names parseFilterMode accepts, for --help and error messages.
std::string describeFilterModes();

// Those names one by one (NAME-N spelled out for N in 2..16), the scene's `declared` rows last:
// the candidates of "did you mean" (core/nearest_name.h).
std::vector<std::string> filterModeNames(const std::vector<std::shared_ptr<const FilterModeRow>>& declared = {});

// The hardware mode a custom mode is compared with ("trilinear", "hwtap-trilinear" ->
// "hw-trilinear", "aniso-8" -> "hw-aniso-8"); none for sat, line, ewa and scene modes that name
// none.
std::optional<FilterMode> hardwarePartner(const FilterMode& mode,
                                          const std::vector<std::shared_ptr<const FilterModeRow>>& declared = {});

// The built-in custom mode (texel fetches, not hwtap-) whose partner is this hardware mode
// ("hw-trilinear" -> "trilinear").
std::optional<FilterMode> customPartnerOf(const FilterMode& hardware_mode);

// The modes the viewer offers besides the scene's own, in its order.
std::vector<FilterMode> viewerOfferedModes();

}  // namespace tf
