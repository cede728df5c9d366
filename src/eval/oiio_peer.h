// The CPU peer of the benchmark: OpenImageIO's TextureSystem filtering the scene's textures with
// the per-pixel (s, t) and derivatives of the G-buffer, trilinear and anisotropic (16). It reads
// the very mip chain the device built: each texture's levels are written with the `texfilter
// mips` writer (eval/mip_chain_writer) to a temporary tiled OpenEXR file (linear float), so it
// filters the same texels as the hardware and custom modes. Only the lookups are timed.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "eval/gbuffer_pass.h"
#include "render/scene_renderer.h"

namespace tf {

class Device;

enum class OiioMode { Trilinear, Aniso16 };

struct OiioPeerMode {
  OiioMode mode;
  const char* name;  // "oiio-trilinear", "oiio-aniso-16" (names a scene's bench.max_rmse may use)
};
inline constexpr OiioPeerMode kOiioPeerModes[] = {{OiioMode::Trilinear, "oiio-trilinear"},
                                                  {OiioMode::Aniso16, "oiio-aniso-16"}};

// Why the peer cannot filter this scene (3D textures), or nullopt.
std::optional<std::string> oiioPeerUnsupported(const SceneDesc& scene);

class OiioPeer {
 public:
  // Writes every object's texture (the renderer must have built mip chains) into `work_dir`.
  OiioPeer(const Device& device, const SceneRenderer& renderer, const std::filesystem::path& work_dir);
  ~OiioPeer();  // removes the files
  OiioPeer(const OiioPeer&) = delete;
  OiioPeer& operator=(const OiioPeer&) = delete;

  // Filters every covered pixel of `gbuffer` on `threads` threads (rows interleaved); uncovered
  // pixels get `background`. Returns linear RGBA; `wall_ms` gets the lookups' wall clock.
  std::vector<float> filter(const GBuffer& gbuffer, OiioMode mode, int threads, glm::vec4 background, double* wall_ms);

  // How the texture reached OIIO, for the report.
  std::string describe() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tf
