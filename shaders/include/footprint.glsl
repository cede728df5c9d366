// The pixel's footprint in texture space, shared by every custom filter mode: the coordinate,
// its screen derivatives (like the hardware, or exact), the Vulkan/lecture level of detail, and
// the footprint's axes. The CPU twin is src/filters/footprint.cpp.
#ifndef TEXFILTER_FOOTPRINT_GLSL
#define TEXFILTER_FOOTPRINT_GLSL

#include "texel_access.glsl"

layout(constant_id = SPEC_DERIVATIVES) const int DERIVATIVES = DERIVATIVES_SCREEN;

struct Footprint {
  vec3 coord;  // normalized texture coordinate
  vec3 dx;     // d coord / d x_screen, in texels of level 0
  vec3 dy;     // d coord / d y_screen, in texels of level 0
};

// `analytic`: the exact per-pixel Jacobian (perspective interpolation), else per 2x2 quad.
Footprint pixelFootprintFrom(bool analytic) {
  Footprint f;
  f.coord = textureCoord();
  vec3 dcx, dcy;
  if (analytic && !AFFINE) {
    // coord = q / r with q = coord/w and r = 1/w linear in screen space (r is gl_FragCoord.w),
    // so their screen derivatives are exact and so is the quotient rule: exact per pixel.
    float r = gl_FragCoord.w;
    vec3 q = f.coord * r;
    vec3 dq_x = dFdx(q), dq_y = dFdy(q);
    float dr_x = dFdx(r), dr_y = dFdy(r);
    dcx = (dq_x * r - q * dr_x) / (r * r);
    dcy = (dq_y * r - q * dr_y) / (r * r);
  } else {
    // Like the hardware on lavapipe: one set of derivatives per 2x2 quad, the differences
    // from the quad's top-left pixel (ddx = TR - TL, ddy = BL - TL). dFdxCoarse is per row on
    // lavapipe, so the top row's ddx and the left column's ddy are recovered with fine second
    // differences (portable: derivatives only).
    vec3 ddx = dFdxFine(f.coord), ddy = dFdyFine(f.coord);
    bool bottom = (int(gl_FragCoord.y) & 1) == 1;
    bool right = (int(gl_FragCoord.x) & 1) == 1;
    dcx = bottom ? ddx - dFdyFine(ddx) : ddx;
    dcy = right ? ddy - dFdxFine(ddy) : ddy;
  }
  // The quad's viewport is flipped (negative height): screen y grows downwards either way.
  vec3 size = vec3(levelSize(0));
  f.dx = dcx * size;
  f.dy = dcy * size;
  if (TEXTURE_DIM < 3) { f.dx.z = 0.0; f.dy.z = 0.0; }
  if (TEXTURE_DIM < 2) { f.dx.y = 0.0; f.dy.y = 0.0; }
  return f;
}

// The footprint as the scene's `derivatives` asks for it.
Footprint pixelFootprint() { return pixelFootprintFrom(DERIVATIVES == DERIVATIVES_ANALYTIC); }

// The sampler's bias and clamps, then the level range of the texture (Vulkan's lambda').
float clampLod(float lambda) {
  lambda = clamp(lambda + scene.lod.x, scene.lod.y, scene.lod.z);
  return clamp(lambda, 0.0, float(levelCount() - 1));
}

// log2 that stays finite: a zero-size footprint is magnification, an infinite one the last
// level, and a NaN one (a degenerate triangle) magnification too.
float safeLog2(float x) {
  if (isnan(x) || x <= SAFE_LOG2_MIN) return log2(SAFE_LOG2_MIN);
  return log2(min(x, SAFE_LOG2_MAX));
}

// A divisor that is never 0 (SAFE_DIVISOR_MIN at least).
float safeDivisor(float x) { return max(x, SAFE_DIVISOR_MIN); }

// The lecture's level selection D = max(|d/dx|, |d/dy|) in texels (Vulkan's rho), d = log2 D.
float lodFromLongerEdge(Footprint f) { return safeLog2(max(length(f.dx), length(f.dy))); }
// The lecture's "even more accurate" variant: the shorter edge of the pre-image.
float lodFromShorterEdge(Footprint f) { return safeLog2(min(length(f.dx), length(f.dy))); }

// Vulkan's nearest-mip level for lambda' (round half down: ceil(d + 0.5) - 1).
int nearestLevel(float lambda) { return lambda <= 0.5 ? 0 : int(ceil(lambda + 0.5)) - 1; }

// Linear interpolation between the two levels around lambda (trilinear when `bilinear`).
vec4 mipLinear(vec3 coord, float lambda) {
  int lo = int(floor(lambda));
  int hi = min(lo + 1, levelCount() - 1);
  float t = lambda - float(lo);
  vec4 a = linearTexel(coord, lo);
  if (t == 0.0 || hi == lo) return a;
  return mix(a, linearTexel(coord, hi), t);
}

// Where probe k of n spread evenly over an axis lies, in units of the axis around its middle:
// (k + 0.5) / n - 0.5 (probesAlongAxis, hardwareTapsAlongAxis in hardware_taps.glsl).
float probeOffsetAlongAxis(int k, int n) { return (float(k) + 0.5) / float(n) - 0.5; }

// The mean of n trilinear probes at level lambda spread evenly over `axis` (normalized units)
// around coord, at offsets probeOffsetAlongAxis(k, n) * axis, equal weights: aniso's and line's kernel.
vec4 probesAlongAxis(vec3 coord, vec2 axis, int n, float lambda) {
  vec4 sum = vec4(0.0);
  for (int k = 0; k < n; ++k) sum += mipLinear(coord + vec3(axis * probeOffsetAlongAxis(k, n), 0.0), lambda);
  return sum / float(n);
}

// The ellipse the pixel's footprint maps to (singular value decomposition of the 2x2 Jacobian
// [dx dy]): the major semi-axis direction and the singular values, in texels of level 0. The
// minor value comes from det/major so it stays accurate for needle-thin footprints.
struct Ellipse {
  vec2 major_dir;  // unit vector
  float major;     // largest singular value
  float minor;     // smallest singular value
};

Ellipse footprintEllipse(Footprint f) {
  vec2 a = f.dx.xy, b = f.dy.xy;
  float m00 = a.x * a.x + b.x * b.x;
  float m01 = a.x * a.y + b.x * b.y;
  float m11 = a.y * a.y + b.y * b.y;
  float half_trace = 0.5 * (m00 + m11);
  float disc = sqrt(max(0.25 * (m00 - m11) * (m00 - m11) + m01 * m01, 0.0));
  float l1 = half_trace + disc;
  float det = abs(a.x * b.y - a.y * b.x);
  Ellipse e;
  e.major = sqrt(max(l1, 0.0));
  e.minor = e.major > 0.0 ? det / e.major : 0.0;
  vec2 v1 = vec2(m01, l1 - m00), v2 = vec2(l1 - m11, m01);
  vec2 v = dot(v1, v1) >= dot(v2, v2) ? v1 : v2;
  e.major_dir = dot(v, v) > 0.0 ? normalize(v) : vec2(1.0, 0.0);
  return e;
}

#endif
