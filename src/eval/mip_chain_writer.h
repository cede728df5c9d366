// Writes a mip chain as one multi-level file that OpenImageIO (oiiotool --info -v, maketx's
// readers, the texture system) reads back level by level: tiled TIFF or OpenEXR, written under a
// temporary name in the same folder and renamed.
#pragma once

#include <filesystem>
#include <vector>

#include "scene/scene.h"
#include "texture/image_file.h"

namespace tf {

// True for the extensions writeMipChainFile handles (.tif, .tiff, .exr).
bool isMipChainFileType(const std::filesystem::path& path);

// levels: level 0 first, each max(1, floor(size/2)) of the one above, 2D (depth 1). TIFF keeps the
// texels as stored (sRGB bytes stay sRGB, tagged as such); EXR gets linear values (sRGB decoded,
// unorm as fractions; half stays half, everything else float). Throws InputError naming the file.
// `uncompressed`: no compression (scratch files: zip takes ~30x longer than the write).
void writeMipChainFile(const std::filesystem::path& path, const std::vector<TexelImage>& levels, ColorSpace color_space,
                       bool uncompressed = false);

}  // namespace tf
