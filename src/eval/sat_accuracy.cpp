// Summed-area table accuracy and timing measurements.
#include "eval/sat_accuracy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/errors.h"
#include "texture/sat_reference.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

// splitmix64: fast, and the same sequence on every machine.
struct Rng {
  uint64_t state;
  explicit Rng(uint64_t seed) : state(seed) {}
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }                   // [0, 1)
  uint32_t below(uint32_t n) { return uint32_t(((next() >> 32) * n) >> 32); }     // [0, n)
  uint32_t between(uint32_t lo, uint32_t hi) { return lo + below(hi - lo + 1); }  // [lo, hi]
};

TexelImage blankImage(uint32_t width, uint32_t height, TexelFormat format) {
  TexelImage image;
  image.width = width;
  image.height = height;
  image.format = format;
  image.bytes.assign(size_t(width) * height * bytesPerTexel(format), 0);
  return image;
}

TexelImage randomU8(uint32_t w, uint32_t h, uint64_t seed) {
  TexelImage image = blankImage(w, h, TexelFormat::Rgba8);
  Rng rng(seed);
  for (size_t i = 0; i < image.bytes.size(); i += 8) {
    uint64_t r = rng.next();
    std::memcpy(&image.bytes[i], &r, std::min<size_t>(8, image.bytes.size() - i));
  }
  return image;
}

TexelImage randomU16(uint32_t w, uint32_t h, uint64_t seed) {
  TexelImage image = randomU8(w, h, seed);
  image.format = TexelFormat::Rgba16;
  image.bytes.resize(size_t(w) * h * 8);
  Rng rng(seed ^ 0x5555);
  for (size_t i = 0; i < image.bytes.size(); i += 8) {
    uint64_t r = rng.next();
    std::memcpy(&image.bytes[i], &r, 8);
  }
  return image;
}

// A float image whose channel c of texel (x, y) is value(rng, c).
template <class F>
TexelImage floatImage(uint32_t w, uint32_t h, uint64_t seed, F value) {
  TexelImage image = blankImage(w, h, TexelFormat::Rgba32F);
  Rng rng(seed);
  float* f = reinterpret_cast<float*>(image.bytes.data());
  for (size_t i = 0; i < size_t(w) * h; ++i)
    for (int c = 0; c < 4; ++c) f[i * 4 + c] = float(value(rng, c));
  return image;
}

double logUniform(Rng& rng, double lo_exp, double hi_exp) {
  return std::pow(10.0, lo_exp + (hi_exp - lo_exp) * rng.uniform());
}

constexpr uint64_t kSeed = 20240611;

}  // namespace

std::vector<SatAccuracyCase> satAccuracyCases() {
  std::vector<SatAccuracyCase> cases;
  auto add = [&](std::string name, std::string description, uint32_t w, uint32_t h, TexelFormat format, ColorSpace cs,
                 std::function<TexelImage()> make, std::vector<glm::uvec2> focus = {}) {
    cases.push_back({std::move(name), std::move(description), w, h, format, cs, std::move(make), std::move(focus)});
  };
  const ColorSpace lin = ColorSpace::Linear;
  add("strip-rows-u8", "random 8-bit, one long row direction", 16384, 16, TexelFormat::Rgba8, lin,
      [] { return randomU8(16384, 16, kSeed + 1); });
  add("strip-columns-u8", "random 8-bit, one long column direction", 16, 16384, TexelFormat::Rgba8, lin,
      [] { return randomU8(16, 16384, kSeed + 2); });
  add("strip-rows-u16", "random 16-bit", 16384, 16, TexelFormat::Rgba16, lin,
      [] { return randomU16(16384, 16, kSeed + 3); });
  add("all-255", "every channel 255: the largest 8-bit sum, 255 * 4096^2 < 2^32", 4096, 4096, TexelFormat::Rgba8, lin,
      [] {
        TexelImage image = blankImage(4096, 4096, TexelFormat::Rgba8);
        std::fill(image.bytes.begin(), image.bytes.end(), uint8_t(255));
        return image;
      });
  add("random-u8", "uniform random 8-bit codes", 4096, 4096, TexelFormat::Rgba8, lin,
      [] { return randomU8(4096, 4096, kSeed + 4); });
  add("random-u16", "uniform random 16-bit codes", 4096, 4096, TexelFormat::Rgba16, lin,
      [] { return randomU16(4096, 4096, kSeed + 5); });
  add("random-srgb8", "random sRGB 8-bit, summed as linear16", 1024, 1024, TexelFormat::Rgba8, ColorSpace::Srgb,
      [] { return randomU8(1024, 1024, kSeed + 6); });
  add("bright-texel-u8", "one 255 texel in a field of 0", 4096, 4096, TexelFormat::Rgba8, lin,
      [] {
        TexelImage image = blankImage(4096, 4096, TexelFormat::Rgba8);
        std::memset(&image.bytes[(size_t(21) * 4096 + 13) * 4], 255, 4);
        return image;
      },
      {{13, 21}});
  add("bright-texel-hdr", "one 1e4 texel in a field of 1e-4 (float)", 2048, 2048, TexelFormat::Rgba32F, lin,
      [] {
        TexelImage image = floatImage(2048, 2048, 0, [](Rng&, int) { return 1e-4; });
        float* f = reinterpret_cast<float*>(image.bytes.data());
        for (int c = 0; c < 4; ++c) f[(size_t(21) * 2048 + 13) * 4 + c] = 1e4f;
        return image;
      },
      {{13, 21}});
  add("hdr", "log-uniform in [1e-4, 1e4] per channel (float)", 2048, 2048, TexelFormat::Rgba32F, lin,
      [] { return floatImage(2048, 2048, kSeed + 7, [](Rng& r, int) { return logUniform(r, -4, 4); }); });
  add("mixed-signs", "R U[-1,1], G U[-0.5,1.5], B +-10^U[-3,3], A U[-0.25,0.75] (float)", 2048, 2048,
      TexelFormat::Rgba32F, lin, [] {
        return floatImage(2048, 2048, kSeed + 8, [](Rng& r, int c) {
          double u = r.uniform();
          if (c == 0) return 2.0 * u - 1.0;
          if (c == 1) return 2.0 * u - 0.5;
          if (c == 2) return (r.next() & 1 ? 1.0 : -1.0) * std::pow(10.0, 6.0 * u - 3.0);
          return u - 0.25;
        });
      });
  add("strip-rows-hdr", "log-uniform in [1e-4, 1e4] (float)", 16384, 16, TexelFormat::Rgba32F, lin,
      [] { return floatImage(16384, 16, kSeed + 9, [](Rng& r, int) { return logUniform(r, -4, 4); }); });
  add("strip-columns-hdr", "log-uniform in [1e-4, 1e4] (float)", 16, 16384, TexelFormat::Rgba32F, lin,
      [] { return floatImage(16, 16384, kSeed + 10, [](Rng& r, int) { return logUniform(r, -4, 4); }); });
  return cases;
}

const SatAccuracyCase& satAccuracyCase(const std::string& name) {
  static const std::vector<SatAccuracyCase> cases = satAccuracyCases();
  for (const auto& c : cases)
    if (c.name == name) return c;
  std::string names;
  for (const auto& c : cases) names += (names.empty() ? "" : ", ") + c.name;
  throw InputError("unknown SAT accuracy case '" + name + "'; known: " + names);
}

std::vector<SatEncoding> satAccuracyEncodings(const SatAccuracyCase& c) {
  SatSource source = satSourceFor(c.format, c.color_space);
  if (satSourceIsInteger(source)) return {defaultSatEncoding(source, c.width, c.height)};
  return {SatEncoding::F32, SatEncoding::F32Offset, SatEncoding::F64Offset};
}

const char* satBoxClassName(int box_class) {
  switch (box_class) {
    case kOneTexel: return "one texel";
    case kSmallBoxes: return "small (2-16)";
    case kLargeBoxes: return "large (1/4-1 of each side)";
    case kWholeImage: return "whole image";
  }
  return "?";
}

std::vector<std::pair<int, SatBox>> satAccuracyBoxes(const SatAccuracyCase& c, uint32_t per_class) {
  Rng rng(kSeed ^ (c.width * 31ull + c.height));
  const uint32_t w = c.width, h = c.height;
  std::vector<std::pair<int, SatBox>> boxes;
  auto place = [&](int cls, uint32_t bw, uint32_t bh) {
    bw = std::clamp(bw, 1u, w);
    bh = std::clamp(bh, 1u, h);
    glm::uvec2 lo{rng.below(w - bw + 1), rng.below(h - bh + 1)};
    boxes.push_back({cls, {lo, lo + glm::uvec2(bw, bh)}});
  };
  for (uint32_t i = 0; i < per_class; ++i) place(kOneTexel, 1, 1);
  for (uint32_t i = 0; i < per_class; ++i) place(kSmallBoxes, rng.between(2, 16), rng.between(2, 16));
  for (uint32_t i = 0; i < per_class; ++i)
    place(kLargeBoxes, rng.between(std::max(1u, w / 4), w), rng.between(std::max(1u, h / 4), h));
  boxes.push_back({kWholeImage, {{0, 0}, {w, h}}});
  for (glm::uvec2 f : c.focus) {
    boxes.push_back({kOneTexel, {f, f + 1u}});
    boxes.push_back({kOneTexel, {f + glm::uvec2(1, 0), f + glm::uvec2(2, 1)}});  // its neighbour
    for (uint32_t i = 0; i < 16; ++i) {
      glm::uvec2 lo = f - glm::min(f, glm::uvec2(rng.below(8), rng.below(8)));
      boxes.push_back(
          {kSmallBoxes, {lo, glm::min(f + glm::uvec2(rng.between(1, 8), rng.between(1, 8)), glm::uvec2(w, h))}});
    }
  }
  return boxes;
}

GpuTexture uploadSatSourceImage(const Device& device, const TexelImage& image, ColorSpace color_space,
                                const std::string& name) {
  GpuTexture texture;
  texture.name = name;
  texture.dimension = 2;
  texture.format = image.format;
  texture.color_space = color_space;
  texture.extent = {image.width, image.height, 1};
  ImageDesc desc;
  desc.format = vulkanFormat(image.format, color_space);
  desc.extent = texture.extent;
  desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  desc.name = "summed-area table source '" + name + "'";
  texture.image = Image(device, desc);
  Buffer staging(device, image.bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true,
                 "staging of summed-area table source '" + name + "'");
  std::memcpy(staging.mapped(), image.bytes.data(), image.bytes.size());
  device.submitAndWait([&](VkCommandBuffer cmd) {
    imageBarrier(cmd, {texture.image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = texture.extent;
    vkCmdCopyBufferToImage(cmd, staging.handle(), texture.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &region);
    imageBarrier(
        cmd, {texture.image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
              VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
  });
  return texture;
}

std::vector<SatAccuracyRow> measureSatAccuracy(SatPipelines& pipelines, const SatAccuracyCase& c,
                                               const std::vector<SatEncoding>& encodings, uint32_t per_class) {
  const Device& device = pipelines.device();
  const SatSource source = satSourceFor(c.format, c.color_space);
  const auto boxes = satAccuracyBoxes(c, per_class);
  std::vector<SatBox> plain;
  for (const auto& [cls, box] : boxes) plain.push_back(box);

  // The exact answers, then the image and reference are dropped before any table is built.
  std::vector<glm::dvec4> exact_sum, exact_mean, exact_abs;
  GpuTexture texture;
  {
    TexelImage image = c.make();
    texture = uploadSatSourceImage(device, image, c.color_space, c.name);
    SatReference reference(image, source);
    for (const SatBox& b : plain) {
      exact_sum.push_back(reference.boxSum(b.lo, b.hi));
      exact_mean.push_back(reference.boxMean(b.lo, b.hi));
      exact_abs.push_back(reference.boxMeanAbs(b.lo, b.hi));
    }
  }

  std::vector<SatAccuracyRow> rows;
  for (SatEncoding encoding : encodings) {
    SatBuildOptions options;
    options.encoding = encoding;
    SatTable table = buildSat(pipelines, texture, options, nullptr);
    const auto results = querySatBoxes(pipelines, table, plain);
    SatAccuracyRow row;
    row.case_name = c.name;
    row.description = c.description;
    row.width = c.width;
    row.height = c.height;
    row.encoding = encoding;
    row.table_bytes = table.bytes();
    row.integer = satEncodingIsInteger(encoding);
    row.exact_sums = row.integer;
    row.boxes = boxes.size();
    const glm::dvec4 range(table.range);
    for (size_t i = 0; i < boxes.size(); ++i) {
      const SatBox& b = plain[i];
      const double area = double(b.hi.x - b.lo.x) * double(b.hi.y - b.lo.y);
      for (int ch = 0; ch < 4; ++ch) {
        double error;
        if (row.integer) {
          row.exact_sums = row.exact_sums && results[i].sum_stored[ch] == exact_sum[i][ch];
          error = std::abs(results[i].sum_stored[ch] - exact_sum[i][ch]) / range[ch] / area;
        } else {
          error = std::abs(results[i].mean[ch] - exact_mean[i][ch]);
          if (exact_abs[i][ch] > 0) error /= exact_abs[i][ch];
        }
        if (!(error <= row.max_error[boxes[i].first])) row.max_error[boxes[i].first] = error;  // NaN sticks
      }
    }
    rows.push_back(row);
  }
  return rows;
}

namespace {

std::string formatError(double e) {
  if (std::isnan(e)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2e", e);
  return buf;
}

}  // namespace

std::string formatSatAccuracyTable(const std::vector<SatAccuracyRow>& rows) {
  std::ostringstream out;
  out << "| case | size | encoding | table MB | one texel | small (2-16) | large | whole image |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    out << "| " << r.case_name << " | " << r.width << "x" << r.height << " | " << satEncodingName(r.encoding) << " | "
        << std::lround(double(r.table_bytes) / 1e6) << " |";
    for (int k = 0; k < kBoxClassCount; ++k) {
      if (r.integer && r.exact_sums && r.max_error[k] == 0)
        out << " 0 (exact) |";
      else
        out << " " << formatError(r.max_error[k]) << " |";
    }
    out << "\n";
  }
  return out.str();
}

SatTiming timeSatBuild(SatPipelines& pipelines, const GpuTexture& texture, SatEncoding encoding, int repeats) {
  const Device& device = pipelines.device();
  const SatSource source = satSourceFor(texture.format, texture.color_space);
  SatTable table = createSatTable(device, texture.extent.width, texture.extent.height, source, encoding);
  SatScratch scratch = createSatScratch(device, table);
  VkQueryPoolCreateInfo query_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  query_info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  query_info.queryCount = 2;
  VkQueryPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateQueryPool(device.device(), &query_info, nullptr, &pool));
  struct PoolGuard {
    VkDevice d;
    VkQueryPool p;
    ~PoolGuard() { vkDestroyQueryPool(d, p, nullptr); }
  } guard{device.device(), pool};

  auto timed = [&](const std::function<void(VkCommandBuffer)>& record) {
    device.submitAndWait([&](VkCommandBuffer cmd) {
      vkCmdResetQueryPool(cmd, pool, 0, 2);
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, 0);
      record(cmd);
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool, 1);
    });
    uint64_t stamps[2] = {0, 0};
    VK_CHECK(vkGetQueryPoolResults(device.device(), pool, 0, 2, sizeof(stamps), stamps, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    return double(stamps[1] - stamps[0]) * device.properties().limits.timestampPeriod * 1e-6;
  };
  auto median = [&](const std::function<void(VkCommandBuffer)>& record) {
    timed(record);  // warm-up: first touch of the memory, pipeline creation
    std::vector<double> ms;
    for (int i = 0; i < std::max(1, repeats); ++i) ms.push_back(timed(record));
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
  };
  SatTiming timing;
  timing.what = std::to_string(table.width) + "x" + std::to_string(table.height) + " " +
                texelFormatName(texture.format) + " (" + satEncodingName(encoding) + ")";
  timing.table_bytes = table.bytes();
  timing.build_ms =
      median([&](VkCommandBuffer cmd) { recordSatBuild(cmd, pipelines, table, texture.image.view(), scratch); });
  timing.copy_ms =
      median([&](VkCommandBuffer cmd) { recordSatCopyFloor(cmd, pipelines, table, texture.image.view()); });
  return timing;
}

std::string formatSatTimingTable(const std::vector<SatTiming>& rows) {
  std::ostringstream out;
  out << "| texture (encoding) | table MB | SAT build ms | copy floor ms | ratio |\n|---|---|---|---|---|\n";
  char buf[160];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof(buf), "| %s | %.0f | %.1f | %.1f | %.2f |\n", r.what.c_str(), double(r.table_bytes) / 1e6,
                  r.build_ms, r.copy_ms, r.copy_ms > 0 ? r.build_ms / r.copy_ms : 0.0);
    out << buf;
  }
  return out.str();
}

}  // namespace tf
