// What a failed golden comparison shows a person: the worst pixel as OpenImageIO's idiff reports
// it ("Max error 0.262745 @ (446, 199, R)  values are ... vs ...", numbers from
// ImageBufAlgo::compare, which idiff itself calls), the bounding box of the pixels beyond the
// tolerance, and one PNG of expected | actual | difference side by side with that box marked.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "eval/golden.h"
#include "eval/run_info.h"

namespace tf {

struct WorstPixel {
  int x = 0, y = 0;
  std::string channel;                        // R, G, B or A
  double error = 0;                           // |golden - actual| in 0..1
  std::array<float, 4> expected{}, actual{};  // the pixel's channels in 0..1
};

struct GoldenFailureDetail {
  WorstPixel worst;
  bool any_beyond = false;             // a pixel beyond the tolerance exists (then the box is valid)
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box of those pixels, inclusive
  uint64_t oiio_beyond = 0;            // ImageBufAlgo::compare's count over the tolerance (= ours)
};

// `actual` and `golden` are 8-bit RGBA of the same size; golden is the first image, as idiff is
// given golden then actual.
GoldenFailureDetail analyseGoldenFailure(const std::vector<uint8_t>& actual, const Png8& golden,
                                         const GoldenTolerance& tolerance);

// "Max error 0.262745 @ (446, 199, R)  values are 0.5, ... vs 0.7, ..." (idiff's layout).
std::string worstPixelLine(const WorstPixel& worst);

// Images narrower than this are enlarged (nearest neighbour, by a whole factor) in the picture.
inline constexpr uint32_t kSideBySidePanelWidth = 256;
// The whole factor an image `width` wide is enlarged by: 1 from kSideBySidePanelWidth up.
int sideBySideZoom(uint32_t width);

// Writes 3 * zoom * width x (zoom * height + kColourBarHeight): the golden, the actual image and
// a viridis map of the largest channel difference per pixel over 0..max (the colour bar under it,
// a white mark at the tolerance), the bounding box of the pixels beyond the tolerance outlined in
// magenta in all three, captions under them.
void writeSideBySide(const std::filesystem::path& path, const std::vector<uint8_t>& actual, const Png8& golden,
                     const GoldenFailureDetail& detail, const GoldenTolerance& tolerance, const ImageTags& tags);

}  // namespace tf
