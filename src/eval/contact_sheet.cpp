// Contact sheet layout and drawing (OpenImageIO ImageBuf in linear float, written as sRGB PNG).
#include "eval/contact_sheet.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "eval/image_writer.h"
#include "render/scene_renderer.h"

namespace tf {

namespace {

constexpr const char* kFont = "DejaVuSans";
constexpr int kMargin = 12;
constexpr int kGap = 8;
constexpr int kTitleSize = 20;
constexpr int kTextSize = 13;
constexpr float kBackground[4] = {0.02f, 0.02f, 0.025f, 1.0f};
constexpr float kTitleColor[4] = {0.9f, 0.9f, 0.9f, 1.0f};
constexpr float kTextColor[4] = {0.55f, 0.55f, 0.55f, 1.0f};

// Box-filtered thumbnail (each output pixel averages the input pixels it covers), in linear light.
std::vector<float> downsample(const RenderedImage& image, uint32_t w, uint32_t h) {
  std::vector<float> out(size_t(w) * h * 4, 0.0f);
  for (uint32_t y = 0; y < h; ++y) {
    uint32_t y0 = uint32_t(uint64_t(y) * image.height / h),
             y1 = std::max(y0 + 1, uint32_t(uint64_t(y + 1) * image.height / h));
    for (uint32_t x = 0; x < w; ++x) {
      uint32_t x0 = uint32_t(uint64_t(x) * image.width / w),
               x1 = std::max(x0 + 1, uint32_t(uint64_t(x + 1) * image.width / w));
      double sum[4] = {0, 0, 0, 0};
      for (uint32_t sy = y0; sy < y1; ++sy)
        for (uint32_t sx = x0; sx < x1; ++sx)
          for (int c = 0; c < 4; ++c) {
            float v = image.rgba[(size_t(sy) * image.width + sx) * 4 + c];
            sum[c] += std::isfinite(v) ? v : 0.0f;
          }
      double n = double(y1 - y0) * (x1 - x0);
      for (int c = 0; c < 4; ++c) out[(size_t(y) * w + x) * 4 + c] = float(sum[c] / n);
    }
  }
  return out;
}

// Greedy word wrap to `width` pixels at `size`.
std::vector<std::string> wrap(const std::string& text, int width, int size) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    std::string candidate = line.empty() ? word : line + " " + word;
    OIIO::ROI box = OIIO::ImageBufAlgo::text_size(candidate, size, kFont);
    if (!line.empty() && box.defined() && box.width() > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

void ContactSheet::add(const std::string& scene, const std::string& description, const std::string& mode,
                       const RenderedImage& image) {
  auto row = std::find_if(rows_.begin(), rows_.end(), [&](const Row& r) { return r.scene == scene; });
  if (row == rows_.end()) {
    rows_.push_back({scene, description, {}});
    row = rows_.end() - 1;
  }
  Thumbnail t;
  t.mode = mode;
  t.width = std::min(thumbnail_width_, image.width);
  t.height = std::max(1u, uint32_t(std::lround(double(image.height) * t.width / image.width)));
  t.rgba = downsample(image, t.width, t.height);
  row->thumbnails.push_back(std::move(t));
}

bool ContactSheet::write(const std::filesystem::path& path, std::string* warning) const {
  const bool fonts = OIIO::ImageBufAlgo::text_size("Ag", kTextSize, kFont).defined();
  const int title_h = fonts ? kTitleSize + 6 : 0, line_h = fonts ? kTextSize + 4 : 0;
  size_t columns = 1;
  uint32_t cell_w = 1;
  for (const Row& row : rows_) {
    columns = std::max(columns, row.thumbnails.size());
    for (const Thumbnail& t : row.thumbnails) cell_w = std::max(cell_w, t.width);
  }
  const int width = 2 * kMargin + int(columns) * int(cell_w) + int(columns - 1) * kGap;
  const int text_w = width - 2 * kMargin;

  // Measure, then draw: each row is title, wrapped description, thumbnails, mode labels.
  std::vector<std::vector<std::string>> descriptions;
  int height = kMargin;
  for (const Row& row : rows_) {
    descriptions.push_back(fonts ? wrap(row.description, text_w, kTextSize) : std::vector<std::string>{});
    uint32_t tallest = 0;
    for (const Thumbnail& t : row.thumbnails) tallest = std::max(tallest, t.height);
    height += title_h + int(descriptions.back().size()) * line_h + 4 + int(tallest) + line_h + 2 * kGap;
  }
  height += kMargin - kGap;

  OIIO::ImageBuf sheet(OIIO::ImageSpec(width, height, 4, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::fill(sheet, kBackground);
  int y = kMargin;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    if (fonts) {
      OIIO::ImageBufAlgo::render_text(sheet, kMargin, y + kTitleSize, row.scene, kTitleSize, kFont, kTitleColor);
      y += title_h;
      for (const std::string& line : descriptions[r]) {
        OIIO::ImageBufAlgo::render_text(sheet, kMargin, y + kTextSize, line, kTextSize, kFont, kTextColor);
        y += line_h;
      }
    }
    y += 4;
    uint32_t tallest = 0;
    for (size_t i = 0; i < row.thumbnails.size(); ++i) {
      const Thumbnail& t = row.thumbnails[i];
      const int x = kMargin + int(i) * (int(cell_w) + kGap);
      OIIO::ImageBuf thumb(OIIO::ImageSpec(int(t.width), int(t.height), 4, OIIO::TypeDesc::FLOAT),
                           const_cast<float*>(t.rgba.data()));
      OIIO::ImageBufAlgo::paste(sheet, x, y, 0, 0, thumb);
      tallest = std::max(tallest, t.height);
    }
    y += int(tallest);
    if (fonts)
      for (size_t i = 0; i < row.thumbnails.size(); ++i)
        OIIO::ImageBufAlgo::render_text(sheet, kMargin + int(i) * (int(cell_w) + kGap), y + kTextSize + 2,
                                        row.thumbnails[i].mode, kTextSize, kFont, kTitleColor);
    y += line_h + 2 * kGap;
  }

  std::vector<float> pixels(size_t(width) * height * 4);
  sheet.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 4), OIIO::TypeDesc::FLOAT, pixels.data());
  writePngSrgb(path, uint32_t(width), uint32_t(height), pixels);
  if (!fonts && warning)
    *warning = "no labels: OpenImageIO found no " + std::string(kFont) + " font (apt-get install fonts-dejavu-core)";
  return fonts;
}

}  // namespace tf
