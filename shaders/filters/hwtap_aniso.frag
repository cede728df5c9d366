#version 460
// Custom `hwtap-aniso-N`: Feline (McCormack, Perry, Farkas and Jouppi, "Feline: Fast Elliptical
// Lines for Anisotropic Texture Mapping", SIGGRAPH 1999) with our level, placement and weights.
// The ellipse (SVD of the Jacobian) gives major and minor in texels; the minor is widened so that
// major/minor <= N and gives the level (as aniso-N). The probes stand for a box of length major
// along the major axis, each probe one minor wide: lattice probes one minor apart from the centre
// out to +-(major - minor) / 2, and at each end one probe in the middle of the leftover, its
// weight rising from 0 as the leftover grows (hardwareTapsOnSegment). A pixel with major below
// 1.25 minor takes one probe; the count grows by two where the end probes enter, and nothing
// jumps there (they enter with weight 0 and become lattice points at full weight). Equal weights
// (a box, the shape of the truth's pre-image); at most N + 1 probes. Each probe is one hardware
// trilinear lookup. CPU twin: cpuHardwareTapAniso (src/filters/hardware_tap_filters.cpp).
#extension GL_GOOGLE_include_directive : require
#include "hardware_taps.glsl"

layout(constant_id = SPEC_MAX_ANISO) const int MAX_ANISO = 16;

void main() {
  Footprint f = pixelFootprint();
  Ellipse e = footprintEllipse(f);
  float minor = max(e.minor, e.major / float(MAX_ANISO));
  float lambda = clampLod(safeLog2(minor));
  float half_len = 0.5 * max(e.major - minor, 0.0);
  vec2 dir = e.major_dir / vec2(levelSize(0).xy);
  out_color = shade(hardwareTapsOnSegment(f.coord, dir, half_len, minor, 0.0, lambda, MAX_ANISO / 2));
}
