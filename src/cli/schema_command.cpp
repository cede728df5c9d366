// The schema command.
#include "cli/schema_command.h"

#include <iostream>
#include <memory>

#include "core/errors.h"
#include "eval/golden.h"
#include "eval/image_writer.h"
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
    const std::string text = (*tolerance ? toleranceSchema().dump(2) : sceneSchema().dump(2)) + "\n";
    if (output->empty())
      std::cout << text;
    else
      writeTextAtomically(*output, text);
    return int(kExitOk);
  };
}

}  // namespace tf
