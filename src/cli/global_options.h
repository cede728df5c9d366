// Options every texfilter command takes (device choice, verbosity, validation, shader folder).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "vk/device.h"

namespace tf {

struct GlobalOptions {
  std::string device;
  bool verbose = false;
  bool validate = false;
  std::string shader_dir;
  double draw_timeout = 60;

  // The device these options ask for; TEXFILTER_VALIDATE=1 (the tests set it) turns validation on
  // as --validate does, TEXFILTER_TEST_HIDE_FEATURES=samplerAnisotropy hides that feature.
  DeviceOptions deviceOptions() const;
};

void addGlobalOptions(CLI::App& app, GlobalOptions& options);

// Throws DeviceError when validation was on and reported anything.
void checkValidationClean(const Device& device);

}  // namespace tf
