// The names a scene file uses for each enumerated value, shared by the parser and the JSON Schema
// (scene_schema.h).
#pragma once

#include <string_view>

#include "scene/scene.h"

namespace tf {

template <typename T>
struct Named {
  std::string_view name;
  T value;
};

inline constexpr Named<ColorSpace> kColorSpaces[] = {{"srgb", ColorSpace::Srgb}, {"linear", ColorSpace::Linear}};
inline constexpr Named<TextureSource> kTextureSources[] = {{"procedural", TextureSource::Procedural},
                                                           {"file", TextureSource::File}};
inline constexpr Named<ProceduralPattern> kPatterns[] = {{"checkerboard", ProceduralPattern::Checkerboard},
                                                         {"grid", ProceduralPattern::GridLines},
                                                         {"zone_plate", ProceduralPattern::ZonePlate},
                                                         {"noise", ProceduralPattern::ValueNoise},
                                                         {"ramp", ProceduralPattern::Ramp},
                                                         {"reaction_diffusion", ProceduralPattern::ReactionDiffusion}};
inline constexpr Named<TexelFormat> kFormats[] = {{"rgba8", TexelFormat::Rgba8},
                                                  {"rgba16", TexelFormat::Rgba16},
                                                  {"rgba16f", TexelFormat::Rgba16F},
                                                  {"rgba32f", TexelFormat::Rgba32F}};
inline constexpr Named<WrapMode> kWrapModes[] = {{"repeat", WrapMode::Repeat},
                                                 {"mirrored_repeat", WrapMode::MirroredRepeat},
                                                 {"clamp_to_edge", WrapMode::ClampToEdge},
                                                 {"clamp_to_border", WrapMode::ClampToBorder}};
inline constexpr Named<BorderColor> kBorderColors[] = {{"transparent_black", BorderColor::TransparentBlack},
                                                       {"opaque_black", BorderColor::OpaqueBlack},
                                                       {"opaque_white", BorderColor::OpaqueWhite}};
inline constexpr Named<ShapeType> kShapes[] = {{"plane", ShapeType::Plane},
                                               {"quad", ShapeType::Quad},
                                               {"cube", ShapeType::Cube},
                                               {"sphere", ShapeType::Sphere},
                                               {"cylinder", ShapeType::Cylinder}};
inline constexpr Named<ShadingModel> kShadingModels[] = {{"unlit", ShadingModel::Unlit},
                                                         {"lambert", ShadingModel::Lambert}};
inline constexpr Named<Interpolation> kInterpolations[] = {{"perspective", Interpolation::Perspective},
                                                           {"affine", Interpolation::Affine}};
inline constexpr Named<DerivativeSource> kDerivativeSources[] = {{"screen", DerivativeSource::Screen},
                                                                 {"analytic", DerivativeSource::Analytic}};

}  // namespace tf
