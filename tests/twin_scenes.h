// The small scenes the CPU-twin suites render (custom_filter_test.cpp, hardware_tap_test.cpp): one
// texture "t" on a plane to the horizon or a quad before the camera, the named case type whose
// name (not its bytes) GoogleTest puts into CTest's test names, and the cases both suites run.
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

// The cases both twin suites run: magnification, minification, a plane to the horizon, the repeat
// seam, mirrored and clamped wrap, odd-sized and 1x1 textures, the scene's level bias and clamp,
// analytic derivatives, affine interpolation (modes_2d), and 1D and 3D textures (modes_any_dim).
inline std::vector<TwinCase> twinCases(const std::vector<std::string>& modes_2d,
                                       const std::vector<std::string>& modes_any_dim) {
  return {
      {"HorizonPlane", twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera), modes_2d},
      {"Magnification",
       twinSceneJson(R"({"pattern": "noise", "size": [8, 8], "cells": 2})", R"([{"shape": "quad", "texture": "t"}])",
                     kTwinQuadCamera),
       modes_2d},
      {"MinifiedTiltedQuad",
       twinSceneJson(
           kTwinNoise,
           R"([{"shape": "quad", "texture": "t", "uv_scale": [6, 3], "transform": {"rotate": [-50, 20, 0]}}])",
           kTwinQuadCamera),
       modes_2d},
      {"RepeatSeam",
       twinSceneJson(kTwinNoise,
                     R"([{"shape": "quad", "texture": "t", "uv_scale": [1.5, 1.5], "uv_offset": [-0.75, -0.75]}])",
                     kTwinQuadCamera),
       modes_2d},
      {"MirroredWrap",
       twinSceneJson(
           kTwinNoise,
           R"([{"shape": "quad", "texture": "t", "uv_scale": [3, 3], "uv_offset": [-1, -1], "transform": {"rotate": [-40, 0, 0]}}])",
           kTwinQuadCamera, R"("sampler": {"wrap": "mirrored_repeat"},)"),
       modes_2d},
      {"ClampToEdgeAndBorder",
       twinSceneJson(
           kTwinNoise,
           R"([{"shape": "quad", "texture": "t", "uv_scale": [2, 2], "uv_offset": [-0.5, -0.5], "transform": {"rotate": [-40, 0, 0]}}])",
           kTwinQuadCamera,
           R"("sampler": {"wrap": ["clamp_to_edge", "clamp_to_border"], "border_color": "opaque_white"},)"),
       modes_2d},
      {"OneTexelTexture",
       twinSceneJson(R"({"pattern": "checkerboard", "size": [1, 1], "color_a": [0.2, 0.4, 0.6]})", kTwinPlane,
                     kTwinHorizonCamera),
       modes_2d},
      {"LodBiasAndClamp",
       twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera, R"("sampler": {"lod_bias": 1.5, "max_lod": 4},)"),
       modes_2d},
      {"AnalyticDerivatives",
       twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera, R"("derivatives": "analytic",)"), modes_2d},
      {"AffineInterpolation",
       twinSceneJson(kTwinChecker, kTwinPlane, kTwinHorizonCamera, R"("interpolation": "affine",)"), modes_2d},
      {"OneDimensionalRamp",
       twinSceneJson(
           R"({"pattern": "ramp", "size": [100], "stops": [{"position": 0, "color": [0, 0, 0]}, {"position": 1, "color": [1, 0.5, 0.2]}]})",
           kTwinPlane, kTwinHorizonCamera),
       modes_any_dim},
      {"SolidTexture",
       twinSceneJson(R"({"pattern": "noise", "size": [16, 16, 16], "cells": 2})",
                     R"([{"shape": "sphere", "texture": "t", "uv_scale": [0.7, 0.7, 0.7]}])",
                     R"({"position": [0, 0.5, 2.4], "target": [0, 0, 0], "fov_y": 60})"),
       modes_any_dim},
  };
}

}  // namespace tf::test
