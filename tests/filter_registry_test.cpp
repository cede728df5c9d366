// Walks the filter-mode registry (src/scene/filter_registry.cpp): every row's shader exists and
// compiles, its CPU twin is callable, its hardware partner parses, what it needs is what the
// renderer builds for it, and the names, the viewer order and --help come from the table.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "filters/cpu_filters.h"
#include "render/sampler_factory.h"
#include "render/scene_renderer.h"
#include "scene/filter_registry.h"
#include "scene/scene_parser.h"
#include "vulkan_fixture.h"

namespace tf::test {
namespace {

const char* kRegistryScene = R"({"image": {"width": 48, "height": 32},
  "camera": {"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05},
  "textures": {"t": {"pattern": "checkerboard", "size": [32, 32], "cells": 4}},
  "objects": [{"shape": "plane", "texture": "t", "transform": {"scale": [10, 1, 10]}, "uv_scale": [8, 8]}],
  "filters": ["nearest"]})";

std::vector<FilterMode> everyBuiltInMode() {
  std::vector<FilterMode> modes;
  for (const auto& row : builtInFilterModeRows()) {
    modes.push_back(modeOfRow(row));
    if (row->takes_anisotropy) modes.push_back(*parseFilterMode(row->name + "-4"));
  }
  return modes;
}

class FilterRegistryTest : public VulkanTest {};

TEST(FilterRegistry, NamesAreUniqueAndParseToTheirRows) {
  std::set<std::string> names;
  for (const auto& row : builtInFilterModeRows()) {
    EXPECT_TRUE(names.insert(row->name).second) << row->name << " is in the table twice";
    auto mode = parseFilterMode(row->name);
    ASSERT_TRUE(mode) << row->name;
    EXPECT_EQ(mode->row, row);
    EXPECT_FALSE(row->summary.empty()) << row->name;
    EXPECT_NE(describeFilterModes().find(row->name), std::string::npos) << "--help omits " << row->name;
    if (row->takes_anisotropy) {
      auto n = parseFilterMode(row->name + "-08");
      ASSERT_TRUE(n) << row->name;
      EXPECT_EQ(n->name, row->name + "-8");  // one name per mode
      EXPECT_EQ(n->max_anisotropy, 8);
      EXPECT_FALSE(parseFilterMode(row->name + "-1"));
      EXPECT_FALSE(parseFilterMode(row->name + "-17"));
    } else {
      EXPECT_FALSE(parseFilterMode(row->name + "-4")) << row->name << " takes no N";
    }
  }
  for (const char* name :
       {"", "hw-", "hw-sat", "hw-line", "hw-ewa", "hwtap-nearest", "hwtap-sat", "bicubic-x", "aniso-"})
    EXPECT_FALSE(parseFilterMode(name)) << name;
}

TEST(FilterRegistry, HardwarePartnersAreHardwareModesAndJudgedAsTheRowSays) {
  for (const auto& mode : everyBuiltInMode()) {
    SCOPED_TRACE(mode.name);
    const FilterModeRow& row = mode.traits();
    auto partner = hardwarePartner(mode);
    if (row.hardware_partner.empty()) {
      EXPECT_FALSE(partner);
      EXPECT_EQ(row.judgement, TwinJudgement::None);
      continue;
    }
    ASSERT_TRUE(partner) << row.hardware_partner << " does not parse";
    EXPECT_TRUE(partner->isHardware());
    EXPECT_EQ(partner->max_anisotropy, mode.max_anisotropy);
    EXPECT_NE(row.judgement, TwinJudgement::None);
    // Only an anisotropic partner runs another algorithm; the others are bounded exactly.
    EXPECT_EQ(row.judgement == TwinJudgement::Psnr, partner->traits().sampler.anisotropic);
    if (row.judgement == TwinJudgement::Psnr) EXPECT_GT(row.min_psnr_db, 0);
    // The texel-fetch mode is what a hardware mode stands for in `compare`.
    if (row.sampler.levels != SamplerLevels::Unclamped) EXPECT_EQ(customPartnerOf(*partner), mode);
  }
}

TEST(FilterRegistry, TheViewerOffersEachOfferedRowOnceInOrder) {
  std::vector<FilterMode> offered = viewerOfferedModes();
  std::set<int> orders;
  for (const auto& row : builtInFilterModeRows())
    if (row->viewer_order > 0) EXPECT_TRUE(orders.insert(row->viewer_order).second) << row->name;
  ASSERT_EQ(offered.size(), orders.size());
  for (size_t i = 1; i < offered.size(); ++i)
    EXPECT_LT(offered[i - 1].traits().viewer_order, offered[i].traits().viewer_order);
  EXPECT_EQ(offered.front().name, "nearest");
  EXPECT_NE(std::find_if(offered.begin(), offered.end(), [](const FilterMode& m) { return m.name == "hw-aniso-16"; }),
            offered.end());
}

TEST(FilterRegistry, SamplerStateFollowsTheRow) {
  SamplerDesc sampler;
  sampler.lod_bias = 0.5f;
  sampler.max_anisotropy = 8;
  for (const auto& mode : everyBuiltInMode()) {
    SCOPED_TRACE(mode.name);
    const SamplerState& state = mode.traits().sampler;
    VkSamplerCreateInfo info = samplerInfoFor(mode, sampler);
    EXPECT_EQ(info.magFilter, state.texel == TexelFilter::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
    EXPECT_EQ(info.mipmapMode == VK_SAMPLER_MIPMAP_MODE_LINEAR, state.mip == MipFilter::Linear);
    EXPECT_EQ(bool(info.anisotropyEnable), state.anisotropic);
    if (state.anisotropic) EXPECT_EQ(info.maxAnisotropy, float(mode.anisotropy(sampler.max_anisotropy)));
    if (state.levels == SamplerLevels::Level0) EXPECT_EQ(info.maxLod, 0.0f);
    if (state.levels == SamplerLevels::Unclamped) EXPECT_EQ(info.mipLodBias, 0.0f);
    if (state.levels == SamplerLevels::SceneClamp) EXPECT_EQ(info.mipLodBias, 0.5f);
    // Hardware modes filter with the sampler; custom modes read level 0 texels or pick the level.
    EXPECT_EQ(mode.isHardware(), mode.traits().fragment_shader == "filters/hardware.frag");
  }
}

// Each row on the device: its shader compiles, it renders without a validation message, the
// renderer builds what the row says it needs and nothing more, and its CPU twin runs on the
// texture the device built.
TEST_F(FilterRegistryTest, EveryRowRendersWithWhatItNeedsAndItsTwinRuns) {
  SceneDesc scene = parseSceneText(kRegistryScene, "registry.json");
  for (const auto& mode : everyBuiltInMode()) {
    SCOPED_TRACE(mode.name);
    const FilterModeRow& row = mode.traits();
    EXPECT_NO_THROW(shaders().get(row.fragment_shader.generic_string()));
    if (!runsHere(mode)) {
      EXPECT_TRUE(row.needs_sat || row.sampler.anisotropic) << "only SATs and hardware anisotropy are optional";
      continue;
    }
    SceneRenderer renderer(device(), shaders(), scene, {mode});
    EXPECT_EQ(renderer.objectTexture(0).levels > 1, row.needs_mip_chain);
    EXPECT_EQ(renderer.satFor("t") != nullptr, row.needs_sat);
    RenderedImage image = renderer.render(mode);
    ASSERT_EQ(image.rgba.size(), size_t(48 * 32 * 4));
    int lit = 0;
    for (float v : image.rgba) lit += std::isfinite(v) && v > 0;
    EXPECT_GT(lit, 0);
    if (mode.isHardware()) continue;
    CpuTexture texture = readBackTexture(device(), renderer.objectTexture(0), scene.sampler);
    CpuFootprint f{{0.3, 0.6, 0}, {0.02, 0.001, 0}, {0.0005, 0.01, 0}};
    LodParams lod = lodParamsOf(scene.sampler);
    glm::dvec4 value = cpuFilter(mode, texture, f, lod, mode.anisotropy(scene.sampler.max_anisotropy));
    for (int c = 0; c < 4; ++c)  // (fp64 sums and differences of the SAT twin: within rounding)
      EXPECT_TRUE(std::isfinite(value[c]) && value[c] >= -1e-9 && value[c] <= 1 + 1e-9) << value[c];
  }
}

}  // namespace
}  // namespace tf::test
