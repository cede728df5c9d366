// The allow-list of image_formats.h: each accepted format's signature, and the signatures of
// common other formats (only to name them in the refusal).
#include "texture/image_formats.h"

#include <cstring>
#include <fstream>

#include "core/errors.h"

namespace tf {

namespace {

bool startsWith(const std::string& head, const char* prefix, size_t length) {
  return head.size() >= length && std::memcmp(head.data(), prefix, length) == 0;
}

// A format the list does not accept, named from its signature; empty when it is not recognised.
std::string otherFormatName(const std::string& h) {
  struct Signature {
    const char* bytes;
    size_t length;
    const char* name;
  };
  static const Signature kOthers[] = {{"BM", 2, "BMP"},
                                      {"DDS ", 4, "DDS"},
                                      {"GIF8", 4, "GIF"},
                                      {"\0\0\1\0", 4, "ICO"},
                                      {"FORM", 4, "IFF"},
                                      {"8BPS", 4, "PSD"},
                                      {"\xab\x67\x08\x2f", 4, "Zfile"},
                                      {"\x2f\x08\x67\xab", 4, "Zfile"},
                                      {"\x01\xda", 2, "SGI"},
                                      {"SIMPLE", 6, "FITS"},
                                      {"\x80\x2a\x5f\xd7", 4, "Cineon"},
                                      {"SDPX", 4, "DPX"},
                                      {"XPDS", 4, "DPX"},
                                      {"\x53\x80\xf6\x34", 4, "Softimage PIC"},
                                      {"gimp xcf", 8, "GIMP XCF"},
                                      {"\0\0\0\x0cjP  ", 8, "JPEG 2000"},
                                      {"\xff\x4f\xff\x51", 4, "JPEG 2000"},
                                      {"\0\0\0\x0cJXL ", 8, "JPEG XL"},
                                      {"\xff\x0a", 2, "JPEG XL"},
                                      {"qoif", 4, "QOI"}};
  for (const Signature& s : kOthers)
    if (startsWith(h, s.bytes, s.length)) return s.name;
  if (h.size() >= 12 && std::memcmp(h.data(), "RIFF", 4) == 0 && std::memcmp(h.data() + 8, "WEBP", 4) == 0)
    return "WebP";
  if (h.size() >= 12 && std::memcmp(h.data() + 4, "ftyp", 4) == 0) return "HEIF/AVIF";
  if (h.size() >= 2 && h[0] == 'P' && h[1] >= '1' && h[1] <= '7') return "PNM";
  return {};
}

}  // namespace

const char* acceptedImageFormatList() { return "PNG, JPEG, OpenEXR, TIFF or Radiance HDR"; }

const char* oiioReaderName(ImageFileFormat format) {
  switch (format) {
    case ImageFileFormat::Png: return "png";
    case ImageFileFormat::Jpeg: return "jpeg";
    case ImageFileFormat::OpenExr: return "openexr";
    case ImageFileFormat::Tiff: return "tiff";
    case ImageFileFormat::RadianceHdr: return "hdr";
  }
  return "png";
}

ImageFileFormat acceptedImageFormat(const std::filesystem::path& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  char bytes[16] = {};
  in.read(bytes, sizeof(bytes));
  const std::string head(bytes, size_t(in.gcount()));
  if (startsWith(head, "\x89PNG\r\n\x1a\n", 8)) return ImageFileFormat::Png;
  if (startsWith(head, "\xff\xd8\xff", 3)) return ImageFileFormat::Jpeg;
  if (startsWith(head, "\x76\x2f\x31\x01", 4)) return ImageFileFormat::OpenExr;
  if (startsWith(head, "II\x2a\0", 4) || startsWith(head, "MM\0\x2a", 4) || startsWith(head, "II\x2b\0", 4) ||
      startsWith(head, "MM\0\x2b", 4))
    return ImageFileFormat::Tiff;
  if (startsWith(head, "#?RADIANCE", 10) || startsWith(head, "#?RGBE", 6)) return ImageFileFormat::RadianceHdr;
  const std::string other = otherFormatName(head);
  const std::string accepted = std::string("texture files must be ") + acceptedImageFormatList() +
                               ", recognised by their first bytes, not their name";
  if (!other.empty()) throw InputError(where + other + " files are not accepted (" + accepted + ")");
  throw InputError(where + "not an accepted image format (" + accepted + ")");
}

}  // namespace tf
