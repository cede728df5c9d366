// Rasterises the viewer's glyph atlas with OpenImageIO (the font is Debian's, not drawn here).
#include "view/glyph_atlas.h"

#include <OpenImageIO/imagebufalgo.h>

#include "view_types.h"

namespace tf {

namespace {
constexpr const char* kFont = "DejaVuSansMono";
constexpr int kFontSize = 11;  // an advance of about 6.6 pixels: fits the 7-pixel cell
constexpr int kBaseline = 9;   // descenders (g, p, y) reach the cell's last rows
}  // namespace

std::vector<float> rasterizeGlyphAtlas(std::string* missing) {
  constexpr int w = COMPOSE_GLYPH_WIDTH, h = COMPOSE_GLYPH_HEIGHT;
  std::vector<float> atlas(size_t(COMPOSE_GLYPH_COUNT) * w * h, 0.0f);
  if (!OIIO::ImageBufAlgo::text_size("Ag", kFontSize, kFont).defined()) {
    if (missing) *missing = std::string("the font ") + kFont + " is not installed (fonts-dejavu-core): no text";
    return atlas;
  }
  const float white = 1.0f;
  for (int i = 0; i < COMPOSE_GLYPH_COUNT; ++i) {
    OIIO::ImageBuf cell(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::zero(cell);
    const char c = char(COMPOSE_GLYPH_FIRST + i);
    if (c != ' ')
      OIIO::ImageBufAlgo::render_text(cell, 0, kBaseline, std::string(1, c), kFontSize, kFont,
                                      OIIO::cspan<float>(&white, 1));
    cell.get_pixels(OIIO::ROI(0, w, 0, h, 0, 1, 0, 1), OIIO::TypeDesc::FLOAT, &atlas[size_t(i) * w * h]);
  }
  return atlas;
}

}  // namespace tf
