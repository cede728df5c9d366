// The schema command.
#include "cli/schema_command.h"

#include <memory>

#include "cli/text_output.h"
#include "eval/golden.h"
#include "scene/scene_schema.h"

namespace tf {

std::function<int()> addSchemaCommand(CLI::App& app) {
  auto output = std::make_shared<std::string>();
  auto tolerance = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "schema", "Print the JSON Schema of scene files (for editors: \"$schema\" in a scene names it)");
  cmd->add_option("-o,--output", *output, "Write it to FILE instead of stdout");
  cmd->add_flag("--tolerance", *tolerance, "The schema of check's tolerance.json instead");
  return [output, tolerance]() {
    return printOrWriteText(*output, (*tolerance ? toleranceSchema().dump(2) : sceneSchema().dump(2)) + "\n");
  };
}

}  // namespace tf
