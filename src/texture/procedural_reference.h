// CPU twin of shaders/texture/procedural.comp (same formulas, in double precision), for tests.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace tf {

// Linear RGBA of every texel, x fastest, then y, then z.
std::vector<glm::dvec4> proceduralReference(const TextureDesc& desc);

}  // namespace tf
