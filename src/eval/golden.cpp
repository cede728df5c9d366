// Golden images: tolerance files, 8-bit PNG reading and the comparison.
#include "eval/golden.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/regular_file.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

// OpenImageIO's message (often several lines) as one bounded line.
std::string boundedOneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return printableText(text, 300);
}

}  // namespace

GoldenTolerance loadTolerance(const fs::path& file) {
  if (std::string reason = notRegularFileReason(file); !reason.empty())
    throw InputError(file.string() + ": the tolerance file " + reason);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the tolerance file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json json;
  std::set<std::string> keys;
  std::string duplicate;
  // nlohmann keeps the last of two equal keys without a word; the scene parser refuses them too.
  auto seeKey = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    if (event == nlohmann::json::parse_event_t::key && depth == 1 && !keys.insert(parsed.get<std::string>()).second &&
        duplicate.empty())
      duplicate = parsed.get<std::string>();
    return true;
  };
  try {
    json = nlohmann::json::parse(text.str(), seeKey);
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() +
                     ": malformed JSON (expected {\"max_channel_difference\": 5, "
                     "\"max_fraction_beyond\": 0.001})");
  }
  if (!duplicate.empty()) throw InputError(file.string() + ": " + duplicate + ": duplicate key");
  if (!json.is_object()) throw InputError(file.string() + ": expected a JSON object");
  GoldenTolerance tolerance;
  for (const auto& item : json.items()) {
    const auto& v = item.value();
    if (item.key() == "max_channel_difference") {
      if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() > 255)
        throw InputError(file.string() + ": max_channel_difference: expected an integer from 0 to 255");
      tolerance.max_channel_difference = v.get<int>();
    } else if (item.key() == "max_fraction_beyond") {
      if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0))
        throw InputError(file.string() + ": max_fraction_beyond: expected a number from 0 to 1");
      tolerance.max_fraction_beyond = v.get<double>();
    } else {
      throw InputError(file.string() + ": " + item.key() +
                       ": unknown key; allowed here: max_channel_difference, max_fraction_beyond");
    }
  }
  return tolerance;
}

std::string toleranceJson(const GoldenTolerance& tolerance) {
  nlohmann::ordered_json json;
  json["max_channel_difference"] = tolerance.max_channel_difference;
  json["max_fraction_beyond"] = tolerance.max_fraction_beyond;
  return json.dump(2) + "\n";
}

Png8 readPng8(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string() + ": golden image not found");
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw InputError(file.string() + ": cannot read the golden image: " + boundedOneLine(OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.width > 16384 || spec.height > 16384 || spec.nchannels < 1)
    throw InputError(file.string() + ": the golden image is " + std::to_string(spec.width) + "x" +
                     std::to_string(spec.height) + " with " + std::to_string(spec.nchannels) + " channel(s)");
  Png8 png;
  png.width = uint32_t(spec.width);
  png.height = uint32_t(spec.height);
  const int channels = std::min(spec.nchannels, 4);
  std::vector<uint8_t> raw(size_t(png.width) * png.height * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data()))
    throw InputError(file.string() + ": cannot decode the golden image: " + boundedOneLine(in->geterror()));
  png.rgba.resize(size_t(png.width) * png.height * 4);
  for (size_t p = 0; p < size_t(png.width) * png.height; ++p) {
    const uint8_t* s = &raw[p * channels];
    uint8_t* d = &png.rgba[p * 4];
    d[0] = s[0];
    d[1] = channels >= 3 ? s[1] : s[0];
    d[2] = channels >= 3 ? s[2] : s[0];
    d[3] = channels == 4 ? s[3] : channels == 2 ? s[1] : 255;
  }
  return png;
}

GoldenComparison compareWithGolden(const std::vector<uint8_t>& actual, uint32_t width, uint32_t height,
                                   const Png8& golden, const GoldenTolerance& tolerance) {
  GoldenComparison result;
  result.pixels = uint64_t(width) * height;
  if (width != golden.width || height != golden.height || actual.size() != golden.rgba.size()) {
    result.size_matches = false;
    return result;
  }
  for (size_t p = 0; p < result.pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(actual[p * 4 + c]) - int(golden.rgba[p * 4 + c])));
    result.max_difference = std::max(result.max_difference, worst);
    result.beyond += worst > tolerance.max_channel_difference;
  }
  result.fraction = result.pixels ? double(result.beyond) / double(result.pixels) : 0.0;
  result.pass = result.fraction <= tolerance.max_fraction_beyond;
  return result;
}

}  // namespace tf
