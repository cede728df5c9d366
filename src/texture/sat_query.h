// Box queries on a summed-area table, evaluated on the device by shaders/texture/sat_query.comp
// through shaders/include/sat_lookup.glsl (the code a filter reads the table with): what the
// tests and `texfilter sat-accuracy` compare with the exact CPU twin.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "texture/sat_builder.h"

namespace tf {

struct SatBox {
  glm::uvec2 lo{0};  // texel corners: texels lo <= (x, y) < hi
  glm::uvec2 hi{0};
};

struct SatBoxResult {
  glm::dvec4 sum_stored;  // satBoxSumStored: stored units (exact for u32/u64)
  glm::dvec4 mean;        // satBoxMeanPrecise: value units
};

std::vector<SatBoxResult> querySatBoxes(SatPipelines& pipelines, const SatTable& table,
                                        const std::vector<SatBox>& boxes);

}  // namespace tf
