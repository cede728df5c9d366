#version 460
// Custom `hwtap-ewa`: an elliptical Gaussian approximated by weighted hardware trilinear probes
// along the ellipse's major axis (Mavridis and Papaioannou, "High Quality Elliptical Texture
// Filtering on GPU", I3D 2011). The ellipse is ewa.frag's (semi-axes: the singular values of the
// Jacobian, eccentricity clamped to 16 by widening the minor); the level comes from the minor
// semi-axis, so a probe blurs across the minor axis. Probes one minor apart on the segment of
// half-length major - minor with ewa.frag's Gaussian exp(-2 (d / major)^2) of their distance d
// along the major axis, the ends placed as in hwtap-aniso (hardwareTapsOnSegment: one probe for a
// circle, no seam where the count changes; at most 33). CPU twin: cpuHardwareTapEwa
// (src/filters/hardware_tap_filters.cpp).
#extension GL_GOOGLE_include_directive : require
#include "hardware_taps.glsl"

layout(constant_id = SPEC_MAX_ANISO) const int MAX_ECCENTRICITY = EWA_MAX_ECCENTRICITY;

void main() {
  Footprint f = pixelFootprint();
  Ellipse e = footprintEllipse(f);
  float minor = max(e.minor, e.major / float(MAX_ECCENTRICITY));
  float lambda = clampLod(safeLog2(minor));
  float half_len = max(e.major - minor, 0.0);
  float falloff = e.major > 0.0 ? 2.0 / (e.major * e.major) : 0.0;
  vec2 dir = e.major_dir / vec2(levelSize(0).xy);
  out_color = shade(hardwareTapsOnSegment(f.coord, dir, half_len, minor, falloff, lambda, MAX_ECCENTRICITY));
}
