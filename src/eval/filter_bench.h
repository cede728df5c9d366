// `texfilter bench`: every filter mode a scene lists (hardware and custom) and the OpenImageIO CPU
// peer, scored against the ground truth (eval/reference) in linear light — RMSE, PSNR, max error,
// NaN/Inf pixels — next to its cost: GPU timestamps around the draw and the submit-to-fence wall
// clock (one warm-up, then the median of the runs, taken round-robin over the modes), and the
// memory beyond the base texture.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "eval/image_metrics.h"
#include "eval/reference.h"
#include "scene/scene.h"

namespace tf {

class Device;
class ShaderLibrary;

// "far less than the best filter's error": the K vs 4K RMSE at most this fraction of it, or, where
// every mode is nearly exact (extreme magnification), at most this fraction of the reference's RMS
// value (a tenth of an 8-bit step for a mid-grey picture).
inline constexpr double kConvergenceFraction = 0.1;
inline constexpr double kConvergenceFloor = 1e-3;

struct BenchOptions {
  int runs = 5;          // timed runs after one warm-up
  bool cpu_peer = true;  // the OpenImageIO modes
  int peer_threads = 2;
  std::optional<uint32_t> reference_samples;   // overrides the scene's bench.reference_samples
  std::optional<float> reference_density;      // overrides bench.reference_density
  std::optional<uint32_t> reference_max_axis;  // overrides bench.reference_max_axis
  bool reference_area_only = false;            // the ground truth by area samples only (no row integrals)
  bool reference_rows_always = false;          // the rows wherever they apply (no per-pixel choice)
  bool reference_rows_at_any_scale = false;    // the rows even where they cannot pay their fixed costs
  // The device the ground truth is drawn on, when it is not the bench's own (a device without
  // shaderFloat64 cannot draw it; cli/bench_command.cpp picks one that can): the same scene is
  // built there too, and its G-buffer gives the coverage mask the errors are taken over.
  const Device* truth_device = nullptr;
  ShaderLibrary* truth_shaders = nullptr;
  std::filesystem::path work_dir = std::filesystem::temp_directory_path();  // the peer's texture files
  std::ostream* progress = nullptr;                                         // progress bar (a terminal)
  std::ostream* log = nullptr;                                              // one line per step
  // Receives every image (the reference as "reference", its first pass as "reference-K", the
  // coverage mask as "coverage", each mode by name), e.g. to write it.
  std::function<void(const std::string& name, uint32_t width, uint32_t height, const std::vector<float>& rgba)>
      on_image;
};

// Who filtered a bench mode: a hardware or custom mode on the device, or the CPU peer.
enum class ModeFamily { Hardware, Custom, Cpu };

// "hardware", "custom" or "cpu", as the reports (report.json's "family") name it.
const char* modeFamilyName(ModeFamily family);
ModeFamily modeFamilyOf(FilterFamily family);

struct ModeResult {
  std::string name;
  ModeFamily family = ModeFamily::Custom;
  ImageMetrics metrics;
  std::vector<double> gpu_ms_runs;  // empty for the CPU peer
  std::vector<double> wall_ms_runs;
  double gpu_ms = 0;  // medians
  double wall_ms = 0;
  uint64_t extra_bytes = 0;     // memory beyond the base texture (mip chain, SAT)
  double extra_ratio = 0;       // extra_bytes / base texture bytes
  std::string extra_what;       // "mip chain", "summed-area table", "" ...
  std::optional<double> bound;  // max RMSE the scene states for it
  bool pass = false;            // no NaN/Inf and within the bound
  // The time the table is sorted by: GPU timestamps for device modes, wall clock for the peer.
  double time_ms() const { return family == ModeFamily::Cpu ? wall_ms : gpu_ms; }
  // The fastest and slowest of the runs time_ms() is the median of.
  std::pair<double, double> timeRange() const;
};

struct SceneBench {
  std::string scene;
  std::string file;
  std::string description;
  uint32_t width = 0;
  uint32_t height = 0;
  uint64_t base_bytes = 0;  // level 0 of the scene's textures
  std::string device;
  std::string truth_device;       // where the ground truth was drawn, when not on `device`
  ReferenceImage reference;       // images dropped after scoring; the numbers stay
  std::vector<ModeResult> modes;  // sorted by time_ms()
  std::string peer_note;          // how the CPU peer was fed, or why it was left out
  // The footprints (G-buffer, texels of level 0) over the covered pixels: the longest pre-image
  // axis, the largest major/minor ratio of the footprint ellipse, and how many pixels have a
  // degenerate (zero-minor) or non-finite footprint.
  double max_major_texels = 0;
  double max_anisotropy = 0;
  uint64_t degenerate_footprints = 0;
  double best_rmse = 0;
  double reference_rms = 0;  // RMS of the reference's RGB over the covered pixels
  bool converged = false;    // K vs 4K RMSE <= max(kConvergenceFraction * best_rmse, kConvergenceFloor * RMS)
  bool pass = false;         // every mode within its bound and finite, the reference finite (convergence is
                             // reported beside it: a scene's bound cannot make the reference converge)
};

// Modes next to each other in a scene's time order (fastest first) whose runs' ranges overlap:
// with that spread, which of the two is faster is not settled by the run.
std::vector<std::pair<const ModeResult*, const ModeResult*>> uncertainOrderings(const SceneBench& scene);

// Runs the scene (rendered unlit, so a pixel is the filtered texel value the error is about).
SceneBench benchScene(const Device& device, ShaderLibrary& shaders, SceneDesc scene, const BenchOptions& options);

}  // namespace tf
