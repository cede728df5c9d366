// The in-memory scene: what a scene file (scenes/README.md) describes, after validation.
// Everything here is plain data; parsing lives in scene_parser, meshes in render/mesh.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/filter_mode.h"
#include "shared_types.h"

namespace tf {

enum class ColorSpace { Srgb, Linear };

enum class TextureSource { File, Procedural };

enum class ProceduralPattern {
  Checkerboard,       // 1D, 2D or 3D: alternating cells of color_a / color_b
  GridLines,          // 2D: lines of color_a on color_b
  ZonePlate,          // 2D: cos(k * r^2) rings, frequency rising to Nyquist at the edge
  ValueNoise,         // 1D, 2D or 3D: fractal value noise between color_a and color_b
  Ramp,               // 1D: piecewise-linear colour ramp through `stops`
  ReactionDiffusion,  // 2D: Gray-Scott system stepped by a compute shader (`reaction_diffusion`)
};

// Texel storage format of a texture on the device.
enum class TexelFormat { Rgba8, Rgba16, Rgba16F, Rgba32F };

struct RampStop {
  float position = 0.0f;  // in [0,1]
  glm::vec4 color{0.0f};
};

// Gray-Scott reaction-diffusion (texture/reaction_diffusion.h): u = 1, v = 0 everywhere but in
// `spots` discs (placed from `seed`) where u = 0.5, v = 0.25, then `steps` explicit Euler steps.
struct ReactionDiffusionDesc {
  int steps = 2000;
  float feed = 0.055f;
  float kill = 0.062f;
  float diffusion_u = 1.0f;
  float diffusion_v = 0.5f;
  float time_step = 1.0f;
  int spots = 16;
  float spot_radius = 0.05f;  // fraction of the texture width
};

struct ProceduralDesc {
  ProceduralPattern pattern = ProceduralPattern::Checkerboard;
  int cells = 8;             // checkerboard / grid: cells per axis
  float line_width = 0.05f;  // grid: fraction of a cell
  float frequency = 1.0f;    // zone plate: 1 = Nyquist reached at the edge
  int octaves = 4;           // value noise
  uint32_t seed = 1;         // value noise
  glm::vec4 color_a{1.0f};   // linear RGBA
  glm::vec4 color_b{0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<RampStop> stops;  // ramp
  ReactionDiffusionDesc reaction_diffusion;
};

struct TextureDesc {
  std::string name;
  TextureSource source = TextureSource::Procedural;
  int dimension = 2;  // 1, 2 or 3
  ColorSpace color_space = ColorSpace::Srgb;
  TexelFormat format = TexelFormat::Rgba8;  // for files: taken from the file unless given
  bool format_given = false;
  std::filesystem::path path;             // File: resolved against the scene file's folder
  bool sanitize = false;                  // File: replace NaN/Inf texels with 0 at load time
  std::array<uint32_t, 3> size{1, 1, 1};  // Procedural: texels per axis (unused axes are 1)
  ProceduralDesc procedural;
};

// The values are the shaders' WRAP_* (shared_types.h).
enum class WrapMode : uint32_t {
  Repeat = WRAP_REPEAT,
  MirroredRepeat = WRAP_MIRRORED_REPEAT,
  ClampToEdge = WRAP_CLAMP_TO_EDGE,
  ClampToBorder = WRAP_CLAMP_TO_BORDER,
};
enum class BorderColor { TransparentBlack, OpaqueBlack, OpaqueWhite };

struct SamplerDesc {
  std::array<WrapMode, 3> wrap{WrapMode::Repeat, WrapMode::Repeat, WrapMode::Repeat};
  float max_anisotropy = 16.0f;  // used by `hw-aniso` without a number
  float lod_bias = 0.0f;
  float min_lod = 0.0f;
  float max_lod = 1000.0f;
  BorderColor border_color = BorderColor::OpaqueBlack;
};

struct CameraDesc {
  glm::vec3 position{0.0f, 1.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_degrees = 60.0f;
  float near_plane = 0.1f;
  float far_plane = 100.0f;
};

enum class ShapeType { Plane, Quad, Cube, Sphere, Cylinder };

struct TransformDesc {
  glm::vec3 translate{0.0f};
  glm::vec3 rotate_degrees{0.0f};  // applied X, then Y, then Z
  glm::vec3 scale{1.0f};
};

struct ObjectDesc {
  ShapeType shape = ShapeType::Quad;
  std::string texture;  // name in SceneDesc::textures
  TransformDesc transform;
  glm::vec3 uv_scale{1.0f};  // (u,v) for 1D/2D textures, (u,v,w) of object space for 3D
  glm::vec3 uv_offset{0.0f};
  int segments = 32;  // sphere/cylinder: around the axis
  int rings = 16;     // sphere: pole to pole
};

enum class ShadingModel { Unlit, Lambert };
enum class Interpolation { Perspective, Affine };
// Where the custom filter modes take texture-coordinate derivatives from (DERIVATIVES_*).
enum class DerivativeSource : uint32_t { Screen = DERIVATIVES_SCREEN, Analytic = DERIVATIVES_ANALYTIC };

struct ShadingDesc {
  ShadingModel model = ShadingModel::Unlit;
  glm::vec3 light_direction{-0.3f, -1.0f, -0.5f};  // direction the light travels
  glm::vec3 light_color{1.0f};
  float ambient = 0.1f;
};

// What `texfilter bench` checks a scene against and how it builds the ground truth
// (scenes/README.md, "bench").
struct BenchDesc {
  std::optional<double> max_rmse;                  // the bound of every mode without its own
  std::map<std::string, double> max_rmse_by_mode;  // mode name (or CPU peer) -> bound
  uint32_t reference_samples = 256;                // K: at least this many samples per pixel
  float reference_density = 1.0f;                  // samples per texel along each pre-image edge
  uint32_t reference_max_axis = 256;               // strata per pixel axis at most
};

struct SceneDesc {
  std::string name;            // file stem, used in output file names
  std::filesystem::path file;  // the scene file, for messages
  std::string description;
  uint32_t width = 512;
  uint32_t height = 512;
  CameraDesc camera;
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};  // linear RGBA
  ShadingDesc shading;
  Interpolation interpolation = Interpolation::Perspective;
  DerivativeSource derivatives = DerivativeSource::Screen;
  SamplerDesc sampler;
  std::map<std::string, TextureDesc> textures;
  std::vector<ObjectDesc> objects;
  std::vector<FilterMode> filters;  // parsed against the registry and filter_modes, no duplicates
  std::vector<std::shared_ptr<const FilterModeRow>> declared_filter_modes;  // the scene's own (filter_modes)
  BenchDesc bench;
};

// Limits a scene may not exceed (a clear error instead of an out-of-memory kill).
inline constexpr size_t kMaxObjects = 4096;
inline constexpr size_t kMaxTextures = 64;
inline constexpr uint32_t kMaxImageSize = 16384;
inline constexpr int kMaxSegments = 1024;
inline constexpr size_t kMaxDescriptionBytes = 4096;   // `description`, drawn in the contact sheet
inline constexpr size_t kMaxDeclaredFilterModes = 32;  // `filter_modes`
// A declared mode's name: lower case, digits and '-', starting with a letter (it names files).
inline constexpr const char* kDeclaredFilterNamePattern = "^[a-z][a-z0-9-]{0,47}$";

}  // namespace tf
