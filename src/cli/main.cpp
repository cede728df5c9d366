// texfilter's command-line front end: parses the command and maps errors to exit codes
// (0 ok, 1 outside tolerance, 2 bad input or usage, 3 Vulkan or device failure, 4 an output file
// could not be written).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <optional>
#include <set>

#include "cli/bench_build_command.h"
#include "cli/bench_command.h"
#include "cli/check_command.h"
#include "cli/command_suggestion.h"
#include "cli/compare_command.h"
#include "cli/global_options.h"
#include "cli/manual_page.h"
#include "cli/mips_command.h"
#include "cli/render_command.h"
#include "cli/sat_command.h"
#include "cli/schema_command.h"
#include "cli/view_command.h"
#include "cli/watch_command.h"
#include "core/errors.h"
#include "core/nearest_name.h"
#include "core/output_error.h"
#include "core/stop_request.h"
#include "core/temporary_files.h"
#include "core/terminal_text.h"
#include "eval/run_info.h"

namespace {

// CLI11's message in one line (some span several), e.g. "render: scenes is required".
std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

bool asksForHelpOrVersion(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "--version") return true;
  }
  return false;
}

// The long options of `scope` (a command, or the program's global options), with their dashes.
std::vector<std::string> longOptionsOf(const CLI::App* scope) {
  std::vector<std::string> names;
  for (const CLI::Option* option : scope->get_options())
    for (const auto& name : option->get_lnames()) names.push_back("--" + name);
  return names;
}

// The long options of `scope` that take a value (`--draw-timeout 5`), from CLI11's own
// definitions, so the command word is found after any of them.
std::set<std::string> valueOptionsOf(const CLI::App* scope) {
  std::set<std::string> names;
  for (const CLI::Option* option : scope->get_options())
    if (option->get_items_expected_min() > 0)
      for (const auto& name : option->get_lnames()) names.insert("--" + name);
  return names;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tf;
  recordCommandLine(argc, argv);
  escapeControlCharactersOnStandardStreams();  // names from files and scenes reach the terminal
  installTemporaryFileCleanup();               // SIGINT/SIGTERM leave no hidden partial or scratch file
  CLI::App app{"texfilter: render, build and compare texture filters on Vulkan (lavapipe by default)", "texfilter"};
  app.set_version_flag("--version", "texfilter " TEXFILTER_VERSION);
  app.require_subcommand(1);
  app.fallthrough();  // global options may also follow the command
  app.footer(
      "Exit codes: 0 success, 1 a comparison fell outside its tolerance, 2 bad input or usage, "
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
  auto schema = addSchemaCommand(app);
  auto generated_docs = addGeneratedDocsCommands(app);
  CLI::App* devices = app.add_subcommand("devices",
                                         "List the Vulkan devices the loader sees, each with the optional features it "
                                         "lacks and what texfilter does there");
  app.add_subcommand("help", "Print this usage, or with a command its options (texfilter help render)");

  // Usage before parsing: no command, `help [COMMAND]`, and a mistyped command get the usage or the
  // nearest command rather than CLI11's "A subcommand is required".
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    commands.push_back(sub->get_name());
  std::string command_list;  // the ones a user sees: man-page and completion are for the build
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (!sub->get_group().empty()) command_list += (command_list.empty() ? "" : ", ") + sub->get_name();
  std::optional<std::string> word = firstCommandWord(argc, argv, valueOptionsOf(&app));
  if (!word && !asksForHelpOrVersion(argc, argv)) {
    std::cerr << app.help() << "texfilter: no command given (texfilter help COMMAND shows a command's options)\n";
    return kExitBadInput;
  }
  if (word == "help") {
    int at = 1;
    while (at < argc && std::string(argv[at]) != "help") ++at;
    if (at + 1 >= argc) {
      std::cout << app.help();
      return kExitOk;
    }
    const std::string topic = argv[at + 1];
    if (std::find(commands.begin(), commands.end(), topic) != commands.end() && topic != "help") {
      std::cout << app.get_subcommand(topic)->help();
      return kExitOk;
    }
    word.emplace(topic);  // judged below as a command word
  }
  if (word && std::find(commands.begin(), commands.end(), *word) == commands.end()) {
    // `--devce 0 render`: the unknown option before the word, not the word, is the mistake.
    int at = 1;
    while (at < argc && argv[at] != *word) ++at;
    const std::vector<std::string> global_options = longOptionsOf(&app);
    if (auto unknown = unknownLongOptions(at, argv, global_options); !unknown.empty()) {
      std::cerr << "texfilter: unknown option " << unknown.front() << didYouMean(unknown.front(), global_options)
                << " (texfilter help)\n";
      return kExitBadInput;
    }
    std::cerr << "texfilter: '" << *word << "' is not a command" << didYouMean(*word, commands)
              << " (commands: " << command_list << "; texfilter help COMMAND shows its options)\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, naming the command, as every other bad input is reported; a mistyped option gets
    // the nearest of the command's and the global options.
    std::vector<std::string> options = longOptionsOf(&app);
    if (word)
      for (auto& name : longOptionsOf(app.get_subcommand(*word))) options.push_back(name);
    std::string suggestion;
    for (const auto& unknown : unknownLongOptions(argc, argv, options))
      if (suggestion.empty()) suggestion = didYouMean(unknown, options);
    std::cerr << "texfilter: " << (word ? *word + ": " : std::string()) << oneLine(e.what()) << suggestion
              << " (texfilter help" << (word ? " " + *word : std::string()) << ")\n";
    return kExitBadInput;
  }
  try {
    if (devices->parsed()) {
      for (const auto& line : Device::describeDevices()) std::cout << line << "\n";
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
    if (app.got_subcommand("schema")) return schema();
    if (app.got_subcommand("man-page") || app.got_subcommand("completion")) return generated_docs();
    return render();
  } catch (const StopRequested&) {  // SIGINT/SIGTERM under watch or view: long work abandoned
    return kExitOk;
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
