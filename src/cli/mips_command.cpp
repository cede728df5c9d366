// The mips command.
#include "cli/mips_command.h"

#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command_context.h"
#include "cli/output_file_check.h"
#include "core/errors.h"
#include "eval/mip_chain_writer.h"
#include "texture/gpu_texture.h"
#include "texture/mip_chain.h"
#include "texture/texel_format.h"
#include "vk/image_readback.h"

namespace tf {

namespace {

struct MipsArgs {
  std::string image;
  std::string output;
  bool srgb = false;
  bool linear = false;
};

std::string describeBytes(uint64_t bytes) {
  std::ostringstream s;
  s << bytes << " bytes (" << std::fixed << std::setprecision(2) << bytes / (1024.0 * 1024.0) << " MiB)";
  return s.str();
}

int run(const MipsArgs& args, const GlobalOptions& global) {
  const std::filesystem::path output(args.output);
  if (!isMipChainFileType(output))
    throw InputError(args.output + ": -o: a mip chain is written as .tif or .exr, not '" + output.extension().string() +
                     "'");
  checkOutputFileFolder(output, "-o");
  CommandContext context(global);

  HostTexture host;
  host.name = std::filesystem::path(args.image).filename().string();
  host.dimension = 2;
  host.color_space = args.linear ? ColorSpace::Linear : ColorSpace::Srgb;
  // Level 0 only: the chain is always built here, whatever levels the file stores.
  host.levels.push_back(loadImageFile(args.image, maxTextureDimension(context.device(), 2), "IMAGE"));
  const TexelFormat format = host.levels.front().format;
  const bool srgb = format == TexelFormat::Rgba8 && host.color_space == ColorSpace::Srgb;

  TextureBuildOptions options;
  options.mip_chain = true;
  options.rebuild_mips = true;
  std::vector<BuildRecord> records;
  GpuTexture texture = uploadTexture(context.device(), context.shaders(), host, options, &records);
  if (global.verbose)
    for (const auto& r : records)
      std::cerr << "built " << r.what << ": " << r.bytes << " bytes in " << r.milliseconds << " ms\n";

  writeMipChainFile(output, readBackLevels(context.device(), texture), host.color_space);
  context.checkValidationClean();

  const MipChainMemory memory = mipChainMemory(texture.extent, texture.levels, format);
  std::cout << args.output << ": " << texture.levels << " levels, " << texture.extent.width << "x"
            << texture.extent.height << " down to 1x1, " << texelFormatName(format) << (srgb ? " sRGB" : " linear")
            << "\n";
  std::cout << "chain memory: " << describeBytes(memory.chain_bytes) << ", level 0 "
            << describeBytes(memory.level0_bytes) << ", overhead " << std::fixed << std::setprecision(1)
            << 100.0 * memory.overhead() << "% over level 0\n";
  return kExitOk;
}

}  // namespace

std::function<int()> addMipsCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<MipsArgs>();
  CLI::App* cmd =
      app.add_subcommand("mips",
                         "Build an image's mip chain on the device (compute shaders) and write every level into one "
                         "multi-level TIFF or EXR; prints the chain's memory and its overhead over level 0");
  cmd->add_option("image", args->image, "Input image (PNG, JPEG, TIFF, EXR, ...; only level 0 is read)")->required();
  cmd->add_option("-o,--output", args->output, "Output file: .tif (texels as stored) or .exr (linear values)")
      ->required();
  auto srgb = cmd->add_flag("--srgb", args->srgb, "8-bit input is sRGB-encoded: average in linear light (default)");
  auto linear = cmd->add_flag("--linear", args->linear, "8-bit input is linear: average the values as they are");
  srgb->excludes(linear);
  cmd->footer("16-bit and float inputs are always linear.");
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
