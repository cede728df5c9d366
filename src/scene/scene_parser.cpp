// Scene file reading and validation (format: scenes/README.md). Every check reports, on one line,
// the file, the JSON path of the value at fault and what was expected there.
#include "scene/scene_parser.h"

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/nearest_name.h"
#include "core/regular_file.h"
#include "scene/filter_registry.h"
#include "scene/scene_keys.h"
#include "scene/scene_names.h"

namespace tf {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t{16} << 20;  // 16 MiB
constexpr size_t kMaxJsonDepth = 64;
constexpr size_t kMaxRampStops = 256;
constexpr size_t kMaxTextureNameLength = 64;
constexpr uint64_t kMaxPixels = uint64_t{16384} * 16384;                  // image width * height
constexpr uint64_t kMaxTexels = uint64_t{kMaxImageSize} * kMaxImageSize;  // one procedural texture
constexpr int64_t kMaxCells = 65536;
constexpr size_t kMaxQuotedChars = 80;

// ---------------------------------------------------------------------------------------------
// Message formatting

// JSON-escaped and quoted, so user text (a key, a path) keeps a message on one line.
std::string quote(const std::string& text) { return json(text).dump(-1, ' ', false, json::error_handler_t::replace); }

// Control characters (a newline in a file name, say) would break the one-line promise.
std::string oneLine(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text;
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "infinity" : "-infinity";
  return json(value).dump();
}

// A short description of a JSON value, for "expected X, got Y".
std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return value.get<bool>() ? "true" : "false";
    case json::value_t::string: {
      const std::string& text = value.get_ref<const std::string&>();
      return "string " + quote(text.size() > kMaxQuotedChars ? text.substr(0, kMaxQuotedChars) + "..." : text);
    }
    case json::value_t::number_float: return formatNumber(value.get<double>());
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return value.dump();
    case json::value_t::array: return "an array of " + std::to_string(value.size()) + " element(s)";
    case json::value_t::object: return "an object";
    default: return value.type_name();
  }
}

template <typename Range>
std::string join(const Range& names) {
  std::string out;
  for (const auto& name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string countPhrase(size_t min, size_t max) {
  if (min == max) return std::to_string(min);
  if (max == min + 1) return std::to_string(min) + " or " + std::to_string(max);
  return std::to_string(min) + " to " + std::to_string(max);
}

// ---------------------------------------------------------------------------------------------
// JSON paths: `objects[2].transform.scale[1]`; keys that are not plain identifiers are quoted.

bool isPlainKey(const std::string& key) {
  auto plain = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  };
  return !key.empty() && std::all_of(key.begin(), key.end(), plain);
}

std::string childPath(const std::string& parent, const std::string& key) {
  if (!isPlainKey(key)) return parent + "[" + quote(key) + "]";
  return parent.empty() ? key : parent + "." + key;
}

std::string indexPath(const std::string& parent, size_t index) { return parent + "[" + std::to_string(index) + "]"; }

[[noreturn]] void throwAt(const fs::path& file, const std::string& path, const std::string& what) {
  throw InputError(oneLine(file.string() + ": " + (path.empty() ? "<root>" : path) + ": " + what));
}

[[noreturn]] void throwFile(const fs::path& file, const std::string& what) {
  throw InputError(oneLine(file.string() + ": " + what));
}

// ---------------------------------------------------------------------------------------------
// Cursors: a JSON value with its path, and an object whose keys were checked.

class Node {
 public:
  Node(const json& value, std::string path, const fs::path& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  const json& value() const { return *value_; }
  const std::string& path() const { return path_; }
  const fs::path& file() const { return *file_; }

  Node child(const std::string& key, const json& value) const { return Node(value, childPath(path_, key), *file_); }
  Node element(size_t index) const { return Node((*value_)[index], indexPath(path_, index), *file_); }

  [[noreturn]] void fail(const std::string& what) const { throwAt(*file_, path_, what); }
  [[noreturn]] void expected(const std::string& what) const { fail("expected " + what + ", got " + describe(*value_)); }

 private:
  const json* value_;
  std::string path_;
  const fs::path* file_;
};

// " (did you mean \"NAME\"?)" for the name of `names` nearest to a mistyped `word`, or "".
std::string nearestHint(const std::string& word, const std::vector<std::string>& names) {
  auto nearest = nearestName(word, names);
  return nearest ? " (did you mean " + quote(*nearest) + "?)" : std::string();
}

class ObjectNode {
 public:
  // Fails unless `node` is an object whose keys are all in `allowed` (typo protection).
  // `ignored` is accepted without being listed (the root's "$schema").
  ObjectNode(const Node& node, const KeyList& allowed, const std::string& unknownWhat = "unknown key",
             std::string_view ignored = {})
      : node_(node) {
    if (!node.value().is_object()) node.expected("an object");
    for (const auto& item : node.value().items()) {
      if (!ignored.empty() && item.key() == ignored) continue;
      if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end())
        node.child(item.key(), item.value())
            .fail(unknownWhat + nearestHint(item.key(), {allowed.begin(), allowed.end()}) +
                  "; allowed here: " + join(allowed));
    }
  }

  std::optional<Node> get(const std::string& key) const {
    auto it = node_.value().find(key);
    if (it == node_.value().end()) return std::nullopt;
    return node_.child(key, *it);
  }

  Node require(const std::string& key, const std::string& hint = "") const {
    if (auto found = get(key)) return *found;
    failAt(key, "required field is missing" + hint);
  }

  [[noreturn]] void failAt(const std::string& key, const std::string& what) const {
    throwAt(node_.file(), childPath(node_.path(), key), what);
  }

  const Node& node() const { return node_; }

 private:
  Node node_;
};

// ---------------------------------------------------------------------------------------------
// Scalars

// A finite number that fits a float and satisfies `ok`, else "expected <expectation>, got ...".
template <typename Pred>
float readFloatWhere(const Node& n, Pred ok, const std::string& expectation) {
  const json& v = n.value();
  double d = v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
  if (std::isfinite(d) && std::fabs(d) > FLT_MAX)
    n.fail("number " + formatNumber(d) + " is out of range for a 32-bit float");
  if (!std::isfinite(d) || !ok(static_cast<float>(d))) n.expected(expectation);
  return static_cast<float>(d);
}

float readFloat(const Node& n) {
  return readFloatWhere(
      n, [](float) { return true; }, "a finite number");
}
float readPositive(const Node& n) {
  return readFloatWhere(
      n, [](float x) { return x > 0.0f; }, "a positive finite number");
}
float readNonNegative(const Node& n) {
  return readFloatWhere(
      n, [](float x) { return x >= 0.0f; }, "a non-negative finite number");
}
float readUnit(const Node& n) {
  return readFloatWhere(
      n, [](float x) { return x >= 0.0f && x <= 1.0f; }, "a number from 0 to 1");
}

// An integral number (512 and 512.0 both count) in [lo, hi].
int64_t readInteger(const Node& n, int64_t lo, int64_t hi) {
  const json& v = n.value();
  auto bad = [&]() { n.expected("an integer from " + std::to_string(lo) + " to " + std::to_string(hi)); };
  if (!v.is_number()) bad();
  if (v.is_number_unsigned()) {
    uint64_t u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(hi) || static_cast<int64_t>(u) < lo) bad();
    return static_cast<int64_t>(u);
  }
  if (v.is_number_integer()) {
    int64_t i = v.get<int64_t>();
    if (i < lo || i > hi) bad();
    return i;
  }
  double d = v.get<double>();
  if (!std::isfinite(d) || std::floor(d) != d || d < static_cast<double>(lo) || d > static_cast<double>(hi)) bad();
  return static_cast<int64_t>(d);
}

const std::string& readString(const Node& n) {
  if (!n.value().is_string()) n.expected("a string");
  return n.value().get_ref<const std::string&>();
}

template <typename T, size_t N>
T readEnum(const Node& n, const Named<T> (&table)[N]) {
  if (n.value().is_string()) {
    const std::string& text = n.value().get_ref<const std::string&>();
    for (const auto& entry : table)
      if (entry.name == text) return entry.value;
  }
  std::vector<std::string_view> names;
  for (const auto& entry : table) names.push_back(entry.name);
  n.expected("one of " + join(names));
}

// ---------------------------------------------------------------------------------------------
// Arrays, vectors, colours

// An array of min..max elements, each read by `reader` (with its own `[i]` path).
template <typename Reader>
auto readArray(const Node& n, size_t min, size_t max, const std::string& what, Reader reader) {
  const json& v = n.value();
  if (!v.is_array() || v.size() < min || v.size() > max)
    n.expected("an array of " + countPhrase(min, max) + " " + what);
  std::vector<decltype(reader(n))> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i) out.push_back(reader(n.element(i)));
  return out;
}

glm::vec3 readVec3(const Node& n) {
  auto c = readArray(n, 3, 3, "numbers", readFloat);
  return {c[0], c[1], c[2]};
}

// [r,g,b] or (with alpha) [r,g,b,a]; linear, non-negative, alpha at most 1; 3 components: alpha 1.
glm::vec4 readColor(const Node& n, bool allowAlpha) {
  auto c = readArray(n, 3, allowAlpha ? 4 : 3, "non-negative numbers", readNonNegative);
  glm::vec4 color(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0f);
  if (color.a > 1.0f) n.element(3).expected("an alpha from 0 to 1");
  return color;
}

double length(const glm::dvec3& v) { return std::sqrt(glm::dot(v, v)); }

// ---------------------------------------------------------------------------------------------
// Top-level sections

void parseImage(const Node& n, SceneDesc& scene) {
  ObjectNode obj(n, sceneKeys(SceneObject::Image));
  if (auto v = obj.get("width")) scene.width = static_cast<uint32_t>(readInteger(*v, 1, kMaxImageSize));
  if (auto v = obj.get("height")) scene.height = static_cast<uint32_t>(readInteger(*v, 1, kMaxImageSize));
  if (uint64_t{scene.width} * scene.height > kMaxPixels)
    n.fail("image is " + std::to_string(scene.width) + " x " + std::to_string(scene.height) +
           " pixels; the limit is 16384 x 16384 pixels in all");
}

void checkCameraFrame(const ObjectNode& obj, const CameraDesc& camera) {
  glm::dvec3 position(camera.position), target(camera.target), up(camera.up);
  glm::dvec3 view = target - position;
  double extent = std::max({1.0, length(position), length(target)});
  if (length(view) <= 1e-6 * extent) obj.failAt("target", "camera position and target are the same point");
  if (length(up) == 0.0) obj.failAt("up", "up vector has zero length");
  if (length(glm::cross(view, up)) <= 1e-4 * length(view) * length(up))
    obj.failAt("up",
               "camera looks along its up vector (the view direction target - position is "
               "parallel to up)");
}

void parseCamera(const Node& n, CameraDesc& camera) {
  ObjectNode obj(n, sceneKeys(SceneObject::Camera));
  if (auto v = obj.get("position")) camera.position = readVec3(*v);
  if (auto v = obj.get("target")) camera.target = readVec3(*v);
  if (auto v = obj.get("up")) camera.up = readVec3(*v);
  if (auto v = obj.get("fov_y"))
    camera.fov_y_degrees = readFloatWhere(
        *v, [](float x) { return x > 0.0f && x < 180.0f; },
        "a vertical field of view in degrees, above 0 and below 180");
  if (auto v = obj.get("near")) camera.near_plane = readPositive(*v);
  if (auto v = obj.get("far")) camera.far_plane = readFloat(*v);
  if (!(camera.far_plane > camera.near_plane))
    obj.failAt(obj.get("far") ? "far" : "near", "far (" + formatNumber(camera.far_plane) +
                                                    ") must be greater than near (" + formatNumber(camera.near_plane) +
                                                    ")");
  checkCameraFrame(obj, camera);
}

void parseShading(const Node& n, ShadingDesc& shading) {
  ObjectNode obj(n, sceneKeys(SceneObject::Shading));
  if (auto v = obj.get("model")) shading.model = readEnum(*v, kShadingModels);
  if (auto v = obj.get("light_direction")) {
    shading.light_direction = readVec3(*v);
    if (length(glm::dvec3(shading.light_direction)) == 0.0) v->fail("light direction has zero length");
  }
  if (auto v = obj.get("light_color")) shading.light_color = glm::vec3(readColor(*v, false));
  if (auto v = obj.get("ambient")) shading.ambient = readUnit(*v);
}

// "repeat" for all axes, or ["repeat", "clamp_to_edge"(, ...)]: axes not listed repeat the last.
void parseWrap(const Node& n, std::array<WrapMode, 3>& wrap) {
  if (n.value().is_string()) {
    wrap.fill(readEnum(n, kWrapModes));
    return;
  }
  if (!n.value().is_array()) n.expected("a wrap mode name or an array of 1 to 3 names (u, v, w)");
  auto modes = readArray(n, 1, 3, "wrap mode names (u, v, w)", [](const Node& e) { return readEnum(e, kWrapModes); });
  for (size_t axis = 0; axis < 3; ++axis) wrap[axis] = modes[std::min(axis, modes.size() - 1)];
}

void parseSampler(const Node& n, SamplerDesc& sampler) {
  ObjectNode obj(n, sceneKeys(SceneObject::Sampler));
  if (auto v = obj.get("wrap")) parseWrap(*v, sampler.wrap);
  if (auto v = obj.get("max_anisotropy"))
    sampler.max_anisotropy = readFloatWhere(
        *v, [](float x) { return x >= 1.0f && x <= 16.0f; }, "a number from 1 to 16");
  if (auto v = obj.get("lod_bias")) sampler.lod_bias = readFloat(*v);
  if (auto v = obj.get("min_lod")) sampler.min_lod = readNonNegative(*v);
  if (auto v = obj.get("max_lod")) sampler.max_lod = readNonNegative(*v);
  if (sampler.min_lod > sampler.max_lod)
    obj.failAt(obj.get("min_lod") ? "min_lod" : "max_lod", "min_lod (" + formatNumber(sampler.min_lod) +
                                                               ") must not exceed max_lod (" +
                                                               formatNumber(sampler.max_lod) + ")");
  if (auto v = obj.get("border_color")) sampler.border_color = readEnum(*v, kBorderColors);
}

// ---------------------------------------------------------------------------------------------
// Textures

void checkTextureName(const Node& n, const std::string& name) {
  auto allowed = [](char c) { return isPlainKey(std::string(1, c)) || c == '.'; };
  if (name.empty() || name.size() > kMaxTextureNameLength || !std::all_of(name.begin(), name.end(), allowed))
    n.fail("a texture name must be 1 to 64 letters, digits, '_', '-' or '.'");
}

// `size` (texels per axis) and `dimension`: [w], [w,h] or [w,h,d] gives the dimension; with an
// explicit dimension, one size applies to every axis.
void parseTextureSize(const ObjectNode& obj, TextureDesc& tex) {
  Node sizeNode = obj.require("size", " (texels per axis, e.g. [256, 256])");
  auto size = readArray(sizeNode, 1, 3, "positive integer sizes",
                        [](const Node& e) { return static_cast<uint32_t>(readInteger(e, 1, kMaxImageSize)); });
  auto dimNode = obj.get("dimension");
  size_t dimension = dimNode ? static_cast<size_t>(readInteger(*dimNode, 1, 3)) : size.size();
  if (size.size() != 1 && size.size() != dimension)
    sizeNode.fail("has " + std::to_string(size.size()) + " sizes but dimension is " + std::to_string(dimension) +
                  "; give " + std::to_string(dimension) + " sizes, or one size for every axis");
  uint64_t texels = 1;
  for (size_t axis = 0; axis < dimension; ++axis) {
    tex.size[axis] = size.size() == 1 ? size[0] : size[axis];
    texels *= tex.size[axis];
  }
  if (texels > kMaxTexels)
    sizeNode.fail("texture has " + std::to_string(texels) + " texels; the limit is " + std::to_string(kMaxTexels) +
                  " (16384 x 16384)");
  tex.dimension = static_cast<int>(dimension);
}

void checkPatternDimension(const ObjectNode& obj, const TextureDesc& tex) {
  ProceduralPattern pattern = tex.procedural.pattern;
  int needed = pattern == ProceduralPattern::Ramp ? 1
               : (pattern == ProceduralPattern::GridLines || pattern == ProceduralPattern::ZonePlate ||
                  pattern == ProceduralPattern::ReactionDiffusion)
                   ? 2
                   : 0;
  if (needed != 0 && tex.dimension != needed)
    obj.failAt("pattern", "the " + obj.require("pattern").value().get<std::string>() + " pattern needs a " +
                              std::to_string(needed) + "D texture, but this texture is " +
                              std::to_string(tex.dimension) + "D");
}

RampStop parseStop(const Node& n) {
  ObjectNode obj(n, sceneKeys(SceneObject::RampStop));
  RampStop stop;
  stop.position = readUnit(obj.require("position"));
  stop.color = readColor(obj.require("color"), true);
  return stop;
}

std::vector<RampStop> parseStops(const Node& n) {
  auto stops = readArray(n, 2, kMaxRampStops, "stops ({\"position\", \"color\"})", parseStop);
  for (size_t i = 1; i < stops.size(); ++i)
    if (stops[i].position < stops[i - 1].position)
      n.element(i).fail("stop positions must not decrease: this stop is at " + formatNumber(stops[i].position) +
                        ", the previous one at " + formatNumber(stops[i - 1].position));
  return stops;
}

// The simulation's state is two vec2 buffers (within lavapipe's 128 MiB maxStorageBufferRange at
// 4096 x 4096) and its cost is steps * texels, bounded so a scene cannot ask for hours.
constexpr uint32_t kMaxReactionDiffusionSize = 4096;
constexpr uint64_t kMaxReactionDiffusionWork = uint64_t{1} << 32;  // steps * texels

void parseReactionDiffusion(const Node& n, TextureDesc& tex) {
  ObjectNode obj(n, sceneKeys(SceneObject::ReactionDiffusion));
  ReactionDiffusionDesc& rd = tex.procedural.reaction_diffusion;
  if (auto v = obj.get("steps")) rd.steps = static_cast<int>(readInteger(*v, 0, 100000));
  if (auto v = obj.get("feed")) rd.feed = readUnit(*v);
  if (auto v = obj.get("kill")) rd.kill = readUnit(*v);
  if (auto v = obj.get("diffusion")) {
    auto d = readArray(*v, 2, 2, "numbers from 0 to 1 (u, v)", readUnit);
    rd.diffusion_u = d[0];
    rd.diffusion_v = d[1];
  }
  if (auto v = obj.get("time_step"))
    rd.time_step = readFloatWhere(
        *v, [](float x) { return x > 0.0f && x <= 1.0f; }, "a number above 0 and at most 1");
  if (auto v = obj.get("spots")) rd.spots = static_cast<int>(readInteger(*v, 1, 256));
  if (auto v = obj.get("spot_radius"))
    rd.spot_radius = readFloatWhere(
        *v, [](float x) { return x > 0.0f && x <= 0.5f; }, "a fraction of the texture width, above 0 and at most 0.5");
}

void checkReactionDiffusionSize(const ObjectNode& obj, const TextureDesc& tex) {
  if (tex.size[0] > kMaxReactionDiffusionSize || tex.size[1] > kMaxReactionDiffusionSize)
    obj.failAt("size", "a reaction_diffusion texture is at most " + std::to_string(kMaxReactionDiffusionSize) + " x " +
                           std::to_string(kMaxReactionDiffusionSize) + " texels");
  uint64_t work = uint64_t(tex.size[0]) * tex.size[1] * uint64_t(tex.procedural.reaction_diffusion.steps);
  if (work > kMaxReactionDiffusionWork)
    obj.failAt("reaction_diffusion", "steps * texels is " + std::to_string(work) + "; the limit is " +
                                         std::to_string(kMaxReactionDiffusionWork) +
                                         " (fewer steps or a smaller size)");
}

// One budget for the whole scene: each texture within kMaxReactionDiffusionWork still let 64 of
// them ask for hours (one at the limit takes 140 s on lavapipe). Only textures an object uses are
// simulated, so only those count.
void checkReactionDiffusionBudget(const ObjectNode& obj, const SceneDesc& scene) {
  std::set<std::string> used;
  for (const auto& object : scene.objects) used.insert(object.texture);
  uint64_t work = 0;
  for (const auto& name : used) {
    const TextureDesc& tex = scene.textures.at(name);
    if (tex.source == TextureSource::Procedural && tex.procedural.pattern == ProceduralPattern::ReactionDiffusion)
      work += uint64_t(tex.size[0]) * tex.size[1] * uint64_t(tex.procedural.reaction_diffusion.steps);
  }
  if (work > kMaxReactionDiffusionWork)
    obj.failAt("textures", "the reaction_diffusion textures the objects use need " + std::to_string(work) +
                               " steps * texels together; the limit per scene is " +
                               std::to_string(kMaxReactionDiffusionWork));
}

void parseProcedural(const ObjectNode& obj, TextureDesc& tex) {
  ProceduralDesc& p = tex.procedural;
  if (auto v = obj.get("pattern")) p.pattern = readEnum(*v, kPatterns);
  parseTextureSize(obj, tex);
  checkPatternDimension(obj, tex);
  if (auto v = obj.get("cells")) p.cells = static_cast<int>(readInteger(*v, 1, kMaxCells));
  if (auto v = obj.get("line_width"))
    p.line_width = readFloatWhere(
        *v, [](float x) { return x > 0.0f && x <= 1.0f; }, "a fraction of a cell, above 0 and at most 1");
  if (auto v = obj.get("frequency")) p.frequency = readPositive(*v);
  if (auto v = obj.get("octaves")) p.octaves = static_cast<int>(readInteger(*v, 1, 16));
  if (auto v = obj.get("seed"))
    p.seed = static_cast<uint32_t>(readInteger(*v, 0, std::numeric_limits<uint32_t>::max()));
  if (auto v = obj.get("color_a")) p.color_a = readColor(*v, true);
  if (auto v = obj.get("color_b")) p.color_b = readColor(*v, true);
  if (p.pattern == ProceduralPattern::Ramp)
    p.stops = parseStops(obj.require("stops", " (the ramp pattern needs at least 2 stops)"));
  else if (obj.get("stops"))
    obj.failAt("stops", "only the ramp pattern uses stops");
  if (p.pattern == ProceduralPattern::ReactionDiffusion) {
    if (auto v = obj.get("reaction_diffusion")) parseReactionDiffusion(*v, tex);
    checkReactionDiffusionSize(obj, tex);
  } else if (obj.get("reaction_diffusion")) {
    obj.failAt("reaction_diffusion", "only the reaction_diffusion pattern takes simulation settings");
  }
}

void checkReadableFile(const Node& n, const fs::path& file) {
  std::error_code ec;
  fs::file_status status = fs::status(file, ec);
  if (status.type() == fs::file_type::not_found) n.fail("file not found: " + quote(file.string()));
  if (ec) n.fail("cannot access " + quote(file.string()) + ": " + ec.message());
  if (fs::is_directory(status)) n.fail(quote(file.string()) + " is a directory, expected an image file");
  // Before opening it: opening a FIFO for reading would block until a writer came.
  if (!fs::is_regular_file(status))
    n.fail(quote(file.string()) + " " + notRegularFileReason(file) + ", expected an image file");
  std::ifstream in(file, std::ios::binary);
  if (!in) n.fail("cannot open " + quote(file.string()) + " for reading: " + std::strerror(errno));
}

void parseFileTexture(const ObjectNode& obj, TextureDesc& tex) {
  Node pathNode = obj.require("path", " (the image file, relative to the scene file's folder)");
  const std::string& text = readString(pathNode);
  if (text.empty()) pathNode.expected("a non-empty file path");
  if (text.find('\0') != std::string::npos) pathNode.fail("file path contains a NUL character");
  fs::path path(text);
  if (path.is_relative()) path = (obj.node().file().parent_path() / path).lexically_normal();
  checkReadableFile(pathNode, path);
  tex.path = path;
  if (auto v = obj.get("sanitize")) {
    if (!v->value().is_boolean()) v->expected("true or false");
    tex.sanitize = v->value().get<bool>();
  }
  if (auto v = obj.get("dimension")) tex.dimension = static_cast<int>(readInteger(*v, 1, 2));
}

TextureDesc parseTexture(const Node& n, const std::string& name) {
  if (!n.value().is_object()) n.expected("a texture object");
  TextureDesc tex;
  tex.name = name;
  auto type = n.value().find("type");
  if (type != n.value().end()) tex.source = readEnum(n.child("type", *type), kTextureSources);
  bool file = tex.source == TextureSource::File;
  ObjectNode obj(n, sceneKeys(file ? SceneObject::FileTexture : SceneObject::ProceduralTexture),
                 file ? "unknown key for a file texture"
                      : "unknown key for a procedural texture (the default \"type\"; image files "
                        "need \"type\": \"file\")");
  if (auto v = obj.get("color_space")) tex.color_space = readEnum(*v, kColorSpaces);
  if (auto v = obj.get("format")) {
    tex.format = readEnum(*v, kFormats);
    tex.format_given = true;
  }
  if (file)
    parseFileTexture(obj, tex);
  else
    parseProcedural(obj, tex);
  return tex;
}

void parseTextures(const Node& n, SceneDesc& scene) {
  if (!n.value().is_object()) n.expected("an object mapping texture names to textures");
  if (n.value().empty()) n.fail("at least one texture is required");
  if (n.value().size() > kMaxTextures)
    n.fail("scene has " + std::to_string(n.value().size()) + " textures; the limit is " + std::to_string(kMaxTextures));
  for (const auto& item : n.value().items()) {
    Node texNode = n.child(item.key(), item.value());
    checkTextureName(texNode, item.key());
    scene.textures.emplace(item.key(), parseTexture(texNode, item.key()));
  }
}

// ---------------------------------------------------------------------------------------------
// Objects

// A positive scale, or 0, which flattens the object on that axis (degenerate, zero-area
// triangles, for the stress scenes); only per axis, so a uniform scale stays positive.
float readAxisScale(const Node& n) {
  if (n.value().is_number() && n.value().get<double>() == 0.0) return 0.0f;
  return readPositive(n);
}

void parseTransform(const Node& n, TransformDesc& transform) {
  ObjectNode obj(n, sceneKeys(SceneObject::Transform));
  if (auto v = obj.get("translate")) transform.translate = readVec3(*v);
  if (auto v = obj.get("rotate")) transform.rotate_degrees = readVec3(*v);
  if (auto v = obj.get("scale")) {
    if (v->value().is_number()) {
      transform.scale = glm::vec3(readPositive(*v));
    } else {
      if (!v->value().is_array()) v->expected("a positive number or an array of 3 positive numbers");
      auto s = readArray(*v, 3, 3, "positive numbers", readAxisScale);
      transform.scale = {s[0], s[1], s[2]};
    }
  }
}

// Texture coordinates are position * uv_scale + uv_offset, positions within the unit shapes.
// With uv_scale up to 2^16 (2^30 texel widths of a 16384-texel texture) they stay finite through every
// filter's footprint arithmetic; far beyond it they do not (uv_scale 1e10 on a 256-texel
// checker: NaN in two thirds of the pixels of aniso-16 and sat), and long before that a float
// coordinate no longer resolves a texel.
constexpr float kMaxUvMagnitude = 65536.0f;

float readUvScaleComponent(const Node& n) {
  return readFloatWhere(
      n, [](float x) { return x != 0.0f && std::fabs(x) <= kMaxUvMagnitude; },
      "a non-zero number from -65536 to 65536");
}

glm::vec3 readUvScale(const Node& n) {
  if (n.value().is_number()) return glm::vec3(readUvScaleComponent(n));
  if (!n.value().is_array()) n.expected("a non-zero number or an array of 2 or 3 non-zero numbers");
  auto s = readArray(n, 2, 3, "non-zero numbers from -65536 to 65536", readUvScaleComponent);
  return {s[0], s[1], s.size() == 3 ? s[2] : 1.0f};
}

// Under repeat the renderer takes whole periods off an offset in double precision (the stress
// scene offset_1e5.json); under clamping it does not, and an offset of 1e30 gave NaN in aniso-16
// and sat like a huge uv_scale, so offsets are bounded too, more loosely (2^20).
constexpr float kMaxUvOffset = 1048576.0f;

glm::vec3 readUvOffset(const Node& n) {
  auto o = readArray(n, 2, 3, "numbers from -1048576 to 1048576", [](const Node& e) {
    return readFloatWhere(
        e, [](float x) { return std::fabs(x) <= kMaxUvOffset; }, "a number from -1048576 to 1048576");
  });
  return {o[0], o[1], o.size() == 3 ? o[2] : 0.0f};
}

void checkTextureDefined(const Node& n, const std::string& texture, const SceneDesc& scene) {
  if (scene.textures.count(texture)) return;
  std::vector<std::string> names;
  for (const auto& entry : scene.textures) names.push_back(entry.first);
  n.fail("no texture named " + quote(texture) + " is defined; defined textures: " + join(names));
}

ObjectDesc parseObject(const Node& n, const SceneDesc& scene) {
  ObjectNode obj(n, sceneKeys(SceneObject::Object));
  ObjectDesc object;
  object.shape = readEnum(obj.require("shape"), kShapes);
  Node texNode = obj.require("texture", " (the name of a texture in \"textures\")");
  object.texture = readString(texNode);
  checkTextureDefined(texNode, object.texture, scene);
  if (auto v = obj.get("transform")) parseTransform(*v, object.transform);
  if (auto v = obj.get("uv_scale")) object.uv_scale = readUvScale(*v);
  if (auto v = obj.get("uv_offset")) object.uv_offset = readUvOffset(*v);
  bool round = object.shape == ShapeType::Sphere || object.shape == ShapeType::Cylinder;
  if (auto v = obj.get("segments")) {
    if (!round) v->fail("only sphere and cylinder objects have segments");
    object.segments = static_cast<int>(readInteger(*v, 3, kMaxSegments));
  }
  if (auto v = obj.get("rings")) {
    if (object.shape != ShapeType::Sphere) v->fail("only sphere objects have rings");
    object.rings = static_cast<int>(readInteger(*v, 2, kMaxSegments));
  }
  return object;
}

void parseObjects(const Node& n, SceneDesc& scene) {
  if (!n.value().is_array()) n.expected("an array of objects");
  // Before looking at any element, so a huge scene fails fast.
  if (n.value().size() > kMaxObjects)
    n.fail("scene has " + std::to_string(n.value().size()) + " objects; the limit is " + std::to_string(kMaxObjects));
  if (n.value().empty()) n.fail("at least one object is required");
  scene.objects.reserve(n.value().size());
  for (size_t i = 0; i < n.value().size(); ++i) scene.objects.push_back(parseObject(n.element(i), scene));
}

// ---------------------------------------------------------------------------------------------
// Filters

// A scene's own filter modes (docs/writing-a-filter.md): name -> {shader, needs, ...}.
bool validDeclaredName(const std::string& name) {
  if (name.empty() || name.size() > 48 || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

std::shared_ptr<const FilterModeRow> parseFilterModeDecl(const Node& n, const std::string& name,
                                                         const SceneDesc& scene) {
  ObjectNode obj(n, sceneKeys(SceneObject::FilterModeDecl));
  FilterModeRow row;
  row.name = name;
  row.family = FilterFamily::Custom;
  row.kind = FilterKind::UserShader;
  row.declared_by_scene = true;
  row.two_dimensional_only = true;
  row.summary = "declared by " + scene.file.filename().string();
  Node shaderNode = obj.require("shader", " (the filter's GLSL fragment shader, relative to the scene file)");
  const std::string& text = readString(shaderNode);
  if (text.empty()) shaderNode.expected("a non-empty file path");
  if (text.find('\0') != std::string::npos) shaderNode.fail("file path contains a NUL character");
  fs::path path(text);
  // The compiler takes a shader's stage from its file name: anything else would be compiled as
  // another stage and fail inside the interface's files.
  if (path.extension() != ".frag")
    shaderNode.fail(quote(text) + ": a filter is a fragment shader, and its file name ends in .frag");
  if (path.is_relative()) path = (n.file().parent_path() / path).lexically_normal();
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) shaderNode.fail("file not found: " + quote(path.string()));
  if (ec) shaderNode.fail("cannot access " + quote(path.string()) + ": " + ec.message());
  if (!fs::is_regular_file(status))
    shaderNode.fail(quote(path.string()) + " " + notRegularFileReason(path) + ", expected a GLSL fragment shader");
  row.fragment_shader = fs::absolute(path, ec).lexically_normal();
  if (auto v = obj.get("needs")) {
    if (!v->value().is_array()) v->expected("an array of \"mip_chain\" and \"sat\" (empty: level 0 only)");
    for (size_t i = 0; i < v->value().size(); ++i) {
      Node e = v->element(i);
      const std::string& need = readString(e);
      bool& flag = need == "mip_chain" ? row.needs_mip_chain : row.needs_sat;
      if (need != "mip_chain" && need != "sat") e.fail("unknown need " + quote(need) + "; expected mip_chain or sat");
      if (flag) e.fail(quote(need) + " is listed twice");
      flag = true;
    }
  }
  if (auto v = obj.get("two_dimensional_only")) {
    if (!v->value().is_boolean()) v->expected("true or false");
    row.two_dimensional_only = v->value().get<bool>();
  }
  if (auto v = obj.get("description")) {
    row.summary = readString(*v);
    if (row.summary.size() > 200) v->fail("is " + std::to_string(row.summary.size()) + " bytes; at most 200");
  }
  if (auto v = obj.get("compare_with")) {
    const std::string& partner = readString(*v);
    auto hw = parseFilterMode(partner);
    if (!hw || !hw->isHardware() || hw->name != partner)
      v->fail("expected a hardware mode (hw-nearest, hw-bilinear, ..., hw-aniso-N), got " + quote(partner));
    row.hardware_partner = partner;
    row.judgement = TwinJudgement::Conformance;
    if (auto psnr = obj.get("min_psnr_db")) {
      row.judgement = TwinJudgement::Psnr;
      row.min_psnr_db = readFloatWhere(
          *psnr, [](float x) { return x > 0.0f && x <= 200.0f; }, "a number of dB in (0, 200]");
    } else if (hw->traits().sampler.anisotropic) {
      v->fail("the conformance bound does not cover " + partner +
              " (the hardware's anisotropic filter is its own "
              "algorithm); add min_psnr_db to judge by PSNR");
    }
  } else if (obj.get("min_psnr_db")) {
    obj.failAt("min_psnr_db", "needs compare_with (the hardware mode to compare with)");
  }
  if (auto v = obj.get("max_rmse")) row.bench_max_rmse = readPositive(*v);
  return std::make_shared<const FilterModeRow>(std::move(row));
}

const KeyList kReservedPrefixes = {"hw-", "hwtap-", "oiio-"};

void parseFilterModeDecls(const Node& n, SceneDesc& scene) {
  if (!n.value().is_object()) n.expected("an object mapping filter mode names to {\"shader\": ...}");
  if (n.value().size() > kMaxDeclaredFilterModes)
    n.fail("declares " + std::to_string(n.value().size()) + " modes; at most " +
           std::to_string(kMaxDeclaredFilterModes));
  for (const auto& item : n.value().items()) {
    Node e = n.child(item.key(), item.value());
    const std::string& name = item.key();
    if (!validDeclaredName(name))
      e.fail("filter mode name " + quote(name) +
             ": expected a lower-case letter, then letters, digits or '-' (at most 48)");
    for (auto prefix : kReservedPrefixes)
      if (name.rfind(prefix, 0) == 0)
        e.fail("filter mode name " + quote(name) + ": the prefix " + std::string(prefix) + " is reserved");
    if (parseFilterMode(name) || name == "default" || name == "reference")
      e.fail("filter mode name " + quote(name) + " is taken by a built-in mode; choose another");
    auto row = parseFilterModeDecl(e, name, scene);
    if (row->bench_max_rmse) scene.bench.max_rmse_by_mode[name] = *row->bench_max_rmse;
    scene.declared_filter_modes.push_back(row);
  }
}

void parseFilters(const Node& n, SceneDesc& scene) {
  if (!n.value().is_array() || n.value().empty())
    n.expected("a non-empty array of filter mode names (" + describeFilterModes() + ")");
  for (size_t i = 0; i < n.value().size(); ++i) {
    Node e = n.element(i);
    const std::string& name = readString(e);
    auto mode = parseFilterMode(name, scene.declared_filter_modes);
    if (!mode)
      e.fail("unknown filter mode " + quote(name) + nearestHint(name, filterModeNames(scene.declared_filter_modes)) +
             "; available: " + describeFilterModes());
    if (std::find(scene.filters.begin(), scene.filters.end(), *mode) != scene.filters.end())
      e.fail("filter mode " + quote(name) + (name == mode->name ? "" : " (" + mode->name + ")") + " is listed twice");
    scene.filters.push_back(*mode);
  }
}

// ---------------------------------------------------------------------------------------------
// Benchmark settings

// The CPU peers `texfilter bench` adds to every 2D scene (src/eval/oiio_peer.h); a bound may name them.
const KeyList kCpuPeerModes = {"oiio-trilinear", "oiio-aniso-16"};

void parseMaxRmse(const Node& n, BenchDesc& bench, const std::vector<std::shared_ptr<const FilterModeRow>>& declared) {
  if (n.value().is_number()) {
    bench.max_rmse = readPositive(n);
    return;
  }
  if (!n.value().is_object())
    n.expected("a positive number or an object mapping mode names (and \"default\") to bounds");
  for (const auto& item : n.value().items()) {
    Node e = n.child(item.key(), item.value());
    double bound = readPositive(e);
    if (item.key() == "default") {
      bench.max_rmse = bound;
      continue;
    }
    auto mode = parseFilterMode(item.key(), declared);
    if (mode && mode->traits().bench_max_rmse)
      e.fail("the bound of " + quote(item.key()) + " is also given by its filter_modes entry; keep one");
    bool peer = std::find(kCpuPeerModes.begin(), kCpuPeerModes.end(), item.key()) != kCpuPeerModes.end();
    if (!peer && (!mode || mode->name != item.key()))
      e.fail("unknown filter mode " + quote(item.key()) + nearestHint(item.key(), filterModeNames(declared)) +
             "; expected \"default\", a filter mode (" + describeFilterModes() + ") or a CPU peer (" +
             join(kCpuPeerModes) + ")");
    bench.max_rmse_by_mode[item.key()] = bound;
  }
}

void parseBench(const Node& n, SceneDesc& scene) {
  BenchDesc& bench = scene.bench;
  ObjectNode obj(n, sceneKeys(SceneObject::Bench));
  if (auto v = obj.get("max_rmse")) parseMaxRmse(*v, bench, scene.declared_filter_modes);
  if (auto v = obj.get("reference_samples")) bench.reference_samples = static_cast<uint32_t>(readInteger(*v, 1, 65025));
  if (auto v = obj.get("reference_density"))
    bench.reference_density = readFloatWhere(
        *v, [](float x) { return x >= 0.0625f && x <= 64.0f; }, "a number from 0.0625 to 64 (samples per texel)");
  if (auto v = obj.get("reference_max_axis"))
    bench.reference_max_axis = static_cast<uint32_t>(readInteger(*v, 1, 4095));
}

// ---------------------------------------------------------------------------------------------
// Reading the file

// "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
std::string withoutExceptionTag(const std::string& what) {
  if (what.rfind("[json.exception.", 0) == 0) {
    size_t end = what.find("] ");
    if (end != std::string::npos) return what.substr(end + 2);
  }
  return what;
}

// A first, DOM-less pass over the text (nlohmann's SAX interface) that follows the parser's
// position, so syntax errors name a JSON path, and rejects duplicate keys (which nlohmann would
// silently collapse) and absurd nesting. (nlohmann's parser callbacks could do this in one pass,
// but they take quadratic time on long arrays of objects.)
class JsonChecker {
 public:
  explicit JsonChecker(const fs::path& file) : file_(file) {}

  bool null() { return elementDone(); }
  bool boolean(bool) { return elementDone(); }
  bool number_integer(json::number_integer_t) { return elementDone(); }
  bool number_unsigned(json::number_unsigned_t) { return elementDone(); }
  bool number_float(json::number_float_t, const json::string_t&) { return elementDone(); }
  bool string(json::string_t&) { return elementDone(); }
  bool binary(json::binary_t&) { return elementDone(); }
  bool start_object(std::size_t) { return open(true); }
  bool start_array(std::size_t) { return open(false); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& key) {
    Frame& frame = frames_.back();
    frame.key = key;
    frame.pending = true;
    if (!frame.keys.insert(key).second) throwAt(file_, path(), "duplicate key " + quote(key));
    return true;
  }

  // Syntax errors, and numbers such as 1e999 that overflow a double (out_of_range 406).
  bool parse_error(std::size_t position, const std::string&, const json::exception& e) {
    bool syntax = dynamic_cast<const json::parse_error*>(&e) != nullptr;
    throwAt(file_, path(),
            std::string(syntax ? "malformed JSON: " : "invalid JSON: ") + withoutExceptionTag(e.what()) + " (byte " +
                std::to_string(position) + ")");
  }

 private:
  struct Frame {
    bool object = false;
    std::set<std::string> keys;
    std::string key;
    bool pending = false;  // object: `key` was read, its value is not complete
    size_t count = 0;      // array: complete elements
  };

  bool open(bool object) {
    if (frames_.size() >= kMaxJsonDepth)
      throwAt(file_, path(), "JSON is nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
    Frame frame;
    frame.object = object;
    frames_.push_back(std::move(frame));
    return true;
  }

  bool close() {
    frames_.pop_back();
    return elementDone();
  }

  bool elementDone() {
    if (frames_.empty()) return true;
    Frame& frame = frames_.back();
    if (frame.object)
      frame.pending = false;
    else
      ++frame.count;
    return true;
  }

  // The path of the value being parsed (in an array: the element after the last complete one).
  std::string path() const {
    std::string out;
    for (const Frame& frame : frames_) {
      if (!frame.object)
        out = indexPath(out, frame.count);
      else if (frame.pending)
        out = childPath(out, frame.key);
      else
        break;
    }
    return out;
  }

  const fs::path& file_;
  std::vector<Frame> frames_;
};

json parseJsonText(const std::string& text, const fs::path& file) {
  JsonChecker checker(file);
  json::sax_parse(text, &checker);  // throws InputError on any problem
  try {
    return json::parse(text);
  } catch (const json::exception& e) {  // not expected after the first pass
    throwFile(file, "malformed JSON: " + withoutExceptionTag(e.what()));
  }
}

std::string readSceneText(const fs::path& file) {
  std::error_code ec;
  fs::file_status status = fs::status(file, ec);
  if (status.type() == fs::file_type::not_found) throwFile(file, "no such scene file");
  if (ec) throwFile(file, "cannot access the scene file: " + ec.message());
  if (fs::is_directory(status)) throwFile(file, "is a directory, expected a scene file (JSON)");
  if (!fs::is_regular_file(status)) throwFile(file, "is not a regular file, expected a scene file (JSON)");
  std::uintmax_t size = fs::file_size(file, ec);
  if (ec) throwFile(file, "cannot read the scene file's size: " + ec.message());
  if (size == 0) throwFile(file, "the scene file is empty (0 bytes), expected a JSON object");
  if (size > kMaxSceneFileBytes)
    throwFile(file, "the scene file is " + std::to_string(size) + " bytes; the limit is " +
                        std::to_string(kMaxSceneFileBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throwFile(file, std::string("cannot open the scene file for reading: ") + std::strerror(errno));
  std::string text(static_cast<size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.bad()) throwFile(file, "error while reading the scene file");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.empty()) throwFile(file, "the scene file is empty (0 bytes), expected a JSON object");
  return text;
}

SceneDesc parseSceneRoot(const json& root, const fs::path& file) {
  ObjectNode obj(Node(root, "", file), sceneKeys(SceneObject::Root), "unknown key", kSchemaKey);
  SceneDesc scene;
  scene.name = file.stem().string();
  scene.file = file;
  if (auto v = obj.get("description")) scene.description = readString(*v);
  if (scene.description.size() > kMaxDescriptionBytes)  // a 300 KB one took 96 s and 3.4 GB in the contact sheet
    obj.failAt("description", "is " + std::to_string(scene.description.size()) + " bytes; at most " +
                                  std::to_string(kMaxDescriptionBytes) + " (it is drawn in the contact sheet)");
  if (auto v = obj.get("image")) parseImage(*v, scene);
  if (auto v = obj.get("camera")) parseCamera(*v, scene.camera);
  if (auto v = obj.get("background")) scene.background = readColor(*v, true);
  if (auto v = obj.get("interpolation")) scene.interpolation = readEnum(*v, kInterpolations);
  if (auto v = obj.get("derivatives")) scene.derivatives = readEnum(*v, kDerivativeSources);
  if (auto v = obj.get("shading")) parseShading(*v, scene.shading);
  if (auto v = obj.get("sampler")) parseSampler(*v, scene.sampler);
  parseTextures(obj.require("textures", " (an object mapping texture names to textures)"), scene);
  parseObjects(obj.require("objects", " (an array of objects)"), scene);
  checkReactionDiffusionBudget(obj, scene);
  if (auto v = obj.get("filter_modes")) parseFilterModeDecls(*v, scene);
  parseFilters(obj.require("filters", " (an array of filter mode names)"), scene);
  if (auto v = obj.get("bench")) parseBench(*v, scene);
  return scene;
}

}  // namespace

SceneDesc parseScene(const nlohmann::json& root, const std::filesystem::path& file) {
  try {
    return parseSceneRoot(root, file);
  } catch (const json::exception& e) {  // a check missed above; still bad input, still one line
    throwFile(file, "invalid scene: " + withoutExceptionTag(e.what()));
  }
}

SceneDesc parseSceneText(const std::string& text, const std::filesystem::path& file) {
  return parseScene(parseJsonText(text, file), file);
}

SceneDesc loadSceneFile(const std::filesystem::path& file) {
  return parseScene(parseJsonText(readSceneText(file), file), file);
}

}  // namespace tf
