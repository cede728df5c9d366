// Golden images: tolerance files, 8-bit PNG reading and the comparison.
#include "eval/golden.h"

#include <fnmatch.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/nearest_name.h"
#include "core/printable_text.h"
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

namespace {

// The keys of a bounds object: the parser, the defaults' JSON and the schema read this one table.
struct ToleranceKey {
  const char* name;
  bool integer;  // an 8-bit step count 0..255; otherwise a fraction 0..1
  int GoldenTolerance::*steps;
  double GoldenTolerance::*fraction;
  const char* description;
};

const ToleranceKey kToleranceKeys[] = {
    {"max_channel_difference", true, &GoldenTolerance::max_channel_difference, nullptr,
     "A mode fails when more than max_fraction_beyond of its pixels differ by more than this (8-bit steps)"},
    {"max_fraction_beyond", false, nullptr, &GoldenTolerance::max_fraction_beyond,
     "The fraction of all pixels that may differ by more than max_channel_difference"},
    {"fail_block", true, &GoldenTolerance::fail_block, nullptr,
     "A mode fails when a fail_block x fail_block square of pixels all differ by more than max_channel_difference, "
     "whatever the fraction (0: off)"},
    {"hard_max_channel_difference", true, &GoldenTolerance::hard_max_channel_difference, nullptr,
     "A mode fails when any pixel differs by more than this, whatever the fraction (255: off)"},
    {"warn_channel_difference", true, &GoldenTolerance::warn_channel_difference, nullptr,
     "A mode warns (and passes) when more than warn_fraction_beyond of its pixels differ by more than this"},
    {"warn_fraction_beyond", false, nullptr, &GoldenTolerance::warn_fraction_beyond,
     "The fraction of all pixels that may differ by more than warn_channel_difference without a warning"},
};

std::vector<std::string> toleranceKeyNames(bool with_modes) {
  std::vector<std::string> names;
  for (const auto& key : kToleranceKeys) names.push_back(key.name);
  if (with_modes) names.push_back("modes");
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// Reads the bound keys of `object` over `tolerance`; `where` prefixes messages ("FILE: modes: hw-*").
void readBounds(const nlohmann::ordered_json& object, const std::string& where, bool top_level,
                GoldenTolerance& tolerance) {
  for (const auto& item : object.items()) {
    if (top_level && item.key() == "modes") continue;
    const ToleranceKey* key = nullptr;
    for (const auto& k : kToleranceKeys)
      if (item.key() == k.name) key = &k;
    if (!key)
      throw InputError(where + ": " + item.key() + ": unknown key" +
                       didYouMean(item.key(), toleranceKeyNames(top_level)) +
                       "; allowed here: " + joined(toleranceKeyNames(top_level)));
    const auto& v = item.value();
    if (key->integer) {
      if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() > 255)
        throw InputError(where + ": " + key->name + ": expected an integer from 0 to 255");
      tolerance.*(key->steps) = v.get<int>();
    } else {
      if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0))
        throw InputError(where + ": " + key->name + ": expected a number from 0 to 1");
      tolerance.*(key->fraction) = v.get<double>();
    }
  }
}

bool globMatches(const std::string& pattern, const std::string& name) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

}  // namespace

const GoldenTolerance& ToleranceFile::forMode(const std::string& mode) const {
  for (const auto& [pattern, tolerance] : modes)
    if (pattern == mode) return tolerance;
  for (const auto& [pattern, tolerance] : modes)
    if (globMatches(pattern, mode)) return tolerance;
  return scene;
}

ToleranceFile loadTolerance(const fs::path& file, const std::vector<std::string>* known_modes) {
  if (std::string reason = notRegularFileReason(file); !reason.empty())
    throw InputError(file.string() + ": the tolerance file " + reason);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the tolerance file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::ordered_json json;
  // nlohmann keeps the last of two equal keys without a word; the scene parser refuses them too.
  // Keys are told apart by the object they are in (a stack of the open objects' numbers).
  std::set<std::pair<int, std::string>> keys;
  std::vector<int> open_objects;
  int objects = 0;
  std::string duplicate;
  using Event = nlohmann::ordered_json::parse_event_t;
  auto seeKey = [&](int, Event event, nlohmann::ordered_json& parsed) {
    if (event == Event::object_start) open_objects.push_back(objects++);
    if (event == Event::object_end && !open_objects.empty()) open_objects.pop_back();
    if (event == Event::key && !open_objects.empty() &&
        !keys.insert({open_objects.back(), parsed.get<std::string>()}).second && duplicate.empty())
      duplicate = parsed.get<std::string>();
    return true;
  };
  try {
    json = nlohmann::ordered_json::parse(text.str(), seeKey);
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() +
                     ": malformed JSON (expected {\"max_channel_difference\": 5, "
                     "\"max_fraction_beyond\": 0.001})");
  }
  if (!duplicate.empty()) throw InputError(file.string() + ": " + duplicate + ": duplicate key");
  if (!json.is_object()) throw InputError(file.string() + ": expected a JSON object");
  ToleranceFile tolerance;
  readBounds(json, file.string(), true, tolerance.scene);
  if (auto modes = json.find("modes"); modes != json.end()) {
    if (!modes->is_object())
      throw InputError(file.string() + ": modes: expected an object of mode names or globs, each with its bounds");
    for (const auto& item : modes->items()) {
      const std::string where = file.string() + ": modes: " + item.key();
      if (item.key().empty()) throw InputError(file.string() + ": modes: an empty mode name");
      if (!item.value().is_object()) throw InputError(where + ": expected an object of bounds");
      bool matches = !known_modes;
      if (known_modes)
        for (const auto& mode : *known_modes) matches = matches || globMatches(item.key(), mode);
      if (!matches)
        throw InputError(where + ": names none of the scene's modes" + didYouMean(item.key(), *known_modes) +
                         "; the scene's modes and goldens: " + joined(*known_modes));
      GoldenTolerance bounds = tolerance.scene;
      readBounds(item.value(), where, false, bounds);
      tolerance.modes.emplace_back(item.key(), bounds);
    }
  }
  return tolerance;
}

nlohmann::ordered_json toleranceObject(const GoldenTolerance& tolerance) {
  nlohmann::ordered_json json;
  for (const auto& key : kToleranceKeys) {
    if (key.integer)
      json[key.name] = tolerance.*(key.steps);
    else
      json[key.name] = tolerance.*(key.fraction);
  }
  return json;
}

nlohmann::ordered_json toleranceSchema() {
  const GoldenTolerance defaults;
  nlohmann::ordered_json bounds{{"type", "object"}, {"additionalProperties", false}};
  for (const auto& key : kToleranceKeys) {
    nlohmann::ordered_json property{{"description", key.description}};
    if (key.integer)
      property.update({{"type", "integer"}, {"minimum", 0}, {"maximum", 255}, {"default", defaults.*(key.steps)}});
    else
      property.update({{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"default", defaults.*(key.fraction)}});
    bounds["properties"][key.name] = property;
  }
  nlohmann::ordered_json schema{{"$schema", "http://json-schema.org/draft-07/schema#"},
                                {"title", "texfilter check: a scene's tolerance.json"},
                                {"description", "Bounds of a scene's goldens (scenes/README.md, Golden tolerances)"}};
  schema.update(bounds);
  schema["properties"]["modes"] = {
      {"description", "Bounds of a mode, or of the modes a glob (fnmatch, \"hw-*\") matches, over the scene's"},
      {"type", "object"},
      {"propertyNames", {{"minLength", 1}}},
      {"additionalProperties", {{"$ref", "#/definitions/bounds"}}}};
  schema["definitions"]["bounds"] = bounds;
  return schema;
}

std::string toleranceJson(const GoldenTolerance& tolerance) { return toleranceObject(tolerance).dump(2) + "\n"; }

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
  // For the block rule: per pixel, how many pixels beyond end at it in its row (run), and how many
  // rows above it, itself included, have a run of at least fail_block there (column).
  const uint32_t block = uint32_t(tolerance.fail_block);
  std::vector<uint32_t> column(width, 0);
  for (uint32_t y = 0; y < height; ++y) {
    uint32_t run = 0;
    for (uint32_t x = 0; x < width; ++x) {
      const size_t p = size_t(y) * width + x;
      int worst = 0;
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(int(actual[p * 4 + c]) - int(golden.rgba[p * 4 + c])));
      result.max_difference = std::max(result.max_difference, worst);
      const bool beyond = worst > tolerance.max_channel_difference;
      result.beyond += beyond;
      result.hard_beyond += worst > tolerance.hard_max_channel_difference;
      result.warn_beyond += worst > tolerance.warn_channel_difference;
      run = beyond ? run + 1 : 0;
      column[x] = block > 0 && run >= block ? column[x] + 1 : 0;
      if (block > 0 && column[x] >= block) {
        if (result.blocks == 0) {
          result.block_x = x + 1 - block;
          result.block_y = y + 1 - block;
        }
        ++result.blocks;
      }
    }
  }
  result.fraction = result.pixels ? double(result.beyond) / double(result.pixels) : 0.0;
  result.fraction_fails = result.fraction > tolerance.max_fraction_beyond;
  result.hard_fails = result.hard_beyond > 0;
  result.block_fails = result.blocks > 0;
  result.pass = !result.fraction_fails && !result.hard_fails && !result.block_fails;
  result.warn = result.pass && result.pixels &&
                double(result.warn_beyond) / double(result.pixels) > tolerance.warn_fraction_beyond;
  return result;
}

std::string goldenFailureReasons(const GoldenComparison& c, const GoldenTolerance& tolerance) {
  std::vector<std::string> reasons;
  char line[256];
  if (c.fraction_fails) {
    std::snprintf(line, sizeof(line), "%llu of %llu pixels (%.4f%%) differ by more than %d/255, at most %.4f%% may",
                  static_cast<unsigned long long>(c.beyond), static_cast<unsigned long long>(c.pixels),
                  100.0 * c.fraction, tolerance.max_channel_difference, 100.0 * tolerance.max_fraction_beyond);
    reasons.push_back(line);
  }
  if (c.block_fails) {
    std::snprintf(line, sizeof(line), "a %dx%d patch at (%u, %u) differs by more than %d/255 in every pixel",
                  tolerance.fail_block, tolerance.fail_block, c.block_x, c.block_y, tolerance.max_channel_difference);
    reasons.push_back(line);
  }
  if (c.hard_fails) {
    std::snprintf(line, sizeof(line), "%llu pixel(s) differ by more than the hard cap %d/255",
                  static_cast<unsigned long long>(c.hard_beyond), tolerance.hard_max_channel_difference);
    reasons.push_back(line);
  }
  std::string text;
  for (const auto& reason : reasons) text += (text.empty() ? "" : "; ") + reason;
  if (!text.empty()) {
    std::snprintf(line, sizeof(line), " (max %d/255)", c.max_difference);
    text += line;
  }
  return text;
}

}  // namespace tf
