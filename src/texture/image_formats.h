// The image formats texfilter accepts for textures (and `mips`/`sat` inputs): PNG, JPEG, OpenEXR,
// TIFF (with maketx's .tx) and Radiance HDR, recognised by their first bytes whatever the file
// is called. Every other format is refused before a decoder sees the file: OpenImageIO 2.4's
// readers of other formats corrupt the heap (BMP, an RLE8 header), crash (DDS, zero bit masks)
// or render truncated files as if whole (DDS, ICO, IFF, Zfile). The accepted ones are decoded by
// the reader of that format only (OpenImageIO would otherwise try every reader in turn).
#pragma once

#include <filesystem>
#include <string>

namespace tf {

enum class ImageFileFormat { Png, Jpeg, OpenExr, Tiff, RadianceHdr };

// "PNG, JPEG, OpenEXR, TIFF or Radiance HDR", for messages and documentation.
const char* acceptedImageFormatList();
// OpenImageIO's name of the format's reader ("png", "jpeg", "openexr", "tiff", "hdr").
const char* oiioReaderName(ImageFileFormat format);

// The format of `path` from its first bytes. Throws InputError `where` + "... is not an accepted
// texture format ..." naming the format where it is a known other one (BMP, DDS, GIF, ...).
ImageFileFormat acceptedImageFormat(const std::filesystem::path& path, const std::string& where);

}  // namespace tf
