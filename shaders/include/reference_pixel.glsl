// One pixel's share of the ground truth, the body of eval/reference.frag (REFERENCE_ROWS 0: the area
// samples only) and eval/reference_rows.frag (REFERENCE_ROWS 1: the rows, and the area samples where
// the shader still gives a planned pixel those). How both estimators work:
//
// Ground truth for the benchmark: the box-filtered integral of the texture (level 0, bilinear
// reconstruction) over the pixel's pre-image. Every point gets its exact texture coordinate: with
// perspective interpolation q = coord * w' and r = w' (w' = gl_FragCoord.w = 1/w) are linear in
// screen space on a planar triangle, so coord(x + dx, y + dy) = (q + dq) / (r + dr) exactly from
// their screen derivatives; affine coordinates are linear themselves. Level 0 only (lavapipe
// takes texelFetch's level once per 2x2 quad). Parameters: ReferencePush
// (shaders/include/reference_types.h).
//
// Rows (2D textures, pixels minified along u): the pixel's pre-image is a convex quadrilateral in texels
// (a homography maps the pixel square's edges to straight lines). The integral over the pixel is
// the integral over that quadrilateral of f(u, v) rho(u, v), rho being the screen area per texel
// area (constant without perspective). Along a texture row v the bilinear reconstruction is a
// blend of two texel rows, each linear between texel centres, so its integral over the row's
// segment of the quadrilateral is exact: from the texels for short segments, from the row-prefix
// table (shaders/include/row_prefix_types.h, repeat along x) for long ones. Only v is sampled:
// N strata over the quadrilateral's v extent, each split into four sub-strata of which pass p
// takes one (a per-stratum random rotation), jittered. Under perspective rho varies along the
// row: the segment is cut into pieces, rho is taken at each piece's middle for its exact
// integral, and the residual f (rho - rho_mid) of each piece is estimated from one uniform sample
// in it, so the estimate stays unbiased (rows along which rho varies by less than
// REFERENCE_ROWS_MIN_VARIATION, e.g. a ground plane seen without yaw, skip it: it is then below
// the fp32 result's resolution). A control variate takes out what the geometry alone adds to the
// noise: the estimator runs on f - c, c the mean of f along the middle row (fixed per pixel), and
// adds c times the exact integral of rho over the pre-image (1, the pixel's area), so a constant
// texture comes out exact and the residual samples see only f - c. N = rows per stratum (8) x
// the strata the area rule gives the v extent, at most as many as cost what the pixel's area samples
// would (rowBudget: what a row costs against an area sample, measured, by the pre-image's texel
// area), so the rows never cost more. A second control variate, where the pre-image holds an
// axis-aligned rectangle between texel centres (innerRect): its integral is exact from the table's
// column sums and the rows estimate only the rest; a pixel whose rectangle holds most of its
// pre-image takes fewer rows (REFERENCE_RECT_MIN_SHARE, REFERENCE_RECT_ROWS_DIVISOR). A pixel takes the rows
// where they are at least REFERENCE_ROWS_MIN_TEXELS long (minified along them); magnified pixels,
// and pixels with a 1D/3D texture, close to the horizon (1/w varying more than
// REFERENCE_ROWS_MAX_DEPTH_RATIO over the pixel), with long rows but no table (no table, or a
// wrap other than repeat along x) take the area samples instead, and so do the pixels where a
// variance model says the area samples converge faster (rowsConvergeFaster: long thin pre-images
// along v near the horizon); the choice follows the geometry alone, so the mix stays unbiased.
//
// Area samples: the pixel is split into nx x ny strata, nx following the length of the
// pre-image's x edge in texels times the density (ny likewise), within [min, max] per axis; each
// stratum into 2x2 sub-strata, of which pass p takes one (a per-stratum random rotation),
// jittered. Samples beyond the horizon (r + dr <= 0) are no part of the plane and are left out.
//
// A draw does the strata (rows k, or stratum rows j) = band (mod bands). Output: rgb = the mean
// of the draw's samples (shaded), a = their count; src/eval/reference.cpp sums the draws.
#ifndef TEXFILTER_REFERENCE_PIXEL_GLSL
#define TEXFILTER_REFERENCE_PIXEL_GLSL

#include "reference_types.h"
#include "row_prefix_types.h"
#define SCENE_PUSH_TYPE ReferencePush
#include "texel_access.glsl"
#include "integer_hash.h"

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer ReferenceDirectory {
  ReferenceObject objects[];
};
layout(buffer_reference, std430, buffer_reference_align = 32) readonly buffer RowPrefix { dvec4 g[]; };
layout(buffer_reference, std430, buffer_reference_align = 32) readonly buffer ColumnPrefix { dvec4 s[]; };
// An object's row-prefix table, its column sums and the size of the texture they were built from
// (their layout needs it).
struct RowTable {
  RowPrefix entries;
  ColumnPrefix columns;
  int width;
  int height;
};
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer ReferenceRowMask { uint words[]; };

float unitFloat(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

// Whole wrap periods off (repeat: 1, mirrored repeat: 2), clamps to a texel-safe range: the same
// texels, and a fraction that keeps its bits far from the origin (near the horizon).
float nearOrigin(float c, uint mode) {
  if (mode == WRAP_REPEAT) return c - floor(c);
  if (mode == WRAP_MIRRORED_REPEAT) return c - 2.0 * floor(0.5 * c);
  return clamp(c, -1.0, 2.0);
}

vec3 nearOrigin(vec3 c) {
  return vec3(nearOrigin(c.x, WRAP_X), nearOrigin(c.y, WRAP_Y), nearOrigin(c.z, WRAP_Z));
}

// ---- Area samples ----

void areaSamples(vec3 q, float r, vec3 dqx, vec3 dqy, float drx, float dry, int nx, int ny, uint pass_index,
                 int band, int bands, uint pixel_seed, out vec4 mean, out float count) {
  vec4 sum = vec4(0.0);
  count = 0.0;
  for (int j = band; j < ny; j += bands) {
    vec4 row = vec4(0.0);  // two-level sums keep fp32 rounding small for large counts
    float row_count = 0.0;
    for (int i = 0; i < nx; ++i) {
      uint stratum = lowbias32(pixel_seed ^ uint(j * 4096 + i));
      uint sub = (pass_index + stratum) & 3u;
      uint jitter = lowbias32(stratum ^ lowbias32(pass_index + 1u));
      vec2 offset = vec2((float(i) + 0.5 * (float(sub & 1u) + unitFloat(jitter))) / float(nx),
                         (float(j) + 0.5 * (float(sub >> 1) + unitFloat(lowbias32(jitter)))) / float(ny)) - 0.5;
      float rs = r + drx * offset.x + dry * offset.y;
      if (!(rs > 0.0)) continue;
      vec3 c = (q + dqx * offset.x + dqy * offset.y) / rs;
      if (any(isnan(c)) || any(isinf(c))) continue;
      row += linearTexel(nearOrigin(c), 0);
      row_count += 1.0;
    }
    sum += row;
    count += row_count;
  }
  mean = count > 0.0 ? sum / count : vec4(0.0);
}

#if REFERENCE_ROWS
// ---- Rows ----

// The pixel's mapping in texels: T(o) = (Q + DX o.x + DY o.y) / (R + GX o.x + GY o.y), o in
// [-0.5, 0.5]^2 the offset from the pixel centre.
struct PixelMap {
  dvec2 Q, DX, DY;
  double R, GX, GY;
  bool perspective;
  double rho;  // without perspective: the constant screen area per texel area
  dvec2 h;     // rho(t) = rho_scale / |1 - h.t|^3 (see rhoAt)
  double rho_scale;
};

// Screen area per texel area at texel point t, 1 / det(dT/do). With D = [DX DY], g = (GX, GY)
// and h = D^-T g: dT/do = (D - t g^T) / rs, det(D - t g^T) = det(D) (1 - h.t) (the matrix
// determinant lemma), and 1 / rs = (1 - h.t) / (R - h.Q) is affine in t; so
// rho = (R - h.Q)^2 / (|det D| |1 - h.t|^3).
void prepareRho(inout PixelMap m, double det) {
  m.h = dvec2(m.GX * m.DY.y - m.GY * m.DX.y, m.GY * m.DX.x - m.GX * m.DY.x) / det;  // D^-T g
  double kappa = m.R - dot(m.h, m.Q);
  m.rho_scale = kappa * kappa / abs(det);
}

double rhoAt(PixelMap m, dvec2 t) {
  if (!m.perspective) return m.rho;
  double l = abs(1.0 - dot(m.h, t));
  return m.rho_scale / (l * l * l);
}

// The wrapped texel row of index j; false where it is the border.
bool wrapRow(inout int j) { return wrapTexel(j, levelSize(0).y, WRAP_Y); }

dvec3 texelOfRow(int n, int j) { return dvec3(fetchTexel(ivec3(n, j, 0), 0).rgb); }

// The integral over x in [x0, x1] (texels, x0 <= x1) of texel row j (wrapped, inside) from its
// texels: linear between the centres n + 0.5.
dvec3 localRowIntegral(int j, double x0, double x1) {
  int n0 = int(floor(x0 - 0.5)), n1 = int(floor(x1 - 0.5));
  dvec3 sum = dvec3(0.0), prev = texelOfRow(n0, j);
  for (int n = n0; n <= n1; ++n) {
    dvec3 next = texelOfRow(n + 1, j);
    double c = double(n) + 0.5, lo = max(x0, c), hi = min(x1, c + 1.0);
    if (hi > lo) sum += prev * (hi - lo) + (next - prev) * (0.5 * ((hi - c) * (hi - c) - (lo - c) * (lo - c)));
    prev = next;
  }
  return sum;
}

// Row j's entry n (0..W) of the table: G[n].
dvec3 tableEntry(RowTable table, int j, int n) {
  return table.entries.g[rowPrefixEntry(uint(table.height), uint(j), uint(n))].xyz;
}

// F(x) = the integral over [0.5, x] of texel row j (wrapped, inside), repeat along x, from the table:
// periods G[W] + G[n] + the part of texel interval n up to x. This returns the part within the
// period, G[n] + ..., and the whole periods before it.
dvec3 rowPrefixInPeriod(RowTable table, int j, double x, out double periods) {
  int width = table.width;
  double xp = x - 0.5, fl = floor(xp);
  periods = xp >= 0.0 && xp < double(width) ? 0.0 : floor(fl / double(width));
  int n = clamp(int(fl - periods * double(width)), 0, width - 1);
  double a = xp - fl;
  dvec3 tn = dvec3(texelFetch(texture_2d, ivec2(n, j), 0).rgb);
  dvec3 tn1 = dvec3(texelFetch(texture_2d, ivec2(n + 1 == width ? 0 : n + 1, j), 0).rgb);
  return tableEntry(table, j, n) + tn * a + (tn1 - tn) * (0.5 * a * a);
}

dvec3 rowIntegral(RowTable table, int j, double x0, double x1) {
  if (!wrapRow(j)) return dvec3(scene.border_color.rgb) * (x1 - x0);
  if (floor(x1 - 0.5) - floor(x0 - 0.5) <= double(REFERENCE_LOCAL_TEXELS))
    return localRowIntegral(j, x0, x1);
  double p0, p1;
  dvec3 d = rowPrefixInPeriod(table, j, x1, p1) - rowPrefixInPeriod(table, j, x0, p0);
  // The whole periods between the ends, G[W] each: read only where the ends lie in different ones
  // (the period shift puts most rows within one), and added to the difference, not to each end.
  if (p1 != p0) d += (p1 - p0) * tableEntry(table, j, table.width);
  return d;
}

// The exact integral over [x0, x1] of the bilinear reconstruction along texture row v (texels).
dvec3 bilinearRowIntegral(RowTable table, double v, double x0, double x1) {
  double y = v - 0.5, j = floor(y), b = y - j;
  return (1.0 - b) * rowIntegral(table, int(j), x0, x1) +
         b * rowIntegral(table, int(j) + 1, x0, x1);
}

// The bilinear reconstruction at texel point (x, v).
dvec3 bilinearAt(double x, double v) {
  double xc = x - 0.5, y = v - 0.5, i = floor(xc), j = floor(y), a = xc - i, b = y - j;
  int j0 = int(j), j1 = int(j) + 1;
  dvec3 r0 = wrapRow(j0) ? mix(texelOfRow(int(i), j0), texelOfRow(int(i) + 1, j0), a) : dvec3(scene.border_color.rgb);
  dvec3 r1 = wrapRow(j1) ? mix(texelOfRow(int(i), j1), texelOfRow(int(i) + 1, j1), a) : dvec3(scene.border_color.rgb);
  return mix(r0, r1, b);
}

// Whole periods off a texel coordinate shared by the pixel's corners (exact in fp64); for the
// clamps, a shift within the constant region beyond the texture's edge.
double periodShift(double lo, double hi, int size, uint mode) {
  if (mode == WRAP_REPEAT) return floor(lo / double(size)) * double(size);
  if (mode == WRAP_MIRRORED_REPEAT) return floor(lo / double(2 * size)) * double(2 * size);
  if (lo > double(size) + 2.0) return lo - (double(size) + 2.0);
  if (hi < -2.0) return hi + 2.0;
  return 0.0;
}

// The quadrilateral's edges: corner p[e] and dx/dv towards p[e + 1] (none for a level edge).
struct Edges {
  dvec2 p[4];
  double slope[4];
};

// The segment [x0, x1] of row v across the quadrilateral (corners in order around it).
bool rowSegment(Edges q, double v, out double x0, out double x1) {
  x0 = 1e300;
  x1 = -1e300;
  for (int e = 0; e < 4; ++e) {
    double ay = q.p[e].y, by = q.p[(e + 1) & 3].y;
    if (ay == by || (v - ay) * (v - by) > 0.0) continue;
    double x = q.p[e].x + (v - ay) * q.slope[e];
    x0 = min(x0, x);
    x1 = max(x1, x);
  }
  return x1 > x0;
}

// ---- The inner rectangle: a control variate whose integral is exact ----
//
// Between the corners' middle v levels the pre-image holds an axis-aligned rectangle between texel
// centres, texel rows j0..j1 (v from j0 + 0.5 to j1 + 0.5) by x from n0 + 0.5 to n1 + 0.5. The
// integral of f over it is exact from the column sums (S, row_prefix_types.h): per texel row the
// table gives G_j[n1] - G_j[n0], and along v the reconstruction is linear between texel rows, so the
// rectangle weighs rows j0 and j1 by one half and those between by one (the trapezoid rule, exact
// here). The rows then estimate only what differs from rho_r (f - c) on the rectangle (rho_r: rho at
// its centre): the slivers of each row beyond it, the zones above and below it, and (under
// perspective) f (rho - rho_r) inside it. Any rectangle keeps the estimate unbiased; one inside the
// pre-image takes out most of its variance when the pre-image is nearly axis-aligned.
struct InnerRect {
  int j0, j1, n0, n1;
  double rho;      // rho_r
  dvec3 integral;  // the exact integral of f over it (texels^2)
};

// An index i >= 0 of a table repeating every `size` entries: the whole periods before it, and the
// entry within the period (i = periods * size + within).
int wholePeriods(int i, int size, out int within) {
  int periods = i / size;
  within = i - periods * size;
  return periods;
}

dvec3 columnEntry(RowTable table, int k, int n) {
  return table.columns.s[columnPrefixEntry(uint(table.height), uint(k), uint(n))].xyz;
}

// G_j[n] for any n >= 0: whole periods G_j[W] each (row j wrapped, inside).
dvec3 tableAt(RowTable table, int j, int n) {
  int r, periods = wholePeriods(n, table.width, r);
  dvec3 g = tableEntry(table, j, r);
  if (periods > 0) g += double(periods) * tableEntry(table, j, table.width);
  return g;
}

// S_k[n] for k in [0, H], any n >= 0.
dvec3 columnInPeriod(RowTable table, int k, int n) {
  int r, periods = wholePeriods(n, table.width, r);
  dvec3 s = columnEntry(table, k, r);
  if (periods > 0) s += double(periods) * columnEntry(table, k, table.width);
  return s;
}

// The sum of G_j[n] over rows j < k (k >= 0; rows repeat along y, S_H[n] a period).
dvec3 columnAt(RowTable table, int k, int n) {
  int r, periods = wholePeriods(k, table.height, r);
  dvec3 s = columnInPeriod(table, r, n);
  if (periods > 0) s += double(periods) * columnInPeriod(table, table.height, n);
  return s;
}

// The exact integral over the rectangle's x range of texel row j.
dvec3 rectRow(RowTable table, InnerRect rect, int j) {
  if (!wrapRow(j)) return dvec3(scene.border_color.rgb) * double(rect.n1 - rect.n0);
  return tableAt(table, j, rect.n1) - tableAt(table, j, rect.n0);
}

// The control variate along row v: rho_r times the integral of f - c over the rectangle's x range
// (zero outside its v range).
dvec3 rectAlongRow(RowTable table, InnerRect rect, dvec3 c, double v) {
  if (v < double(rect.j0) + 0.5 || v > double(rect.j1) + 0.5) return dvec3(0.0);
  double y = v - 0.5, j = floor(y), b = y - j;
  dvec3 f = (1.0 - b) * rectRow(table, rect, int(j));
  if (b > 0.0) f += b * rectRow(table, rect, int(j) + 1);
  return rect.rho * (f - c * double(rect.n1 - rect.n0));
}

// The quadrilateral's area (texels^2; the shoelace formula).
double quadArea(Edges q) {
  double twice = 0.0;
  for (int e = 0; e < 4; ++e) twice += q.p[e].x * q.p[(e + 1) & 3].y - q.p[(e + 1) & 3].x * q.p[e].y;
  return 0.5 * abs(twice);
}

// The rectangle between the corners' middle v levels v1 <= v2 (rows wrapped by WRAP_Y: within the
// texture unless it repeats), its x range within the row segments at its top and bottom (the
// pre-image is convex: so within every row's between).
bool innerRect(RowTable table, PixelMap m, Edges q, double v1, double v2, out InnerRect rect) {
  rect.j0 = int(ceil(v1 - 0.5));
  rect.j1 = int(floor(v2 - 0.5));
  if (rect.j1 <= rect.j0 || rect.j0 < 0 || (WRAP_Y != WRAP_REPEAT && rect.j1 >= table.height)) return false;
  double a0, a1, b0, b1;
  if (!rowSegment(q, double(rect.j0) + 0.5, a0, a1) || !rowSegment(q, double(rect.j1) + 0.5, b0, b1)) return false;
  rect.n0 = int(ceil(max(a0, b0) - 0.5));
  rect.n1 = int(floor(min(a1, b1) - 0.5));
  if (rect.n1 <= rect.n0 || rect.n0 < 0) return false;
  rect.rho = rhoAt(m, dvec2(0.5 * double(rect.n0 + rect.n1) + 0.5, 0.5 * double(rect.j0 + rect.j1) + 0.5));
  // Rows j0..j1 in full, less half of rows j0 and j1: the column sums' differences at n1 and n0.
  dvec3 rows = (columnAt(table, rect.j1 + 1, rect.n1) - columnAt(table, rect.j0, rect.n1)) -
               (columnAt(table, rect.j1 + 1, rect.n0) - columnAt(table, rect.j0, rect.n0));
  rect.integral = rows - 0.5 * (rectRow(table, rect, rect.j0) + rectRow(table, rect, rect.j1));
  return true;
}

// The integral of (f - c) rho along row v, rho taken at the segment's middle (for rowZones only).
double rowDeviation(RowTable table, PixelMap m, Edges q, dvec3 c, double v) {
  double x0, x1;
  if (!rowSegment(q, v, x0, x1)) return 0.0;
  dvec3 d = (bilinearRowIntegral(table, v, x0, x1) - c * (x1 - x0)) * rhoAt(m, dvec2(0.5 * (x0 + x1), v));
  return d.x + d.y + d.z;
}

// The quadrilateral's v extent split at its corners' v levels into (up to) three zones, each
// stratified on its own (its rows keep the weight height / rows, so the estimate stays unbiased).
// Between the two lowest corners (and the two highest) a row's end slides along an edge; when that
// edge is nearly level the row's value changes fast there, over few of the rows' strata. With an
// inner rectangle (innerRect; found here, returned in `rect`) the middle zone is its v range and its
// rows see only the residual. How many rows each zone gets comes from the texture,
// deterministically: the rows' value at the zones' boundaries (v1, v2; zero at the tips; in the
// middle zone, with a rectangle, the residual's) gives each zone's trend D_z, and the middle row
// (zero by the control variate without a rectangle) against the line through them gives the noise
// A beyond a trend. The modelled variance sum_z h_z^2 D_z^2 / (12 n_z^3) + A h_z^3 / (6 n_z^2)
// picks, among row shares in proportion to h_z^p (p from 1, uniform, down to 0.5), the one it
// rates lowest.
bool rowZones(RowTable table, PixelMap m, Edges q, dvec3 c, double v_lo, double v_extent, inout int rows,
              out double lo[3], out double height[3], out int zone_rows[3], out InnerRect rect) {
  for (int z = 0; z < 3; ++z) {
    lo[z] = v_lo;
    height[z] = z == 0 ? v_extent : 0.0;
    zone_rows[z] = z == 0 ? rows : 0;
  }
  if (rows < 12) return false;  // too few to share: one zone
  double v[4] = {q.p[0].y, q.p[1].y, q.p[2].y, q.p[3].y};
  for (int a = 1; a < 4; ++a)  // sort the corners' v levels
    for (int b = a; b > 0 && v[b - 1] > v[b]; --b) {
      double t = v[b];
      v[b] = v[b - 1];
      v[b - 1] = t;
    }
  bool has_rect = (draw.flags & REFERENCE_FLAG_NO_RECTANGLE) == 0u && innerRect(table, m, q, v[1], v[2], rect);
  if (has_rect) {
    // A rectangle that holds most of the pre-image takes out most of the variance: fewer rows
    // (still 12 or more) for the rest.
    if (double(rect.n1 - rect.n0) * double(rect.j1 - rect.j0) >= REFERENCE_RECT_MIN_SHARE * quadArea(q))
      rows = max(12, rows / REFERENCE_RECT_ROWS_DIVISOR);
    v[1] = double(rect.j0) + 0.5;
    v[2] = double(rect.j1) + 0.5;
  }
  double h[3];
  for (int z = 0; z < 3; ++z) {
    h[z] = max(v[z + 1] - v[z], 0.0);
    if (!(h[z] > 1e-6 * v_extent)) h[z] = 0.0;
  }
  double v_mid = has_rect ? 0.5 * (v[1] + v[2]) : v_lo + 0.5 * v_extent;
  if (!has_rect && (!(h[1] > 0.0) || v_mid <= v[1] || v_mid >= v[2])) return false;  // the middle row outside the middle zone
  double r1 = rowDeviation(table, m, q, c, v[1]), r2 = rowDeviation(table, m, q, c, v[2]);
  double trend[3] = {abs(r1), abs(r2 - r1), abs(r2)};
  double noise = r1 + (r2 - r1) * (v_mid - v[1]) / h[1];  // the middle row's deviation is 0
  if (has_rect) {
    dvec3 a = rectAlongRow(table, rect, c, v[1]), b = rectAlongRow(table, rect, c, v[2]);
    double s1 = r1 - (a.x + a.y + a.z), s2 = r2 - (b.x + b.y + b.z);
    dvec3 mid = rectAlongRow(table, rect, c, v_mid);
    double s_mid = rowDeviation(table, m, q, c, v_mid) - (mid.x + mid.y + mid.z);
    trend[1] = abs(s2 - s1);
    noise = s_mid - 0.5 * (s1 + s2);
  }
  double A = 4.0 * noise * noise / h[1];  // a random walk's bridge: variance A h / 4 at the middle
  const float powers[5] = float[5](1.0, 0.85, 0.75, 0.625, 0.5);
  double best = 1e300;
  int best_rows[3];
  for (int i = 0; i < 5; ++i) {
    float share[3], shares = 0.0;
    for (int z = 0; z < 3; ++z) {
      share[z] = h[z] > 0.0 ? pow(float(h[z] / v_extent), powers[i]) : 0.0;
      shares += share[z];
    }
    int n[3], given = 0, largest = 0;
    for (int z = 0; z < 3; ++z) {
      n[z] = h[z] > 0.0 ? max(1, int(floor(float(rows) * share[z] / shares))) : 0;
      given += n[z];
      if (n[z] > n[largest]) largest = z;
    }
    // What the rounding left (or the one-row minimums took, 2 at most) goes to the zone with the
    // most rows, which had floor(rows / 3) >= 4 or more: it keeps 2 or more.
    n[largest] += rows - given;
    double modelled = 0.0;
    for (int z = 0; z < 3; ++z)
      if (n[z] > 0) {
        double nz = double(n[z]);
        modelled += h[z] * h[z] * trend[z] * trend[z] / (12.0 * nz * nz * nz) + A * h[z] * h[z] * h[z] / (6.0 * nz * nz);
      }
    if (modelled < best) {
      best = modelled;
      for (int z = 0; z < 3; ++z) best_rows[z] = n[z];
    }
  }
  for (int z = 0; z < 3; ++z) {
    lo[z] = v[z];
    height[z] = h[z];
    zone_rows[z] = best_rows[z];
  }
  return has_rect;
}

// The rows estimate of this draw's share of the pixel; false when the pixel takes area samples.
bool rowSamples(vec3 q, float r, vec3 dqx, vec3 dqy, float drx, float dry, int lo, int hi, float density,
                int per_stratum, vec4 jacobian, float texel_area, int nx, int ny, uint pass_index, int band, int bands, uint pixel_seed,
                out vec4 mean, out float count) {
  mean = vec4(0.0);
  count = 0.0;
  if (TEXTURE_DIM != 2) return false;
  ReferenceDirectory directory = ReferenceDirectory(uvec2(draw.directory_lo, draw.directory_hi));
  uvec4 object = directory.objects[draw.object_index].table;
  ivec2 size = levelSize(0).xy;
  bool has_table = (object.x | object.y) != 0u && WRAP_X == WRAP_REPEAT && int(object.z) == size.x &&
                   int(object.w) == size.y;
  // Rows of REFERENCE_ROWS_MIN_TEXELS or more need the table (the host builds it only for the objects
  // whose pixels its plan gives the rows): without one every pixel takes the area samples.
  if (!has_table) return false;
  RowTable table = RowTable(RowPrefix(object.xy), ColumnPrefix(directory.objects[draw.object_index].columns.xy),
                            size.x, size.y);

  PixelMap m;
  dvec2 s = dvec2(size);
  m.Q = dvec2(q.xy) * s;
  m.DX = dvec2(dqx.xy) * s;
  m.DY = dvec2(dqy.xy) * s;
  m.R = double(r);
  m.GX = double(drx);
  m.GY = double(dry);
  m.perspective = m.GX != 0.0 || m.GY != 0.0;
  double det = m.DX.x * m.DY.y - m.DX.y * m.DY.x;
  m.rho = abs(m.R * m.R / det);  // affine: R = 1

  // Corners in order around the square, their depths and texel points.
  const dvec2 offsets[4] = {dvec2(-0.5, -0.5), dvec2(0.5, -0.5), dvec2(0.5, 0.5), dvec2(-0.5, 0.5)};
  dvec2 p[4];
  double r_lo = 1e300, r_hi = -1e300;
  for (int k = 0; k < 4; ++k) {
    double rs = m.R + m.GX * offsets[k].x + m.GY * offsets[k].y;
    r_lo = min(r_lo, rs);
    r_hi = max(r_hi, rs);
    p[k] = (m.Q + m.DX * offsets[k].x + m.DY * offsets[k].y) / rs;
  }
  if (!(r_lo > 0.0) || !(r_hi <= r_lo * REFERENCE_ROWS_MAX_DEPTH_RATIO) || !(abs(det) > 0.0)) return false;
  dvec2 c_lo = min(min(p[0], p[1]), min(p[2], p[3])), c_hi = max(max(p[0], p[1]), max(p[2], p[3]));
  double v_extent = c_hi.y - c_lo.y;
  if (!(v_extent > 0.0) || isinf(v_extent) || isinf(c_hi.x - c_lo.x) || isnan(m.rho) || isinf(m.rho)) return false;

  // Rows: per_stratum per stratum of the v extent (the area samples' rule), but no more than cost
  // what the area samples would; only where the rows are long (magnified pixels take area samples).
  bool always = (draw.flags & REFERENCE_FLAG_ROWS_ALWAYS) != 0u;
  int rows = per_stratum * strataAlong(float(v_extent), lo, hi, density);
  if (!always) rows = min(rows, rowBudget(nx, ny, texel_area));
  if (c_hi.x - c_lo.x < REFERENCE_ROWS_MIN_TEXELS || rows < lo) return false;
  if (!always && !rowsConvergeFaster(jacobian, nx, ny, rows, c_hi.x - c_lo.x, v_extent, r_hi / r_lo))
    return false;
  // The choice is made (from the corners alone, before the set-up below); a draw whose band holds
  // none of this pixel's rows adds nothing (rowZones may take fewer still, below).
  if (band >= rows) return true;

  // Whole periods off (the same for every corner: the mapping moves with them).
  dvec2 shift = dvec2(periodShift(c_lo.x, c_hi.x, size.x, WRAP_X), periodShift(c_lo.y, c_hi.y, size.y, WRAP_Y));
  Edges edges;
  for (int k = 0; k < 4; ++k) edges.p[k] = p[k] - shift;
  for (int e = 0; e < 4; ++e) {
    dvec2 a = edges.p[e], b = edges.p[(e + 1) & 3];
    edges.slope[e] = a.y == b.y ? 0.0 : (b.x - a.x) / (b.y - a.y);
  }
  m.Q -= shift * m.R;
  m.DX -= shift * m.GX;
  m.DY -= shift * m.GY;
  if (m.perspective) prepareRho(m, m.DX.x * m.DY.y - m.DX.y * m.DY.x);
  double v_lo = c_lo.y - shift.y;

  // The control variate: c, the mean of f along the pre-image's middle row (the same for every pass, so
  // no part of the randomness), times the same estimator run on f = 1, whose integral is exactly 1.
  double v_mid = v_lo + 0.5 * v_extent, m0, m1;
  dvec3 c = dvec3(0.0);
  if (rowSegment(edges, v_mid, m0, m1)) c = bilinearRowIntegral(table, v_mid, m0, m1) / (m1 - m0);

  // The zones between the corners' v levels, each with its share of the rows (rowZones).
  double zone_lo[3], zone_height[3];
  int zone_rows[3];
  InnerRect rect;
  bool has_rect = rowZones(table, m, edges, c, v_lo, v_extent, rows, zone_lo, zone_height, zone_rows, rect);
  if (band >= rows) return true;

  dvec3 sum = dvec3(0.0);
  for (int k = band; k < rows; k += bands) {
    uint stratum = lowbias32(pixel_seed ^ lowbias32(uint(k) ^ 0x632be5abu));
    uint sub = (pass_index + stratum) & 3u;
    uint jitter = lowbias32(stratum ^ lowbias32(pass_index + 1u));
    int z = 0, j = k;
    while (z < 2 && j >= zone_rows[z]) j -= zone_rows[z++];
    // The row's weight: its zone's height over the zone's rows, times all rows (count divides).
    double weight = zone_height[z] * double(rows) / double(zone_rows[z]);
    double v = zone_lo[z] + (double(j) + 0.25 * (double(sub) + double(unitFloat(jitter)))) /
                                double(zone_rows[z]) * zone_height[z];
    double x0, x1;
    count += 1.0;
    // The integral of (f - c) rho along the row, less the rectangle's control variate.
    dvec3 row = has_rect ? -rectAlongRow(table, rect, c, v) : dvec3(0.0);
    if (!rowSegment(edges, v, x0, x1)) {
      sum += weight * row;
      continue;
    }
    int pieces = 1;
    bool residual = false;
    if (m.perspective) {
      double r0 = rhoAt(m, dvec2(x0, v)), r1 = rhoAt(m, dvec2(x1, v));
      double variation = abs(r1 - r0) / max(r0, r1);
      pieces = clamp(int(ceil(variation * REFERENCE_ROWS_PIECES_PER_VARIATION)), 1, REFERENCE_ROWS_MAX_PIECES);
      // Below this the residual is under 1e-7 of the row's value, finer than the fp32 result.
      residual = variation > REFERENCE_ROWS_MIN_VARIATION;
    }
    uint piece_seed = lowbias32(jitter ^ 0x85ebca6bu);
    for (int i = 0; i < pieces; ++i) {
      double a = mix(x0, x1, double(i) / double(pieces)), b = mix(x0, x1, double(i + 1) / double(pieces));
      double rho_mid = rhoAt(m, dvec2(0.5 * (a + b), v));
      row += rho_mid * (bilinearRowIntegral(table, v, a, b) - c * (b - a));
      if (residual) {
        piece_seed = lowbias32(piece_seed + uint(i));
        double x = mix(a, b, double(unitFloat(piece_seed)));
        row += (b - a) * (rhoAt(m, dvec2(x, v)) - rho_mid) * (bilinearAt(x, v) - c);
      }
    }
    sum += weight * row;
  }
  sum += count * c;  // the estimate of f - c, plus c times the exact integral of rho (1)
  // The rectangle's exact integral of rho_r (f - c), taken out of the rows above.
  if (has_rect)
    sum += count * rect.rho * (rect.integral - c * (double(rect.n1 - rect.n0) * double(rect.j1 - rect.j0)));
  mean = count > 0.0 ? vec4(vec3(sum / count), 1.0) : vec4(0.0);
  return true;
}
#endif  // REFERENCE_ROWS

void main() {
  uint pass_index = draw.pass_index;
  int band = int(draw.band);
  int bands = max(int(draw.bands), 1);
  int per_stratum = max(int(draw.rows_per_stratum), 1);
  int lo = int(draw.min_axis);
  int hi = int(draw.max_axis);
  float density = draw.density;

  // Screen-linear numerator and denominator, and their (exact) screen derivatives.
  vec3 q;
  float r;
  if (AFFINE) {
    q = textureCoord();
    r = 1.0;
  } else {
    r = gl_FragCoord.w;
    q = v_coord * r;
  }
  vec3 dqx = dFdxFine(q), dqy = dFdyFine(q);
  float drx = AFFINE ? 0.0 : dFdxFine(r), dry = AFFINE ? 0.0 : dFdyFine(r);
  if (TEXTURE_DIM < 3) { q.z = 0.0; dqx.z = 0.0; dqy.z = 0.0; }
  if (TEXTURE_DIM < 2) { q.y = 0.0; dqx.y = 0.0; dqy.y = 0.0; }

  uvec2 pixel = uvec2(gl_FragCoord.xy);
  uint pixel_seed = lowbias32(pixel.x ^ lowbias32(pixel.y ^ 0x9e3779b9u));
  // The area samples' strata: the pre-image's edges at the pixel centre, in texels of level 0.
  vec3 size = vec3(levelSize(0));
  vec3 jx = (dqx * r - q * drx) / (r * r) * size;
  vec3 jy = (dqy * r - q * dry) / (r * r) * size;
  int nx = strataAlong(length(jx), lo, hi, density);
  int ny = strataAlong(length(jy), lo, hi, density);
  vec4 mean;
  float count;
  // The host's plan first (ReferenceRowMask). With a plan a draw has two pipelines
  // (src/eval/reference.cpp): eval/reference.frag, without the rows, takes the pixels the plan gives
  // the area samples, eval/reference_rows.frag the planned pixels, within boxes around them; each
  // discards the other's, so the area samples' pixels never run the rows' fp64 set-up and choice
  // (which lavapipe would run, masked, for every pixel of a shader that holds them).
  bool planned_rows = false;
  if ((draw.row_mask_lo | draw.row_mask_hi) != 0u) {
    uint index = pixel.y * draw.row_mask_width + pixel.x;
    uint word = ReferenceRowMask(uvec2(draw.row_mask_lo, draw.row_mask_hi)).words[rowMaskWord(index)];
    planned_rows = (word & rowMaskBit(index)) != 0u;
  }
#if REFERENCE_ROWS
  if (!planned_rows) discard;
  if (!rowSamples(q, r, dqx, dqy, drx, dry, lo, hi, density, per_stratum, vec4(jx.xy, jy.xy),
                  abs(jx.x * jy.y - jx.y * jy.x), nx, ny, pass_index, band, bands, pixel_seed, mean, count))
    areaSamples(q, r, dqx, dqy, drx, dry, nx, ny, pass_index, band, bands, pixel_seed, mean, count);
#else
  if (planned_rows) discard;
  areaSamples(q, r, dqx, dqy, drx, dry, nx, ny, pass_index, band, bands, pixel_seed, mean, count);
#endif
  out_color = vec4(shade(mean).rgb, count);
}

#endif  // TEXFILTER_REFERENCE_PIXEL_GLSL
