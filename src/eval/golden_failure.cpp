// Worst pixel, bounding box and the side-by-side picture of a failed golden comparison.
#include "eval/golden_failure.h"

#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cstdio>

#include "eval/heat_map.h"
#include "eval/image_writer.h"

namespace tf {

namespace {

OIIO::ImageBuf bufferOf(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height) {
  OIIO::ImageBuf image(OIIO::ImageSpec(int(width), int(height), 4, OIIO::TypeDesc::UINT8));
  image.set_pixels(OIIO::ROI(0, int(width), 0, int(height), 0, 1, 0, 4), OIIO::TypeDesc::UINT8, rgba.data());
  return image;
}

int channelDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t p) {
  int worst = 0;
  for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(a[p * 4 + c]) - int(b[p * 4 + c])));
  return worst;
}

// Each pixel as a zoom x zoom block (nearest neighbour), so single pixels stay visible.
OIIO::ImageBuf enlarged(const OIIO::ImageBuf& image, int zoom) {
  if (zoom == 1) return image;
  const OIIO::ImageSpec& spec = image.spec();
  OIIO::ImageBuf out(OIIO::ImageSpec(spec.width * zoom, spec.height * zoom, 4, OIIO::TypeDesc::UINT8));
  float pixel[4];
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      image.getpixel(x, y, pixel, 4);
      OIIO::ImageBufAlgo::fill(out, {pixel, 4},
                               OIIO::ROI(x * zoom, (x + 1) * zoom, y * zoom, (y + 1) * zoom, 0, 1, 0, 4));
    }
  return out;
}

std::string numberText(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);  // as std::ostream prints it, like idiff
  return text;
}

}  // namespace

GoldenFailureDetail analyseGoldenFailure(const std::vector<uint8_t>& actual, const Png8& golden,
                                         const GoldenTolerance& tolerance) {
  GoldenFailureDetail detail;
  OIIO::ImageBuf expected_image = bufferOf(golden.rgba, golden.width, golden.height);
  OIIO::ImageBuf actual_image = bufferOf(actual, golden.width, golden.height);
  // The same threshold golden_idiff.py gives idiff: half a step above the integer bound.
  const float threshold = float((tolerance.max_channel_difference + 0.5) / 255.0);
  // Absolute thresholds only (relative ones 0), the whole image, one thread; every argument
  // named, since a braced {} ROI is ambiguous between compare's two overloads.
  OIIO::ImageBufAlgo::CompareResults r =
      OIIO::ImageBufAlgo::compare(expected_image, actual_image, threshold, threshold, 0.0f, 0.0f, OIIO::ROI::All(), 1);
  static const char* kChannels[4] = {"R", "G", "B", "A"};
  detail.worst.x = r.maxx;
  detail.worst.y = r.maxy;
  detail.worst.channel = kChannels[std::clamp(r.maxc, 0, 3)];
  detail.worst.error = r.maxerror;
  for (int c = 0; c < 4; ++c) {
    detail.worst.expected[c] = expected_image.getchannel(r.maxx, r.maxy, 0, c);
    detail.worst.actual[c] = actual_image.getchannel(r.maxx, r.maxy, 0, c);
  }
  detail.oiio_beyond = r.nfail;
  for (uint32_t y = 0; y < golden.height; ++y)
    for (uint32_t x = 0; x < golden.width; ++x) {
      if (channelDifference(actual, golden.rgba, size_t(y) * golden.width + x) <= tolerance.max_channel_difference)
        continue;
      if (!detail.any_beyond) {
        detail.any_beyond = true;
        detail.x0 = detail.x1 = int(x);
        detail.y0 = detail.y1 = int(y);
      }
      detail.x0 = std::min(detail.x0, int(x));
      detail.x1 = std::max(detail.x1, int(x));
      detail.y0 = std::min(detail.y0, int(y));
      detail.y1 = std::max(detail.y1, int(y));
    }
  return detail;
}

std::string worstPixelLine(const WorstPixel& worst) {
  std::string line = "Max error " + numberText(worst.error);
  if (worst.error == 0) return line;
  line += " @ (" + std::to_string(worst.x) + ", " + std::to_string(worst.y) + ", " + worst.channel + ")  values are ";
  for (int c = 0; c < 4; ++c) line += (c ? ", " : "") + numberText(worst.expected[c]);
  line += " vs ";
  for (int c = 0; c < 4; ++c) line += (c ? ", " : "") + numberText(worst.actual[c]);
  return line;
}

int sideBySideZoom(uint32_t width) {
  return width >= kSideBySidePanelWidth ? 1 : int((kSideBySidePanelWidth + width - 1) / width);
}

void writeSideBySide(const std::filesystem::path& path, const std::vector<uint8_t>& actual, const Png8& golden,
                     const GoldenFailureDetail& detail, const GoldenTolerance& tolerance, const ImageTags& tags) {
  const int iw = int(golden.width), ih = int(golden.height);
  const int zoom = sideBySideZoom(golden.width);
  const int w = iw * zoom, h = ih * zoom;
  std::vector<double> difference(size_t(iw) * ih);
  int max_difference = 0;
  for (size_t p = 0; p < difference.size(); ++p) {
    int d = channelDifference(actual, golden.rgba, p);
    difference[p] = d;
    max_difference = std::max(max_difference, d);
  }
  // The scale is the largest difference itself (at least one step), so nothing clips.
  const int scale = std::max(1, max_difference);
  OIIO::ImageBuf sheet(OIIO::ImageSpec(3 * w, h + kColourBarHeight, 4, OIIO::TypeDesc::UINT8));
  OIIO::ImageBufAlgo::zero(sheet);
  OIIO::ImageBuf expected_image = bufferOf(golden.rgba, golden.width, golden.height);
  OIIO::ImageBuf actual_image = bufferOf(actual, golden.width, golden.height);
  OIIO::ImageBuf difference_image = heatMapImage(difference, iw, ih, double(scale));
  // Opaque panels, so transparent goldens stay readable against the background.
  const float opaque[1] = {1.0f};
  OIIO::ImageBufAlgo::fill(expected_image, opaque, OIIO::ROI(0, iw, 0, ih, 0, 1, 3, 4));
  OIIO::ImageBufAlgo::fill(actual_image, opaque, OIIO::ROI(0, iw, 0, ih, 0, 1, 3, 4));
  OIIO::ImageBufAlgo::paste(sheet, 0, 0, 0, 0, enlarged(expected_image, zoom));
  OIIO::ImageBufAlgo::paste(sheet, w, 0, 0, 0, enlarged(actual_image, zoom));
  OIIO::ImageBufAlgo::paste(sheet, 2 * w, 0, 0, 0, enlarged(difference_image, zoom));
  if (detail.any_beyond) {
    const float magenta[4] = {1.0f, 0.0f, 1.0f, 1.0f};
    // One (output) pixel outside the box where there is room, so the marked pixels stay visible.
    const int x0 = std::max(0, detail.x0 * zoom - 1), y0 = std::max(0, detail.y0 * zoom - 1);
    const int x1 = std::min(w - 1, (detail.x1 + 1) * zoom), y1 = std::min(h - 1, (detail.y1 + 1) * zoom);
    for (int panel = 0; panel < 3; ++panel)
      OIIO::ImageBufAlgo::render_box(sheet, panel * w + x0, y0, panel * w + x1, y1, magenta, false,
                                     OIIO::ROI(panel * w, (panel + 1) * w, 0, h, 0, 1, 0, 4));
  }
  OIIO::ImageBuf captions(OIIO::ImageSpec(2 * w, kColourBarHeight, 4, OIIO::TypeDesc::UINT8));
  const float background[4] = {0.08f, 0.08f, 0.09f, 1.0f};
  OIIO::ImageBufAlgo::fill(captions, background);
  drawLabel(captions, 4, 15, "expected (golden)");
  drawLabel(captions, w + 4, 15, "actual");
  if (detail.any_beyond) {
    char box[96];
    std::snprintf(box, sizeof(box), "magenta box: (%d, %d)-(%d, %d)", detail.x0, detail.y0, detail.x1, detail.y1);
    drawLabel(captions, 4, 33, box);
  }
  if (zoom > 1) drawLabel(captions, w + 4, 33, "enlarged " + std::to_string(zoom) + "x");
  OIIO::ImageBufAlgo::paste(sheet, 0, h, 0, 0, captions);
  const std::string caption = "difference; white mark: tolerance";
  OIIO::ImageBuf bar = colourBarStrip(w, caption, "0", std::to_string(scale) + "/255",
                                      double(std::min(tolerance.max_channel_difference, scale)) / scale);
  OIIO::ImageBufAlgo::paste(sheet, 2 * w, h, 0, 0, bar);
  writePngRgba8(path, uint32_t(3 * w), uint32_t(h + kColourBarHeight), rgba8Bytes(sheet), tags);
}

}  // namespace tf
