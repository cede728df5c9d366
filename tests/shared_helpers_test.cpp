// The pure helpers and constants that C++ and GLSL share live once, in shaders/include/*.h: no
// shader or source file holds a copy of them (their behaviour on the device against the CPU is
// what the twin tests check: ProceduralTextureTest, ReferenceTest, SatFilterTest, FilterTwin).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "filters/footprint.h"
#include "integer_hash.h"
#include "reference_types.h"
#include "sat_types.h"

namespace tf::test {
namespace {

namespace fs = std::filesystem;

// Files under the source tree's `folders` (relative paths) whose text contains `marker`.
std::vector<std::string> filesContaining(const std::string& marker, const std::vector<std::string>& folders) {
  std::vector<std::string> found;
  const fs::path root = TEXFILTER_SOURCE_DIR;
  for (const std::string& folder : folders)
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::string text((std::istreambuf_iterator<char>(in)), {});
      if (text.find(marker) != std::string::npos)
        found.push_back(entry.path().lexically_relative(root).generic_string());
    }
  return found;
}

TEST(SharedHelpers, EachHelperIsWrittenOnceInItsSharedHeader) {
  const std::vector<std::string> everywhere = {"shaders", "src"};
  // lowbias32's first multiplier, the body of strataAlong, the safeLog2 bounds.
  EXPECT_EQ(filesContaining("0x7feb352d", everywhere), std::vector<std::string>{"shaders/include/integer_hash.h"});
  EXPECT_EQ(filesContaining("float want = texels * density", everywhere),
            std::vector<std::string>{"shaders/include/reference_types.h"});
  EXPECT_EQ(filesContaining("log2(1e-30", everywhere), std::vector<std::string>{});
  EXPECT_EQ(filesContaining("min(x, 1e30", everywhere), std::vector<std::string>{});
  // The divisor guard (safeDivisor) and the probe offsets along an axis (probeOffsetAlongAxis).
  EXPECT_EQ(filesContaining(", 1e-30)", everywhere), std::vector<std::string>{});
  EXPECT_EQ(filesContaining("(float(k) + 0.5) / float(n) - 0.5", everywhere),
            std::vector<std::string>{"shaders/include/footprint.glsl"});
  // The summed-area box clamp (the scene parser's uv_offset bound of the same size is another limit).
  EXPECT_EQ(filesContaining("1048576", {"shaders", "src/filters", "src/texture"}),
            std::vector<std::string>{"shaders/include/sat_types.h"});
}

TEST(SharedHelpers, CppSideFollowsTheSharedDefinitions) {
  // lowbias32 is a bijection that moves every single bit.
  EXPECT_EQ(gpu::lowbias32(0u), 0u);
  for (uint32_t bit = 0; bit < 32; ++bit) EXPECT_NE(gpu::lowbias32(1u << bit), 1u << bit) << bit;
  // strataAlong: ceil(texels * density) within [lo, hi], lo for NaN, hi for infinity.
  EXPECT_EQ(gpu::strataAlong(2.5f, 1, 100, 2.0f), 5);
  EXPECT_EQ(gpu::strataAlong(2.6f, 1, 100, 2.0f), 6);
  EXPECT_EQ(gpu::strataAlong(0.1f, 16, 100, 1.0f), 16);
  EXPECT_EQ(gpu::strataAlong(1000.0f, 16, 100, 1.0f), 100);
  EXPECT_EQ(gpu::strataAlong(std::numeric_limits<float>::quiet_NaN(), 16, 100, 1.0f), 16);
  EXPECT_EQ(gpu::strataAlong(std::numeric_limits<float>::infinity(), 16, 100, 1.0f), 100);
  // rowCost: a row's cost in area samples, the cached cost up to REFERENCE_ROW_COST_CACHED_TEXELS
  // (and for NaN), the uncached one from REFERENCE_ROW_COST_UNCACHED_TEXELS, log-linear between.
  EXPECT_EQ(gpu::rowCost(1.0f), float(REFERENCE_ROW_COST_CACHED));
  EXPECT_EQ(gpu::rowCost(float(REFERENCE_ROW_COST_CACHED_TEXELS)), float(REFERENCE_ROW_COST_CACHED));
  EXPECT_EQ(gpu::rowCost(std::numeric_limits<float>::quiet_NaN()), float(REFERENCE_ROW_COST_CACHED));
  EXPECT_EQ(gpu::rowCost(float(REFERENCE_ROW_COST_UNCACHED_TEXELS)), float(REFERENCE_ROW_COST_UNCACHED));
  EXPECT_EQ(gpu::rowCost(std::numeric_limits<float>::infinity()), float(REFERENCE_ROW_COST_UNCACHED));
  const float middle = std::sqrt(float(REFERENCE_ROW_COST_CACHED_TEXELS * REFERENCE_ROW_COST_UNCACHED_TEXELS));
  EXPECT_NEAR(gpu::rowCost(middle), 0.5 * (REFERENCE_ROW_COST_CACHED + REFERENCE_ROW_COST_UNCACHED), 1e-4);
  // rowBudget: the rows that cost what the nx x ny area samples would.
  EXPECT_EQ(gpu::rowBudget(64, 64, 1e6f), int(4096 / REFERENCE_ROW_COST_UNCACHED));
  EXPECT_EQ(gpu::rowBudget(32, 32, 100.0f), int(1024 / REFERENCE_ROW_COST_CACHED));
  // rowsConvergeFaster: an axis-aligned sliver of U x 1 texels, 32 x 32 area strata against 64 rows:
  // at U = 20 the area strata are 0.6 texels wide along u and the pixel keeps them (the model without
  // that rule gave it the rows); at U = 40 (1.2 texels) it takes the rows. A 5 x 0.55-texel sliver,
  // slightly tilted, keeps the area samples; a large, slightly tilted square takes the rows.
  EXPECT_FALSE(gpu::rowsConvergeFaster(glm::vec4(20.0f, 0.0f, 0.0f, 1.0f), 32, 32, 64, 20.0, 1.0, 1.0));
  EXPECT_TRUE(gpu::rowsConvergeFaster(glm::vec4(40.0f, 0.0f, 0.0f, 1.0f), 32, 32, 64, 40.0, 1.0, 1.0));
  EXPECT_FALSE(gpu::rowsConvergeFaster(glm::vec4(5.0f, 0.05f, 0.14f, 0.5f), 32, 32, 64, 5.14, 0.55, 1.0));
  EXPECT_TRUE(gpu::rowsConvergeFaster(glm::vec4(1700.0f, 85.0f, -85.0f, 1700.0f), 64, 64, 455, 1785.0, 1785.0, 1.0));
  // The CPU twins' safeLog2 stays within the shared bounds.
  EXPECT_EQ(safeLog2(0.0), std::log2(SAFE_LOG2_MIN));
  EXPECT_EQ(safeLog2(std::nan("")), std::log2(SAFE_LOG2_MIN));
  EXPECT_EQ(safeLog2(std::numeric_limits<double>::infinity()), std::log2(SAFE_LOG2_MAX));
  EXPECT_EQ(safeLog2(8.0), 3.0);
  // safeDivisor keeps a divisor at SAFE_DIVISOR_MIN or above and passes larger ones through.
  EXPECT_EQ(safeDivisor(0.0), SAFE_DIVISOR_MIN);
  EXPECT_EQ(safeDivisor(-1.0), SAFE_DIVISOR_MIN);
  EXPECT_EQ(safeDivisor(0.25), 0.25);
}

}  // namespace
}  // namespace tf::test
