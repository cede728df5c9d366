// Custom mode vs hardware twin comparison.
#include "eval/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/errors.h"
#include "eval/gbuffer_pass.h"
#include "eval/sampler_tolerance.h"
#include "filters/cpu_texture.h"
#include "vk/device.h"

namespace tf {

namespace {
bool allFinite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string formatDb(double db) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", db);
  return text;
}
}  // namespace

std::vector<FilterMode> comparedModes(const SceneDesc& scene) {
  std::vector<FilterMode> modes;
  auto add = [&](const std::optional<FilterMode>& mode) {
    if (!mode || !hardwarePartner(*mode, scene.declared_filter_modes)) return;
    if (std::find(modes.begin(), modes.end(), *mode) == modes.end()) modes.push_back(*mode);
  };
  // A listed hardware mode stands for its pair: the texel-fetch custom mode it is the partner of.
  for (const auto& mode : scene.filters) add(mode.isHardware() ? customPartnerOf(mode) : mode);
  return modes;
}

std::vector<PairResult> compareScene(const Device& device, ShaderLibrary& shaders, SceneDesc scene,
                                     const std::vector<FilterMode>& custom_modes,
                                     const std::function<void(const ComparedImages&)>& on_images) {
  // Unlit, so that a pixel is the filtered texel value the bound is about.
  scene.shading.model = ShadingModel::Unlit;
  std::vector<FilterMode> all = custom_modes;
  for (const auto& m : custom_modes) {
    auto twin = hardwarePartner(m, scene.declared_filter_modes);
    if (!twin) throw InputError("compare: '" + m.name + "' has no hardware twin");
    all.push_back(*twin);
  }
  SceneRenderer renderer(device, shaders, scene, all);
  GBuffer g = renderGBuffer(renderer);
  std::vector<CpuTexture> textures;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    textures.push_back(readBackTexture(device, renderer.objectTexture(i), scene.sampler));
  const LodParams lod = lodParamsOf(scene.sampler);
  SamplerPrecision precision;
  precision.sub_texel_bits = int(device.properties().limits.subTexelPrecisionBits);
  precision.mipmap_bits = int(device.properties().limits.mipmapPrecisionBits);

  std::vector<PairResult> results;
  for (const auto& custom_mode : custom_modes) {
    FilterMode hw = *hardwarePartner(custom_mode, scene.declared_filter_modes);
    RenderedImage custom = renderer.render(custom_mode);
    RenderedImage hardware = renderer.render(hw);
    PairResult r;
    r.custom = custom_mode.name;
    r.hardware = hw.name;
    r.metrics = compareImages(hardware.rgba, custom.rgba);
    if (custom_mode.traits().judgement == TwinJudgement::Conformance) {
      r.criterion = "conformance bound (subTexelPrecisionBits " + std::to_string(precision.sub_texel_bits) +
                    ", mipmapPrecisionBits " + std::to_string(precision.mipmap_bits) + ", 2x2-quad LOD)";
      for (uint32_t y = 0; y < g.height; ++y)
        for (uint32_t x = 0; x < g.width; ++x) {
          int object = g.object(x, y);
          glm::vec4 got = hardware.pixel(x, y);
          bool ok;
          glm::vec3 coord = g.at(g.coord, x, y);
          if (object >= 0 && !allFinite(coord)) {
            // The rasterizer gave this pixel no finite coordinate (seen on lavapipe with affine
            // interpolation of triangles clipped at the near plane): nothing to bound.
            ++r.unbounded;
            continue;
          }
          if (object < 0) {
            ok = got == custom.pixel(x, y);
          } else {
            CpuFootprint f{glm::dvec3(g.at(g.coord, x, y)), glm::dvec3(g.at(g.dx, x, y)), glm::dvec3(g.at(g.dy, x, y))};
            // Both the hardware and our shader must lie in the accepted range of the formula.
            ValueRange accepted = acceptedSamplerRange(hw, textures[object], f, lod, precision);
            ok = accepted.contains(got, precision.value_epsilon) &&
                 accepted.contains(custom.pixel(x, y), precision.value_epsilon);
          }
          if (!ok) ++r.outside;
        }
      r.outside_fraction = double(r.outside) / (double(g.width) * g.height);
      if (r.unbounded) r.criterion += "; " + std::to_string(r.unbounded) + " pixels had no finite coordinate";
      r.pass = r.outside == 0;
    } else {
      r.fuzzy = true;
      const double min_psnr = custom_mode.traits().min_psnr_db;
      r.criterion =
          "fuzzy: PSNR >= " + formatDb(min_psnr) + " dB (" +
          (custom_mode.traits().declared_by_scene ? "the scene's bound"
                                                  : "the hardware's anisotropic filter is another algorithm") +
          ")";
      r.pass = r.metrics.psnr >= min_psnr && r.metrics.non_finite == 0;
    }
    results.push_back(r);
    if (on_images) on_images({custom, hardware, results.back()});
  }
  return results;
}

}  // namespace tf
