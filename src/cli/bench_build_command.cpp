// The bench-build command.
#include "cli/bench_build_command.h"

#include <iostream>
#include <memory>

#include "cli/command_context.h"
#include "core/errors.h"
#include "eval/bench_build.h"
#include "eval/image_writer.h"

namespace tf {

namespace {

struct BenchBuildArgs {
  BenchBuildOptions options;
  std::string output_dir = "out";
};

int run(const BenchBuildArgs& args, const GlobalOptions& global) {
  ensureWritableDirectory(args.output_dir);
  CommandContext context(global);
  auto rows = runBuildBenchmark(context.device(), context.shaders(), args.options, &std::cerr);
  context.checkValidationClean();
  const std::string markdown = benchBuildMarkdown(rows, context.device().name(), args.options.runs);
  std::cout << markdown;
  const std::filesystem::path dir(args.output_dir);
  writeTextAtomically(dir / "bench_build.md", markdown);
  writeTextAtomically(dir / "bench_build.json",
                      benchBuildJson(rows, context.device().name(), args.options.runs).dump(2) + "\n");
  std::cerr << "bench-build: wrote " << (dir / "bench_build.md").string() << " and "
            << (dir / "bench_build.json").string() << "\n";
  return kExitOk;
}

}  // namespace

std::function<int()> addBenchBuildCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<BenchBuildArgs>();
  CLI::App* cmd =
      app.add_subcommand("bench-build",
                         "Time the compute mip chain against the vkCmdBlitImage chain, the CPU reference and the copy "
                         "floor (and the summed-area table against its floor), RGBA8 (UNORM and sRGB) and RGBA16F");
  cmd->add_option("--sizes", args->options.sizes, "Square texture sizes")
      ->delimiter(',')
      ->check(CLI::Range(1u, 16384u))
      ->capture_default_str();
  cmd->add_option("--runs", args->options.runs, "Timed runs after one warm-up (the median is reported)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("!--no-sat", args->options.sat, "Leave out the summed-area table columns");
  cmd->add_option("-o,--output", args->output_dir, "Folder for bench_build.md and bench_build.json")
      ->capture_default_str();
  return [args, &global]() { return run(*args, global); };
}

}  // namespace tf
