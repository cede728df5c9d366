// Renders a scene's custom mode on the device and the same mode with its CPU twin from the
// G-buffer, and measures how far apart they are.
#pragma once

#include <gtest/gtest.h>

#include "eval/gbuffer_pass.h"
#include "filters/cpu_filters.h"
#include "render/scene_renderer.h"

namespace tf::test {

struct TwinComparison {
  int pixels = 0;        // covered pixels compared
  int outside = 0;       // pixels whose max channel difference exceeds the tolerance
  double max_error = 0;  // over the pixels within the tolerance
  double worst = 0;      // over all pixels
  int non_finite = 0;    // device pixels that are NaN/Inf where the G-buffer coordinate is finite
  int unbounded = 0;     // pixels whose G-buffer coordinate is not finite (skipped)
};

inline bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline TwinComparison compareWithTwin(const Device& device, ShaderLibrary& shaders, const SceneDesc& scene,
                                      const std::string& mode_name, double tolerance) {
  FilterMode mode = *parseFilterMode(mode_name);
  SceneRenderer renderer(device, shaders, scene, {mode});
  RenderedImage gpu = renderer.render(mode);
  GBuffer g = renderGBuffer(renderer);
  std::vector<CpuTexture> textures;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    textures.push_back(readBackTexture(device, renderer.objectTexture(i), scene.sampler));
  LodParams lod = lodParamsOf(scene.sampler);
  int max_aniso = mode.max_anisotropy > 0 ? mode.max_anisotropy : int(scene.sampler.max_anisotropy);
  TwinComparison result;
  for (uint32_t y = 0; y < g.height; ++y)
    for (uint32_t x = 0; x < g.width; ++x) {
      int object = g.object(x, y);
      if (object < 0) continue;
      if (!finite(g.at(g.coord, x, y))) {
        ++result.unbounded;
        continue;
      }
      CpuFootprint f{glm::dvec3(g.at(g.coord, x, y)), glm::dvec3(g.at(g.dx, x, y)), glm::dvec3(g.at(g.dy, x, y))};
      glm::dvec4 want = cpuFilter(mode, textures[object], f, lod, max_aniso);
      glm::vec4 got = gpu.pixel(x, y);
      if (!finite(glm::vec3(got)) || !std::isfinite(got.w)) {
        ++result.non_finite;
        continue;
      }
      double diff = 0;
      for (int c = 0; c < 4; ++c) diff = std::max(diff, std::abs(double(got[c]) - want[c]));
      ++result.pixels;
      result.worst = std::max(result.worst, diff);
      if (diff > tolerance)
        ++result.outside;
      else
        result.max_error = std::max(result.max_error, diff);
    }
  return result;
}

}  // namespace tf::test
