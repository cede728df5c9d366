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

  DeviceOptions deviceOptions() const {
    DeviceOptions options;
    options.device_selector = device;
    options.verbose = verbose;
    options.validation = validate;
    options.untrusted_draw_limit_s = draw_timeout;
    return options;
  }
};

void addGlobalOptions(CLI::App& app, GlobalOptions& options);

// Throws DeviceError when validation was on and reported anything.
void checkValidationClean(const Device& device);

}  // namespace tf
