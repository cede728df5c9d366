#version 460
// Ground truth for the benchmark, the pipeline with the rows: the pixels the host's plan gives the
// rows, within their bounding box (shaders/include/reference_pixel.glsl; eval/reference.frag takes
// the others). Parameters: ReferencePush (shaders/include/reference_types.h).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#define REFERENCE_ROWS 1
#include "reference_pixel.glsl"
