// The small scenes the CPU-twin suites render (custom_filter_test.cpp, hardware_tap_test.cpp): one
// texture "t" on a plane to the horizon or a quad before the camera, and the named case type whose
// name (not its bytes) GoogleTest puts into CTest's test names.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace tf::test {

// A 96x72 scene with texture `texture` as "t", the objects and camera given, `extra` top-level
// fields (each followed by a comma), and a placeholder filter list (the suites name their modes).
inline std::string twinSceneJson(const std::string& texture, const std::string& objects, const std::string& camera,
                                 const std::string& extra = "") {
  return R"({"image": {"width": 96, "height": 72}, "camera": )" + camera + R"(, "textures": {"t": )" + texture +
         R"(}, "objects": )" + objects + R"(, )" + extra + R"("filters": ["nearest"]})";
}

inline const std::string kTwinChecker =
    R"({"pattern": "checkerboard", "size": [64, 64], "cells": 8, "color_space": "srgb"})";
inline const std::string kTwinNoise = R"({"pattern": "noise", "size": [61, 37], "cells": 4, "color_space": "srgb"})";
inline const std::string kTwinPlane =
    R"([{"shape": "plane", "texture": "t", "transform": {"scale": [10, 1, 10]}, "uv_scale": [8, 8]}])";
inline const std::string kTwinHorizonCamera =
    R"({"position": [0, 0.4, 3], "target": [0, 0, -10], "fov_y": 60, "near": 0.05})";
inline const std::string kTwinQuadCamera = R"({"position": [0, 0, 2.2], "target": [0, 0, 0], "fov_y": 60})";

struct TwinCase {
  const char* name;
  std::string scene;  // JSON
  std::vector<std::string> modes;
};

// GoogleTest prints a parameter into the CTest name; its name keeps the name stable from run to run.
inline void PrintTo(const TwinCase& c, std::ostream* os) { *os << c.name; }

}  // namespace tf::test
