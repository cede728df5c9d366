// The viewer's glyph atlas: each printable ASCII character rasterised once into a
// COMPOSE_GLYPH_WIDTH x COMPOSE_GLYPH_HEIGHT cell, for the compositor to draw labels with on the GPU.
#pragma once

#include <string>
#include <vector>

namespace tf {

// Coverage 0..1, COMPOSE_GLYPH_COUNT cells of rows top to bottom, from the DejaVu Sans Mono font
// (Debian's fonts-dejavu-core, drawn by OpenImageIO's render_text); all zeros, with *missing
// saying why, when the font cannot be found (the boxes are drawn, empty).
std::vector<float> rasterizeGlyphAtlas(std::string* missing);

}  // namespace tf
