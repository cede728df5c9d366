// The key table of scene files.
#include "scene/scene_keys.h"

namespace tf {

const KeyList& sceneKeys(SceneObject object) {
  static const KeyList root = {"description",  "image",   "camera",  "background", "interpolation",
                               "derivatives",  "shading", "sampler", "textures",   "objects",
                               "filter_modes", "filters", "bench"};
  static const KeyList image = {"width", "height"};
  static const KeyList camera = {"position", "target", "up", "fov_y", "near", "far"};
  static const KeyList shading = {"model", "light_direction", "light_color", "ambient"};
  static const KeyList sampler = {"wrap", "max_anisotropy", "lod_bias", "min_lod", "max_lod", "border_color"};
  static const KeyList procedural = {"type",   "pattern", "size",       "dimension", "color_space",
                                     "format", "cells",   "line_width", "frequency", "octaves",
                                     "seed",   "color_a", "color_b",    "stops",     "reaction_diffusion"};
  static const KeyList file = {"type", "path", "color_space", "dimension", "format", "sanitize"};
  static const KeyList stop = {"position", "color"};
  static const KeyList reaction_diffusion = {"steps", "feed", "kill", "diffusion", "time_step", "spots", "spot_radius"};
  static const KeyList scene_object = {"shape", "texture", "transform", "uv_scale", "uv_offset", "segments", "rings"};
  static const KeyList transform = {"translate", "rotate", "scale"};
  static const KeyList bench = {"max_rmse", "reference_samples", "reference_density", "reference_max_axis"};
  static const KeyList filter_mode = {"shader",      "needs",    "two_dimensional_only", "compare_with",
                                      "min_psnr_db", "max_rmse", "description"};
  switch (object) {
    case SceneObject::Root: return root;
    case SceneObject::Image: return image;
    case SceneObject::Camera: return camera;
    case SceneObject::Shading: return shading;
    case SceneObject::Sampler: return sampler;
    case SceneObject::ProceduralTexture: return procedural;
    case SceneObject::FileTexture: return file;
    case SceneObject::RampStop: return stop;
    case SceneObject::ReactionDiffusion: return reaction_diffusion;
    case SceneObject::Object: return scene_object;
    case SceneObject::Transform: return transform;
    case SceneObject::Bench: return bench;
    case SceneObject::FilterModeDecl: return filter_mode;
  }
  return root;
}

std::string_view sceneObjectName(SceneObject object) {
  switch (object) {
    case SceneObject::Root: return "scene";
    case SceneObject::Image: return "image";
    case SceneObject::Camera: return "camera";
    case SceneObject::Shading: return "shading";
    case SceneObject::Sampler: return "sampler";
    case SceneObject::ProceduralTexture: return "procedural_texture";
    case SceneObject::FileTexture: return "file_texture";
    case SceneObject::RampStop: return "ramp_stop";
    case SceneObject::ReactionDiffusion: return "reaction_diffusion";
    case SceneObject::Object: return "object";
    case SceneObject::Transform: return "transform";
    case SceneObject::Bench: return "bench";
    case SceneObject::FilterModeDecl: return "filter_mode";
  }
  return "scene";
}

}  // namespace tf
