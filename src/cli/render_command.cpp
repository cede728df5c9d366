// The render command.
#include "cli/render_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/command_context.h"
#include "cli/scene_names.h"
#include "cli/scene_overrides.h"
#include "core/errors.h"
#include "eval/contact_sheet.h"
#include "eval/image_metrics.h"
#include "eval/image_writer.h"
#include "render/device_fit.h"
#include "render/scene_renderer.h"
#include "scene/scene_parser.h"

namespace tf {

namespace {

struct RenderArgs {
  std::vector<std::string> scenes;
  std::string output_dir = "out";
  SceneOverrides overrides;
  bool exr = false;
  bool rebuild_mips = false;
  std::string contact_sheet;  // empty: DIR/contact-sheet.png when there are several scenes
  bool no_contact_sheet = false;
};

std::filesystem::path contactSheetPath(const RenderArgs& args) {
  if (args.no_contact_sheet) return {};
  if (!args.contact_sheet.empty()) return args.contact_sheet;
  if (args.scenes.size() < 2) return {};
  return std::filesystem::path(args.output_dir) / "contact-sheet.png";
}

void printBuildRecords(const std::vector<BuildRecord>& records, const SceneDesc& scene) {
  if (records.empty()) std::cerr << scene.name << ": built nothing\n";
  for (const auto& r : records) {
    std::cerr << scene.name << ": built " << r.what << " for '" << r.texture << "': " << r.bytes << " bytes in "
              << r.milliseconds << " ms";
    if (r.chain_bytes)
      std::cerr << "; the whole chain is " << r.chain_bytes << " bytes, " << std::fixed << std::setprecision(1)
                << 100.0 * r.chain_overhead << std::defaultfloat << std::setprecision(6) << "% over level 0";
    std::cerr << "\n";
  }
}

// NaN/Inf texels in file textures are reported whether or not the scene sanitizes them.
void reportNonFiniteTexels(const std::vector<BuildRecord>& records, const SceneDesc& scene) {
  for (const auto& r : records) {
    if (r.non_finite_texels == 0) continue;
    std::cerr << "texfilter: " << scene.name << ": texture '" << r.texture << "' has " << r.non_finite_texels
              << " non-finite texel(s) (NaN or Inf)"
              << (r.sanitized ? ", replaced by 0 (sanitize: true)"
                              : ", kept: filtered pixels near them are NaN or Inf (\"sanitize\": true replaces them)")
              << "\n";
  }
}

int run(const RenderArgs& args, const GlobalOptions& global) {
  // Images are DIR/<scene name>-<mode>: one set per scene.
  std::vector<SceneDesc> scenes = loadScenesForOutput(args.scenes, args.overrides);
  ensureWritableDirectory(args.output_dir);
  const std::filesystem::path sheet_path = contactSheetPath(args);
  if (!sheet_path.empty() && sheet_path.has_parent_path()) ensureWritableDirectory(sheet_path.parent_path());
  ContactSheet sheet;
  CommandContext context(global);
  if (global.verbose) context.shaders().setLog(&std::cerr);
  for (auto& scene : scenes) dropModesDeviceLacks(scene, context.device());
  for (const auto& scene : scenes) {
    std::vector<FilterMode> modes = scene.filters;
    SceneRenderer renderer(context.device(), context.shaders(), scene, modes, args.rebuild_mips);
    if (global.verbose) printBuildRecords(renderer.buildRecords(), scene);
    reportNonFiniteTexels(renderer.buildRecords(), scene);
    for (const auto& mode : modes) {
      RenderedImage image = renderer.render(mode);
      std::filesystem::path base = std::filesystem::path(args.output_dir) / (scene.name + "-" + mode.name);
      const ImageTags tags{scene.name, mode.name, context.device().name()};
      writePngSrgb(base.string() + ".png", image.width, image.height, image.rgba, tags);
      std::cout << base.string() << ".png\n";
      if (!sheet_path.empty()) sheet.add(scene.name, scene.description, mode.name, image);
      // What the PNG cannot show: NaN/Inf (written as 0) and values outside [0, 1] (clamped).
      const RangeCounts range = countOutOfRange(image.rgba);
      const uint64_t pixels = uint64_t(image.width) * image.height;
      if (range.non_finite)
        std::cerr << "texfilter: " << scene.name << ": " << mode.name << ": " << range.non_finite << " of " << pixels
                  << " pixels are NaN or Inf (0 in the PNG" << (args.exr ? ", kept in the EXR)" : ")") << "\n";
      if (range.out_of_range)
        std::cerr << "texfilter: " << scene.name << ": " << mode.name << ": " << range.out_of_range << " of " << pixels
                  << " pixels are outside [0, 1] (clamped in the PNG"
                  << (args.exr ? ", kept in the EXR)" : "; --exr keeps them)") << "\n";
      if (args.exr) {
        writeExrLinear(base.string() + ".exr", image.width, image.height, image.rgba, tags);
        std::cout << base.string() << ".exr\n";
      }
      if (global.verbose)
        std::cerr << scene.name << ": " << mode.name << " drawn in " << image.gpu_ms << " ms (GPU), " << image.wall_ms
                  << " ms (submit to fence)\n";
    }
  }
  if (!sheet_path.empty()) {
    std::string warning;
    if (!sheet.write(sheet_path, &warning)) std::cerr << "texfilter: contact sheet: " << warning << "\n";
    std::cout << sheet_path.string() << "\n";
  }
  context.checkValidationClean();
  return kExitOk;
}

}  // namespace

std::function<int()> addRenderCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render scenes with each of their filter modes into DIR/<scene>-<filter>.png");
  addSceneFilesArgument(*cmd, args->scenes);
  cmd->add_option("-o,--output", args->output_dir, "Output folder (created if missing)")->capture_default_str();
  addOverrideOptions(*cmd, args->overrides);
  cmd->add_flag("--exr", args->exr, "Also write a linear float EXR of each image");
  cmd->add_flag("--rebuild-mips", args->rebuild_mips,
                "Build mip chains on the device even for texture files that store their own MIP levels "
                "(by default those levels are used as they are)");
  cmd->add_option("--contact-sheet", args->contact_sheet,
                  "Also write one PNG of labelled thumbnails of every image here (default with several scenes: "
                  "DIR/contact-sheet.png)");
  cmd->add_flag("--no-contact-sheet", args->no_contact_sheet, "Write no contact sheet");
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
