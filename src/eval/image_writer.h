// Writes rendered images: 8-bit sRGB PNG for people, linear float EXR for tools. Each file is
// written under a temporary name in the same folder and renamed, so no half-written file stays.
#pragma once

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "eval/run_info.h"

namespace tf {

struct RenderedImage;

// rgba: linear float RGBA, row 0 at the top.
// The 8-bit sRGB bytes writePngSrgb stores (colour encoded, alpha linear, NaN/Inf as 0), so a
// comparison with a PNG on disk sees exactly what the file would hold.
std::vector<uint8_t> encodeSrgb8(const std::vector<float>& rgba);
// Writes 8-bit RGBA bytes as they are (already encoded), e.g. a difference image. Every image
// carries Software and the build's commit; `tags` add the scene, mode and device it shows.
void writePngRgba8(const std::filesystem::path& path, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
                   const ImageTags& tags = {});
void writePngSrgb(const std::filesystem::path& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                  const ImageTags& tags = {});
void writeExrLinear(const std::filesystem::path& path, uint32_t width, uint32_t height, const std::vector<float>& rgba,
                    const ImageTags& tags = {});

// The pieces of write-then-rename, for writers of their own (several subimages): the temporary
// name beside `path` (hidden, with this process's id, the same extension so OpenImageIO picks the
// same format), and the rename into place (on failure the temporary file is removed and an
// OutputError naming `path` thrown). eval/output_file.h writes finished bytes with both.
std::filesystem::path partialPathFor(const std::filesystem::path& path);
void moveIntoPlace(const std::filesystem::path& temp, const std::filesystem::path& path);

// Writes one image described by `spec` (attributes included; Software and the commit are added
// where `spec` has no Software) from `data` the same way.
void writeImageAtomically(const std::filesystem::path& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc data_type,
                          const void* data);

// Writes a text file (JSON, Markdown) the same way: temporary name, then rename.
void writeTextAtomically(const std::filesystem::path& path, const std::string& text);

// Creates `dir` if needed and checks it can be written to; throws InputError otherwise.
void ensureWritableDirectory(const std::filesystem::path& dir);

}  // namespace tf
