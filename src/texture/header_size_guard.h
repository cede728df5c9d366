// A guard in front of the image libraries for sizes a file states but does not hold. OpenEXR 3.1
// allocates each header attribute, and libpng 1.6 each ancillary chunk, at the size the file
// states before checking that the file holds that many bytes: files of a few hundred bytes found
// by fuzzing (tests/data/fuzz/image/) made them allocate 1.77 GB, 2.0 GB and 1.97 GB. This walks
// an OpenEXR file's header(s) (name, type, size; values skipped, except that a value OpenEXR reads
// a length of its own from must have the stated size, or OpenEXR would read the next attribute
// from elsewhere) and a PNG file's chunks (length, type; data skipped) and reports a size that
// runs past the end of the file or disagrees with its value. It also walks a JPEG file's markers
// to its end-of-image marker (texture/jpeg_structure.h), and a TIFF file's strips and tiles against its size:
// libjpeg 6.2 fills a JPEG cut short with grey with only a warning, libtiff fails on a strip past the end, and
// OpenImageIO 2.4 reports success for both. Everything else is left to the libraries (GIF and the other formats are
// refused before this, texture/image_formats.h).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace tf {

// For a file that starts with the OpenEXR, PNG, JPEG or TIFF signature: what is wrong with the
// sizes its structure states, as "not a valid <format> file: ...". std::nullopt for other files
// and for sizes that fit.
std::optional<std::string> headerSizeProblem(const std::filesystem::path& path);

}  // namespace tf
