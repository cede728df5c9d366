#version 460
// G-buffer pass: writes each pixel's texture coordinate and its derivatives exactly as the
// custom modes see them (same footprint code), for the CPU twins and the CPU peer filters.
// Three passes (SPEC_GBUFFER_PART): 0 = (coord.xyz, object index + 1), 1 = (dx.xyz in texels, 0),
// 2 = (dy.xyz in texels, 0). Background pixels keep the clear value (w = 0).
#extension GL_GOOGLE_include_directive : require
#include "footprint.glsl"

layout(constant_id = SPEC_GBUFFER_PART) const int PART = 0;

void main() {
  Footprint f = pixelFootprint();
  if (PART == 0) out_color = vec4(f.coord, float(draw.object_index + 1u));
  else if (PART == 1) out_color = vec4(f.dx, 0.0);
  else out_color = vec4(f.dy, 0.0);
}
