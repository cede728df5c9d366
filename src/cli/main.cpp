// texfilter's command-line front end: parses the command and maps errors to exit codes
// (0 ok, 1 outside tolerance, 2 bad input or usage, 3 Vulkan or device failure, 4 an output file
// could not be written).
#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/bench_build_command.h"
#include "cli/check_command.h"
#include "cli/bench_command.h"
#include "cli/compare_command.h"
#include "cli/global_options.h"
#include "cli/mips_command.h"
#include "cli/render_command.h"
#include "cli/view_command.h"
#include "cli/sat_command.h"
#include "cli/watch_command.h"
#include "core/errors.h"
#include "core/temporary_files.h"
#include "core/output_error.h"

int main(int argc, char** argv) {
  using namespace tf;
  installTemporaryFileCleanup();  // SIGINT/SIGTERM leave no hidden partial or scratch file
  CLI::App app{"texfilter: render, build and compare texture filters on Vulkan (lavapipe by default)"};
  app.set_version_flag("--version", "texfilter " TEXFILTER_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // global options may also follow the command
  app.footer("Exit codes: 0 success, 1 a comparison fell outside its tolerance, 2 bad input or usage, "
             "3 Vulkan or device failure, 4 an output file could not be written (full disk; the previous file is "
             "kept).");
  GlobalOptions global;
  addGlobalOptions(app, global);
  std::function<int()> selected;
  auto render = addRenderCommand(app, global);
  auto compare = addCompareCommand(app, global);
  auto check = addCheckCommand(app, global);
  auto watch = addWatchCommand(app, global);
  auto view = addViewCommand(app, global);
  auto mips = addMipsCommand(app, global);
  auto bench_build = addBenchBuildCommand(app, global);
  auto bench = addBenchCommand(app, global);
  auto sat = addSatCommands(app, global);
  CLI::App* devices = app.add_subcommand("devices", "List the Vulkan devices the loader sees");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  try {
    if (devices->parsed()) {
      for (const auto& line : Device::listDevices()) std::cout << line << "\n";
      return kExitOk;
    }
    if (app.got_subcommand("check")) return check();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("mips")) return mips();
    if (app.got_subcommand("bench-build")) return bench_build();
    if (app.got_subcommand("bench")) return bench();
    if (app.got_subcommand("sat") || app.got_subcommand("sat-accuracy")) return sat();
    if (app.got_subcommand("watch")) return watch();
    if (app.got_subcommand("view")) return view();
    return render();
  } catch (const InputError& e) {
    std::cerr << "texfilter: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::cerr << "texfilter: " << e.what() << "\n";
    return kExitWriteFailed;
  } catch (const DeviceError& e) {
    std::cerr << "texfilter: " << e.what() << "\n";
    return kExitDeviceFailure;
  } catch (const std::exception& e) {
    std::cerr << "texfilter: internal error: " << e.what() << "\n";
    return kExitDeviceFailure;
  }
}
