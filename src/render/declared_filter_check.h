// The check a scene's own filter mode passes before its pipeline is made: its compiled fragment
// module uses only what the filter interface (shaders/include/texfilter/filter_v1.glsl) gives
// it, so that nothing the renderer does not bind is read and a missing table is a message, not
// a null address.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/filter_mode.h"

namespace tf {

// Throws InputError naming the mode's shader file and what to change when the module declares a
// descriptor the interface does not (or of another type), lacks the interface's textures (a
// main() of its own, without the interface), declares a push constant block larger than the
// interface's, holds more than 64 KiB of local and private variables per pixel, or holds a
// buffer reference (satMean) while the mode's needs lack "sat".
void checkDeclaredFilterModule(const std::vector<uint32_t>& spirv, const FilterMode& mode);

}  // namespace tf
