// A contact sheet: one PNG of labelled thumbnails, a row per scene (its name and description
// above, each filter mode's thumbnail with the mode's name below), for `texfilter render` of
// several scenes such as scenes/gallery/*.json. Labels are drawn by OpenImageIO's render_text
// with the DejaVu Sans font (Debian's fonts-dejavu-core, in tools/deps.sh).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tf {

struct RenderedImage;

class ContactSheet {
 public:
  explicit ContactSheet(uint32_t thumbnail_width = 256) : thumbnail_width_(thumbnail_width) {}

  // Adds a thumbnail of `image` (linear RGBA) to the row of `scene` (rows keep the order in
  // which their scenes first appear).
  void add(const std::string& scene, const std::string& description, const std::string& mode,
           const RenderedImage& image);

  // Writes the sheet as an 8-bit sRGB PNG (temporary name, then rename). Throws InputError when
  // the file cannot be written; returns false when no font was found, after writing the sheet
  // without labels (the reason is in `warning`).
  bool write(const std::filesystem::path& path, std::string* warning = nullptr) const;

 private:
  struct Thumbnail {
    std::string mode;
    uint32_t width = 0, height = 0;
    std::vector<float> rgba;  // linear
  };
  struct Row {
    std::string scene, description;
    std::vector<Thumbnail> thumbnails;
  };
  uint32_t thumbnail_width_;
  std::vector<Row> rows_;
};

}  // namespace tf
