// The sat and sat-accuracy commands.
#include "cli/sat_command.h"

#include <OpenImageIO/imageio.h>

#include <iostream>
#include <memory>

#include "cli/command_context.h"
#include "cli/output_file_check.h"
#include "core/errors.h"
#include "eval/image_writer.h"
#include "eval/sat_accuracy.h"
#include "texture/sat_builder.h"
#include "texture/texel_format.h"
#include "vk/device.h"

namespace tf {

namespace fs = std::filesystem;

namespace {

struct SatArgs {
  std::string image;
  std::string output;
  std::string encoding;
  bool srgb = false;
  bool linear = false;
  bool raw = false;
  int time = 0;
};

struct AccuracyArgs {
  std::vector<std::string> cases;
  uint32_t boxes = 256;
  int time = 3;
};

// Writes the table as a (W+1) x (H+1) float RGBA EXR (write-then-rename).
void writeSatExr(const fs::path& path, const SatTable& table, const std::vector<double>& entries, bool raw) {
  const uint32_t w = table.width + 1, h = table.height + 1;
  std::vector<float> pixels(entries.size());
  for (uint32_t j = 0; j < h; ++j)
    for (uint32_t i = 0; i < w; ++i)
      for (int c = 0; c < 4; ++c) {
        size_t k = (size_t(j) * w + i) * 4 + c;
        double v = entries[k];
        if (!raw) v = (v + double(i) * double(j) * double(table.offsets[c])) / double(table.range[c]);
        pixels[k] = float(v);
      }
  OIIO::ImageSpec spec(int(w), int(h), 4, OIIO::TypeDesc::FLOAT);
  spec.attribute("texfilter:sat_encoding", satEncodingName(table.encoding));
  spec.attribute("texfilter:sat_units", raw ? "stored" : "value");
  spec.attribute("texfilter:sat_offset", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 4), &table.offsets[0]);
  spec.attribute("texfilter:sat_range", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 4), &table.range[0]);
  spec.attribute("ImageDescription", "summed-area table: pixel (i, j) = sum of texels x < i, y < j");
  writeImageAtomically(path, spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

int runSat(const SatArgs& args, const GlobalOptions& global) {
  std::optional<SatEncoding> encoding;
  if (!args.encoding.empty()) {
    encoding = parseSatEncoding(args.encoding);
    if (!encoding)
      throw InputError("--encoding: '" + args.encoding + "' is not one of u32, u64, f32, f32-offset, f64-offset");
  }
  const fs::path output(args.output);
  if (!args.output.empty() && output.extension() != ".exr")
    throw InputError(args.output + ": -o: the table is written as .exr, not '" + output.extension().string() + "'");
  if (!args.output.empty()) checkOutputFileFolder(output, "-o");
  CommandContext context(global);
  SatPipelines pipelines(context.device(), context.shaders());

  TexelImage image = loadImageFile(args.image, maxTextureDimension(context.device(), 2), "IMAGE");
  const ColorSpace color_space = args.linear ? ColorSpace::Linear : ColorSpace::Srgb;
  GpuTexture texture =
      uploadSatSourceImage(context.device(), image, color_space, fs::path(args.image).filename().string());
  image.bytes = {};
  SatBuildOptions options;
  options.encoding = encoding;
  std::vector<BuildRecord> records;
  SatTable table = buildSat(pipelines, texture, options, &records);
  std::cout << args.image << ": " << table.width << "x" << table.height << " " << texelFormatName(texture.format)
            << (satSourceFor(texture.format, color_space) == SatSource::Srgb8 ? " sRGB (summed as linear16)" : "")
            << ", summed-area table " << satEncodingName(table.encoding) << ", " << table.bytes() << " bytes, built in "
            << table.build_ms << " ms (submit to fence)\n";
  if (table.encoding == SatEncoding::F32Offset || table.encoding == SatEncoding::F64Offset)
    std::cout << "offsets (per-channel mean): " << table.offsets.r << " " << table.offsets.g << " " << table.offsets.b
              << " " << table.offsets.a << "\n";
  if (!args.output.empty()) {
    writeSatExr(output, table, readSatEntries(context.device(), table), args.raw);
    std::cout << args.output << "\n";
  } else {
    std::cout << "wrote nothing (-o FILE.exr writes the table)\n";
  }
  if (args.time > 0) {
    SatTiming t = timeSatBuild(pipelines, texture, table.encoding, args.time);
    std::cout << formatSatTimingTable({t});
  }
  context.checkValidationClean();
  return kExitOk;
}

int runAccuracy(const AccuracyArgs& args, const GlobalOptions& global) {
  std::vector<SatAccuracyCase> cases;
  if (args.cases.empty())
    cases = satAccuracyCases();
  else
    for (const auto& name : args.cases) cases.push_back(satAccuracyCase(name));
  CommandContext context(global);
  SatPipelines pipelines(context.device(), context.shaders());

  std::vector<SatAccuracyRow> integer_rows, float_rows;
  bool ok = true;
  for (const auto& c : cases) {
    if (global.verbose) std::cerr << "sat-accuracy: " << c.name << " (" << c.width << "x" << c.height << ")\n";
    auto rows = measureSatAccuracy(pipelines, c, satAccuracyEncodings(c), args.boxes);
    for (const auto& r : rows) {
      if (r.integer) {
        ok = ok && r.exact_sums;
        integer_rows.push_back(r);
      } else {
        float_rows.push_back(r);
      }
    }
  }
  std::cout << "## Summed-area tables: integer data (max |box mean - exact| in value units; must be 0)\n\n"
            << formatSatAccuracyTable(integer_rows) << "\n"
            << "## Summed-area tables: float data (max |box mean - exact| / box mean of |value|)\n\n"
            << formatSatAccuracyTable(float_rows) << "\n"
            << args.boxes << " random boxes per class (one texel, small, large) plus the whole image, every "
            << "channel; exact reference: src/texture/sat_reference.cpp.\n";
  if (args.time > 0) {
    std::vector<SatTiming> timings;
    for (const char* name : {"random-u8", "random-u16", "hdr"}) {
      const SatAccuracyCase& c = satAccuracyCase(name);
      TexelImage image = c.make();
      GpuTexture texture = uploadSatSourceImage(context.device(), image, c.color_space, c.name);
      image.bytes = {};
      for (SatEncoding e : satAccuracyEncodings(c)) timings.push_back(timeSatBuild(pipelines, texture, e, args.time));
    }
    std::cout << "\n## Build time on " << context.device().name() << " (GPU timestamps, median of " << args.time
              << ")\n\n"
              << formatSatTimingTable(timings);
  }
  context.checkValidationClean();
  return ok ? kExitOk : kExitToleranceFailed;
}

}  // namespace

std::function<int()> addSatCommands(CLI::App& app, const GlobalOptions& global) {
  auto sat = std::make_shared<SatArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sat", "Build an image's summed-area table on the device and write it as a float EXR for inspection");
  cmd->add_option("image", sat->image, "Input image (PNG, JPEG, TIFF, EXR, ...)")->required();
  cmd->add_option("-o,--output", sat->output,
                  "Output .exr: (W+1)x(H+1) RGBA 32-bit float, pixel (i, j) = sum of the texels x < i, y < j "
                  "(row 0 and column 0 are zero), in value units (8/16-bit normalized, sRGB decoded to linear)");
  cmd->add_option("--encoding", sat->encoding,
                  "u32, u64, f32 (naive baseline), f32-offset, f64-offset (default: u32 when the image sum fits in "
                  "32 bits, else u64, for 8/16-bit data; f64-offset for half/float data)");
  auto srgb = cmd->add_flag("--srgb", sat->srgb, "8-bit input is sRGB-encoded: sum linear light as linear16 (default)");
  auto linear = cmd->add_flag("--linear", sat->linear, "8-bit input is linear: sum the 8-bit codes");
  srgb->excludes(linear);
  cmd->add_flag("--raw", sat->raw,
                "Write the entries in stored units (codes, linear16, or value minus the offset) instead of values");
  cmd->add_option("--time", sat->time, "Also time N builds against the copy floor (GPU timestamps, median)");
  cmd->footer(
      "The EXR holds 32-bit floats: a u32/u64 table (exact on the device) is rounded to 24 significant bits "
      "there, and an f64 table likewise; the file is for looking at, filters read the table itself. Metadata: "
      "texfilter:sat_encoding, texfilter:sat_units, texfilter:sat_offset, texfilter:sat_range (value = stored / "
      "range).");

  auto accuracy = std::make_shared<AccuracyArgs>();
  CLI::App* acc =
      app.add_subcommand("sat-accuracy",
                         "Measure the summed-area table encodings on the numerical-stability cases against an exact "
                         "CPU reference and print the error tables (and build times); exit 1 if an integer table "
                         "is not exact");
  acc->add_option("--case", accuracy->cases, "Only these cases (default: all)")->allow_extra_args(false);
  acc->add_option("--boxes", accuracy->boxes, "Random boxes per class")->capture_default_str();
  acc->add_option("--time", accuracy->time, "Builds timed per table (0: no timing)")->capture_default_str();

  return [sat, accuracy, cmd, &global]() {
    if (cmd->parsed()) return runSat(*sat, global);
    return runAccuracy(*accuracy, global);
  };
}

}  // namespace tf
