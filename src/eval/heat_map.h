// Difference pictures that state their scale: values mapped through matplotlib's viridis colour
// map (perceptually uniform, ordered in lightness, so it also reads in greyscale) over 0..scale,
// the scale chosen from the data so nothing clips, and a colour bar with its numbers drawn under
// the picture. Used by `check` (failure pictures) and `compare` (difference images).
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tf {

// sRGB-encoded display colour (0..1) of t in 0..1 (clamped).
std::array<float, 3> viridis(double t);
// The colour of pixels whose value is NaN or Inf (not on the scale).
inline constexpr std::array<float, 3> kNonFiniteColour = {1.0f, 0.0f, 1.0f};

// The smallest 1, 2, 2.5 or 5 times a power of ten that is >= max_value; 1 when max_value is
// not positive, so that identical images show as the bottom of a readable scale.
double niceScale(double max_value);

// An 8-bit RGBA picture (values are display-encoded) of `values` (width * height, row 0 at the
// top) mapped over 0..scale; values above scale would clip, so callers pass scale >= the maximum.
OIIO::ImageBuf heatMapImage(const std::vector<double>& values, int width, int height, double scale);

// Height of colourBarStrip's picture.
inline constexpr int kColourBarHeight = 52;

// A width x kColourBarHeight strip: `caption` above a viridis gradient, `low` and `high` under its
// ends, and where `tick` (0..1 along the bar) is given a white mark (the caption says what it is).
OIIO::ImageBuf colourBarStrip(int width, const std::string& caption, const std::string& low, const std::string& high,
                              std::optional<double> tick = std::nullopt);

// Draws `text` with its baseline at y (DejaVu Sans, 13 px); false when no font was found.
bool drawLabel(OIIO::ImageBuf& image, int x, int y, const std::string& text);

// The difference of two linear RGBA images as a picture that states its scale: per pixel the
// largest |a - b| over R, G, B (NaN or Inf in either: magenta), viridis over 0..niceScale(max),
// and under it a colour bar whose caption starts with `what`. `scale` receives the scale. The
// caption is never cut: a picture narrower than it is enlarged by a whole factor, `zoom` (each
// pixel a zoom x zoom block), and the canvas widened where even that is not enough.
OIIO::ImageBuf linearDifferencePicture(const std::vector<float>& a, const std::vector<float>& b, int width, int height,
                                       const std::string& what, double* scale = nullptr, int* zoom = nullptr);

// The 8-bit RGBA bytes of `image` (for writePngRgba8).
std::vector<uint8_t> rgba8Bytes(const OIIO::ImageBuf& image);

}  // namespace tf
