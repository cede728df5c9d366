#version 460
// Ground truth for the benchmark, the pipeline without the rows: the pixels the host's plan gives
// the area samples, or every pixel where it gives none the rows (shaders/include/reference_pixel.glsl;
// eval/reference_rows.frag takes the planned pixels). Parameters: ReferencePush
// (shaders/include/reference_types.h).
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#define REFERENCE_ROWS 0
#include "reference_pixel.glsl"
