// Experiment behind the converging-reference design (issue 14), not part of the build: on a
// 6-octave value noise like extreme_minification's (cells 16 texels, 2048^2, repeat) and a rotated,
// sheared ~1000-texel parallelogram pre-image (no perspective), the RMS error over 40 random
// placements of (a) today's estimator, 2D stratified jittered bilinear taps, and (b) exact
// integrals along texture rows from per-row prefix sums of the linear interpolation, Monte Carlo
// over v only (stratified, jittered). Truth: rows with 65536 strata (checked against 2D 512^2).
// Run: g++ -O2 -o /tmp/rows tools/experiments/reference_row_integrals.cpp && /tmp/rows
// Measured (2 loaded cores): 2D 64x64 1.42e-3, 2D 128x128 4.5e-4; rows 64 1.5e-3, rows 1024 3.7e-5,
// rows 4096 3.7e-6: rows converge as about N^-1.6 against 2D's N^-0.8.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>
const int W = 2048;
std::vector<float> tex(W* W);
std::vector<double> G(size_t(W) * (W + 1));  // per row: trapezoid prefix at texel centre n (index n)
double t(int x, int y) { x &= W - 1; y &= W - 1; return tex[size_t(y) * W + x]; }
double bil(double u, double v) {
  double x = u - 0.5, y = v - 0.5; int i = floor(x), j = floor(y); double a = x - i, b = y - j;
  return (1 - b) * ((1 - a) * t(i, j) + a * t(i + 1, j)) + b * ((1 - a) * t(i, j + 1) + a * t(i + 1, j + 1));
}
// integral over u in [0, x) of the row's linear interpolation through centres (row j), x in texel units >= 0.5..W+0.5 after wrap handled by caller: here no wrap needed (x within [1, W-1])
double rowPrefix(int j, double x) {
  double c = x - 0.5; int n = floor(c); double a = c - n;
  const double* g = &G[size_t(j & (W - 1)) * (W + 1)];
  double tn = t(n, j), tn1 = t(n + 1, j);
  return g[n] + tn * a + (tn1 - tn) * a * a / 2;
}
double rowIntegral(double v, double u0, double u1) {
  double y = v - 0.5; int j = floor(y); double b = y - j;
  return (1 - b) * (rowPrefix(j, u1) - rowPrefix(j, u0)) + b * (rowPrefix(j + 1, u1) - rowPrefix(j + 1, u0));
}
int main() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> U(0, 1);
  // value noise: octaves cells 16..0.5 texel, amplitude halves
  for (int o = 0; o < 6; ++o) {
    double cell = 16.0 / (1 << o), amp = 1.0 / (1 << o);
    int n = int(ceil(W / cell)) + 2; std::vector<double> lat(size_t(n) * n);
    for (auto& l : lat) l = U(rng);
    for (int y = 0; y < W; ++y) for (int x = 0; x < W; ++x) {
      double fx = x / cell, fy = y / cell; int i = floor(fx), j = floor(fy); double a = fx - i, b = fy - j;
      a = a * a * (3 - 2 * a); b = b * b * (3 - 2 * b);
      auto L = [&](int p, int q) { return lat[size_t(q % n) * n + p % n]; };
      tex[size_t(y) * W + x] += amp * ((1 - b) * ((1 - a) * L(i, j) + a * L(i + 1, j)) + b * ((1 - a) * L(i, j + 1) + a * L(i + 1, j + 1)));
    }
  }
  for (auto& v : tex) v /= 1.97;
  for (int j = 0; j < W; ++j) { double* g = &G[size_t(j) * (W + 1)]; g[0] = 0; for (int n = 0; n < W; ++n) g[n + 1] = g[n] + 0.5 * (t(n, j) + t(n + 1, j)); }
  // parallelogram: origin o, edges e1 (screen x), e2 (screen y)
  double ex[2] = {1000, 170}, ey[2] = {-140, 980};
  double area = fabs(ex[0] * ey[1] - ex[1] * ey[0]);
  auto est2d = [&](double ox, double oy, int n) {
    double s = 0; for (int j = 0; j < n; ++j) for (int i = 0; i < n; ++i) {
      double a = (i + U(rng)) / n, b = (j + U(rng)) / n; s += bil(ox + a * ex[0] + b * ey[0], oy + a * ex[1] + b * ey[1]); }
    return s / (double(n) * n); };
  // rows: v from the lowest to the highest corner; u range from the intersection with the 4 edges
  auto estRows = [&](double ox, double oy, int n) {
    double cy[4] = {oy, oy + ex[1], oy + ey[1], oy + ex[1] + ey[1]}, cx[4] = {ox, ox + ex[0], ox + ey[0], ox + ex[0] + ey[0]};
    double vmin = 1e30, vmax = -1e30; for (double c : cy) { vmin = std::min(vmin, c); vmax = std::max(vmax, c); }
    int edges[4][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}};
    double s = 0;
    for (int k = 0; k < n; ++k) {
      double v = vmin + (k + U(rng)) / n * (vmax - vmin);
      double lo = 1e30, hi = -1e30;
      for (auto& e : edges) { double y0 = cy[e[0]], y1 = cy[e[1]]; if ((v - y0) * (v - y1) > 0 || y0 == y1) continue;
        double u = cx[e[0]] + (v - y0) / (y1 - y0) * (cx[e[1]] - cx[e[0]]); lo = std::min(lo, u); hi = std::max(hi, u); }
      if (hi > lo) s += rowIntegral(v, lo, hi);
    }
    return s * (vmax - vmin) / n / area; };
  const int trials = 40;
  for (int mode = 0; mode < 5; ++mode) {
    double sq = 0;
    for (int tr = 0; tr < trials; ++tr) {
      double ox = 300 + U(rng) * 200, oy = 100 + U(rng) * 200;
      double truth = estRows(ox, oy, 65536);
      double e = mode == 0 ? est2d(ox, oy, 64) : mode == 1 ? est2d(ox, oy, 128) : estRows(ox, oy, mode == 2 ? 64 : mode == 3 ? 1024 : 4096);
      sq += (e - truth) * (e - truth);
    }
    const char* names[] = {"2D strat 64x64 (4096 bilinear taps)", "2D strat 128x128 (16384 taps)", "rows 64 (~512 reads)", "rows 1024 (~8k reads)", "rows 4096 (~32k reads)"};
    std::printf("%-40s rms error %.3g\n", names[mode], sqrt(sq / trials));
  }
  double check = 0; for (int tr = 0; tr < 3; ++tr) { double ox = 400, oy = 200; check = est2d(ox, oy, 512) - estRows(ox, oy, 65536); std::printf("2D 512^2 vs rows 65536: %.3g\n", check); }
}
