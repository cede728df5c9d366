// Mip chain (and summed-area table) build benchmark. The variants run interleaved, one of each
// per round, so a machine that gets busier part-way through slows them alike.
#include "eval/bench_build.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <iomanip>
#include <ostream>
#include <random>
#include <sstream>

#include "core/errors.h"
#include "core/half_float.h"
#include "core/statistics.h"
#include "texture/blit_mip_chain.h"
#include "texture/mip_chain.h"
#include "texture/mip_reference.h"
#include "texture/sat_builder.h"
#include "texture/texel_format.h"
#include "vk/device.h"
#include "vk/resources.h"
#include "vk/shader_library.h"
#include "vk/vk_check.h"

namespace tf {

namespace {

TexelImage randomLevel0(uint32_t size, TexelFormat format) {
  TexelImage image;
  image.width = image.height = size;
  image.format = format;
  const size_t channels = size_t(size) * size * 4;
  image.bytes.resize(channels * bytesPerTexel(format) / 4);
  std::mt19937 rng(size);
  if (format == TexelFormat::Rgba16F) {
    std::uniform_real_distribution<float> value(0.0f, 4.0f);
    for (size_t i = 0; i < channels; ++i) {
      uint16_t h = floatToHalf(value(rng));
      std::memcpy(&image.bytes[i * 2], &h, 2);
    }
  } else {
    for (auto& b : image.bytes) b = uint8_t(rng());
  }
  return image;
}

// One timed variant: `record` gets a `mark` to call between its parts; timestamps at the start,
// at the mark and at the end.
struct Variant {
  std::function<void(VkCommandBuffer)> prepare;  // recorded before the first timestamp
  std::function<void(VkCommandBuffer, const std::function<void()>& mark)> record;
  std::vector<double> gpu, part, wall, cpu;
  bool part_first = true;  // the main part is before the mark (else after it)

  BenchTiming result() const { return {median(gpu), median(part), median(wall), median(cpu)}; }
};

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

class Timer {
 public:
  explicit Timer(const Device& device) : device_(device) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 3;
    VK_CHECK(vkCreateQueryPool(device.device(), &info, nullptr, &pool_));
  }
  ~Timer() { vkDestroyQueryPool(device_.device(), pool_, nullptr); }
  Timer(const Timer&) = delete;
  Timer& operator=(const Timer&) = delete;

  void run(Variant& v, bool keep) {
    double cpu_start = 0;
    double seconds = device_.submitAndWait([&](VkCommandBuffer cmd) {
      vkCmdResetQueryPool(cmd, pool_, 0, 3);
      if (v.prepare) v.prepare(cmd);
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 0);
      bool marked = false;
      v.record(cmd, [&] {
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 1);
        marked = true;
      });
      if (!marked) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 1);
      vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 2);
      cpu_start = processCpuSeconds();  // recording done; submit follows
    });
    const double cpu_seconds = processCpuSeconds() - cpu_start;
    uint64_t t[3] = {};
    VK_CHECK(vkGetQueryPoolResults(device_.device(), pool_, 0, 3, sizeof(t), t, sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    if (!keep) return;  // warm-up: first-dispatch shader compiles, first touches of memory
    const double ns = device_.properties().limits.timestampPeriod;
    v.gpu.push_back(double(t[2] - t[0]) * ns * 1e-6);
    v.part.push_back(double(v.part_first ? t[1] - t[0] : t[2] - t[1]) * ns * 1e-6);
    v.wall.push_back(seconds * 1e3);
    v.cpu.push_back(cpu_seconds * 1e3);
  }

 private:
  const Device& device_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
};

Buffer hostBuffer(const Device& device, const TexelImage& image, VkBufferUsageFlags usage, const std::string& name) {
  Buffer buffer(device, image.bytes.size(), usage, true, name);
  std::memcpy(buffer.mapped(), image.bytes.data(), image.bytes.size());
  return buffer;
}

Image plainImage(const Device& device, VkFormat format, uint32_t size, uint32_t levels, VkImageUsageFlags usage,
                 const std::string& name) {
  ImageDesc desc;
  desc.name = name;
  desc.format = format;
  desc.extent = {size, size, 1};
  desc.mip_levels = levels;
  desc.usage = usage | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  return Image(device, desc);
}

void copyLevel0(VkCommandBuffer cmd, const Buffer& texels, const Image& image) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = image.desc().extent;
  vkCmdCopyBufferToImage(cmd, texels.handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

struct SatBench {
  Image source;
  SatTable table, floor_table;
  SatScratch scratch;
};

std::string formatLabel(const BenchBuildRow& row) {
  std::string name = texelFormatName(row.format);
  if (row.format == TexelFormat::Rgba8) name += row.color_space == ColorSpace::Srgb ? " sRGB" : " linear";
  return name;
}

BenchBuildRow benchOne(const Device& device, MipChainBuilder& builder, SatPipelines* sat_pipelines,
                       const std::string& sat_error, uint32_t size, TexelFormat format, ColorSpace color_space,
                       int runs, std::ostream* progress) {
  BenchBuildRow row;
  row.size = size;
  row.format = format;
  row.color_space = color_space;
  const VkExtent3D extent{size, size, 1};
  row.levels = fullMipLevelCount(extent);
  const MipChainMemory memory = mipChainMemory(extent, row.levels, format);
  const uint64_t last_level = mipChainMemory(mipExtent(extent, row.levels - 1), 1, format).level0_bytes;
  row.bytes_read = memory.chain_bytes - last_level;
  row.bytes_written = memory.chain_bytes - memory.level0_bytes;
  const VkFormat vk_format = vulkanFormat(format, color_space);
  const uint32_t encoding = uint32_t(texelEncoding(format, color_space));
  const TexelImage level0 = randomLevel0(size, format);
  if (progress) *progress << "bench-build: " << size << "x" << size << " " << formatLabel(row) << "\n";
  Timer timer(device);
  std::vector<Variant*> variants;

  // Compute chain and its copy floor: level 0 in a device-local chain buffer, as after an upload.
  const MipBufferLayout layout =
      mipBufferLayout(extent, row.levels, format, device.properties().limits.minStorageBufferOffsetAlignment);
  Buffer chain(device, layout.bytes, kMipChainBufferUsage, false, "bench-build mip chain");
  {
    Buffer staging(device, layout.levels[0].offset + layout.levels[0].bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true,
                   "bench-build mip chain staging");
    writeMipLevel(staging.mapped(), layout, 0, level0.bytes.data());
    device.submitAndWait([&](VkCommandBuffer cmd) {
      VkBufferCopy region{0, 0, staging.size()};
      vkCmdCopyBuffer(cmd, staging.handle(), chain.handle(), 1, &region);
    });
  }
  Image compute_image =
      plainImage(device, vk_format, size, row.levels, VK_IMAGE_USAGE_SAMPLED_BIT, "bench-build compute chain image");
  auto chain_ready = [&](VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_MEMORY_READ_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  };
  auto copy_out = [&](VkCommandBuffer cmd) {
    imageBarrier(cmd, {compute_image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, row.levels});
    recordCopyChainToImage(cmd, chain, layout, compute_image, 0, row.levels);
    imageBarrier(
        cmd, {compute_image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
              VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, row.levels});
  };
  MipChainJob job;  // the views of the run being recorded (the previous run has finished)
  Variant compute{chain_ready, [&](VkCommandBuffer cmd, const std::function<void()>& mark) {
                    job = builder.recordDispatches(cmd, chain, layout, encoding, 0);
                    mark();
                    copy_out(cmd);
                  }};
  Variant floor{chain_ready, [&](VkCommandBuffer cmd, const std::function<void()>& mark) {
                  job = builder.recordCopyFloor(cmd, chain, layout, encoding);
                  mark();
                  copy_out(cmd);
                }};
  variants = {&compute, &floor};

  // vkCmdBlitImage chain: level 0 copied from a buffer into the image, then blitted down.
  Buffer texels = hostBuffer(device, level0, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, "bench-build level 0 texels");
  Image blit_image;
  Variant blit;
  const VkFormatFeatureFlags2 blit_features = VK_FORMAT_FEATURE_2_BLIT_SRC_BIT | VK_FORMAT_FEATURE_2_BLIT_DST_BIT |
                                              VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  const bool can_blit = device.formatSupports(vk_format, blit_features);
  if (can_blit) {
    blit_image =
        plainImage(device, vk_format, size, row.levels, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                   "bench-build blit chain image");
    blit.part_first = false;
    blit.record = [&](VkCommandBuffer cmd, const std::function<void()>& mark) {
      imageBarrier(cmd, {blit_image.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, 1});
      copyLevel0(cmd, texels, blit_image);
      mark();
      imageBarrier(cmd,
                   {blit_image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                    VK_ACCESS_2_TRANSFER_READ_BIT, 0, 1});
      recordBlitMipChain(cmd, blit_image);
    };
    variants.push_back(&blit);
  }

  // Summed-area table of level 0 and its copy floor (texture/sat_builder.h).
  std::optional<SatBench> sat_bench;
  Variant sat, sat_floor;
  if (sat_pipelines) {
    try {
      const SatSource sat_source = satSourceFor(format, color_space);
      const SatEncoding sat_encoding = defaultSatEncoding(sat_source, size, size);
      Image source = plainImage(device, vk_format, size, 1, VK_IMAGE_USAGE_SAMPLED_BIT, "bench-build sat source");
      device.submitAndWait([&](VkCommandBuffer cmd) {
        imageBarrier(cmd, {source.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
        copyLevel0(cmd, texels, source);
        imageBarrier(
            cmd, {source.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
      });
      SatTable table = createSatTable(device, size, size, sat_source, sat_encoding);
      SatTable floor_table = createSatTable(device, size, size, sat_source, sat_encoding);
      SatScratch scratch = createSatScratch(device, table);
      sat_bench = SatBench{std::move(source), std::move(table), std::move(floor_table), std::move(scratch)};
      sat.record = [&](VkCommandBuffer cmd, const std::function<void()>&) {
        recordSatBuild(cmd, *sat_pipelines, sat_bench->table, sat_bench->source.view(), sat_bench->scratch);
      };
      sat_floor.record = [&](VkCommandBuffer cmd, const std::function<void()>&) {
        recordSatCopyFloor(cmd, *sat_pipelines, sat_bench->floor_table, sat_bench->source.view());
      };
      variants.push_back(&sat);
      variants.push_back(&sat_floor);
      row.sat_note = satEncodingName(sat_encoding);
    } catch (const InputError& e) {
      row.sat_note = e.what();
    }
  } else {
    row.sat_note = sat_error;
  }

  for (int round = 0; round <= runs; ++round)
    for (Variant* v : variants) timer.run(*v, round > 0);
  row.compute = compute.result();
  row.copy_floor = floor.result();
  if (can_blit) row.blit = blit.result();
  if (sat_bench) {
    row.sat = sat.result();
    row.sat_floor = sat_floor.result();
  }

  std::vector<double> cpu;
  for (int run = 0; run <= runs; ++run) {
    auto start = std::chrono::steady_clock::now();
    auto reference = referenceMipChain(level0, color_space);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (run > 0) cpu.push_back(ms);
    if (reference.size() != row.levels) throw DeviceError("bench-build: the CPU reference built a different chain");
  }
  row.cpu_ms = median(cpu);
  return row;
}

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

nlohmann::json timingJson(const std::optional<BenchTiming>& t) {
  if (!t) return nullptr;
  return {{"gpu_ms", t->gpu_ms}, {"part_ms", t->part_ms}, {"wall_ms", t->wall_ms}, {"cpu_ms", t->cpu_ms}};
}

}  // namespace

std::vector<BenchBuildRow> runBuildBenchmark(const Device& device, ShaderLibrary& shaders,
                                             const BenchBuildOptions& options, std::ostream* progress) {
  if (options.runs < 1) throw InputError("--runs: at least 1 timed run is needed, got " + std::to_string(options.runs));
  for (uint32_t size : options.sizes)
    if (size == 0 || size > device.properties().limits.maxImageDimension2D)
      throw InputError("--sizes: " + std::to_string(size) + " is outside 1.." +
                       std::to_string(device.properties().limits.maxImageDimension2D));
  MipChainBuilder builder(device, shaders);
  std::string sat_error;
  std::optional<SatPipelines> sat_pipelines;
  if (!options.sat) {
    sat_error = "not measured (--no-sat)";
  } else {
    try {
      sat_pipelines.emplace(device, shaders);
    } catch (const DeviceError& e) {
      sat_error = e.what();
    }
  }
  std::vector<BenchBuildRow> rows;
  for (uint32_t size : options.sizes)
    for (auto [format, cs] :
         {std::pair{TexelFormat::Rgba8, ColorSpace::Linear}, std::pair{TexelFormat::Rgba8, ColorSpace::Srgb},
          std::pair{TexelFormat::Rgba16F, ColorSpace::Linear}})
      rows.push_back(benchOne(device, builder, sat_pipelines ? &*sat_pipelines : nullptr, sat_error, size, format, cs,
                              options.runs, progress));
  return rows;
}

std::string benchBuildMarkdown(const std::vector<BenchBuildRow>& rows, const std::string& device_name, int runs) {
  std::ostringstream md;
  md << "# Mip chain build benchmark\n\n"
     << "Device: " << device_name << ". Milliseconds from GPU timestamps, median of " << runs
     << " interleaved runs after one warm-up; submit-to-fence wall clock in parentheses. Every GPU column starts "
     << "from level 0 in a buffer (where an upload leaves it) and ends with every level in the image.\n\n"
     << "- compute: the chain's dispatches (shaders/texture/mip_downsample.comp, in a storage buffer) + one copy of "
     << "every level into the image.\n"
     << "- copy floor: shaders/texture/copy_floor.comp, the same dispatches reading and writing the same bytes with no "
     << "filtering, + the same copy.\n"
     << "- blit: level 0 copied into the image + the vkCmdBlitImage chain (texture/blit_mip_chain).\n"
     << "- CPU: the fp64 reference (texture/mip_reference), one thread.\n"
     << "- SAT: the summed-area table of level 0 (texture/sat_builder) and its own copy floor.\n\n"
     << "| texture | levels | compute: dispatches / total | copy floor: dispatches / total | blit: chain / total "
     << "| CPU fp64 | compute / blit (total) | compute / floor (dispatches) | SAT | SAT floor | SAT / floor |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto pair = [](const std::optional<BenchTiming>& t) {
    return t ? fixed(t->part_ms) + " / " + fixed(t->gpu_ms) + " (" + fixed(t->wall_ms) + ")" : std::string("n/a");
  };
  auto one = [](const std::optional<BenchTiming>& t) {
    return t ? fixed(t->gpu_ms) + " (" + fixed(t->wall_ms) + ")" : std::string("n/a");
  };
  for (const auto& r : rows) {
    md << "| " << r.size << "x" << r.size << " " << formatLabel(r) << " | " << r.levels << " | " << pair(r.compute)
       << " | " << pair(r.copy_floor) << " | " << pair(r.blit) << " | " << fixed(r.cpu_ms, 1) << " | "
       << (r.blit ? fixed(r.compute.gpu_ms / r.blit->gpu_ms) + "x" : "n/a") << " | "
       << fixed(r.compute.part_ms / r.copy_floor.part_ms) << "x | " << one(r.sat) << " | " << one(r.sat_floor) << " | "
       << (r.sat && r.sat_floor ? fixed(r.sat->gpu_ms / r.sat_floor->gpu_ms) + "x" : "n/a") << " |\n";
  }
  md << "\nTargets (ratios within one run): compute <= 0.5x blit, compute <= 2x its copy floor, SAT <= 3x its copy "
        "floor.\n\n";
  for (const auto& r : rows) {
    const double mb = double(r.bytes_read + r.bytes_written) / 1e6;
    md << "- " << r.size << "x" << r.size << " " << formatLabel(r) << ": the dispatches read "
       << fixed(r.bytes_read / 1e6, 1) << " MB and write " << fixed(r.bytes_written / 1e6, 1) << " MB: copy floor "
       << fixed(mb / r.copy_floor.part_ms, 2) << " GB/s, compute chain " << fixed(mb / r.compute.part_ms, 2) << " GB/s"
       << (r.sat_note.empty() ? "" : "; SAT: " + r.sat_note) << "\n";
  }
  return md.str();
}

nlohmann::json benchBuildJson(const std::vector<BenchBuildRow>& rows, const std::string& device_name, int runs) {
  nlohmann::json out;
  out["device"] = device_name;
  out["runs"] = runs;
  out["cpu_reference"] = "fp64 (texture/mip_reference), one thread";
  out["parts"] = {{"compute", "part_ms: dispatches; gpu_ms: + copy of every level into the image"},
                  {"copy_floor", "part_ms: dispatches; gpu_ms: + the same copy"},
                  {"blit", "part_ms: vkCmdBlitImage chain; gpu_ms: + copy of level 0 into the image"}};
  out["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json row = {{"size", r.size},
                          {"format", formatLabel(r)},
                          {"levels", r.levels},
                          {"bytes_read", r.bytes_read},
                          {"bytes_written", r.bytes_written},
                          {"compute", timingJson(r.compute)},
                          {"copy_floor", timingJson(r.copy_floor)},
                          {"blit", timingJson(r.blit)},
                          {"cpu_fp64_ms", r.cpu_ms},
                          {"sat", timingJson(r.sat)},
                          {"sat_copy_floor", timingJson(r.sat_floor)},
                          {"sat_note", r.sat_note}};
    row["compute_over_blit"] = r.blit ? nlohmann::json(r.compute.gpu_ms / r.blit->gpu_ms) : nlohmann::json(nullptr);
    row["compute_over_floor"] = r.compute.part_ms / r.copy_floor.part_ms;
    row["sat_over_floor"] =
        r.sat && r.sat_floor ? nlohmann::json(r.sat->gpu_ms / r.sat_floor->gpu_ms) : nlohmann::json(nullptr);
    out["rows"].push_back(row);
  }
  return out;
}

}  // namespace tf
