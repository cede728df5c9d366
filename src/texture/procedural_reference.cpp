// Procedural patterns on the CPU.
#include "texture/procedural_reference.h"

#include <cmath>

#include "integer_hash.h"
#include "texture/reaction_diffusion.h"

namespace tf {

namespace {

double latticeValue(glm::uvec3 i, uint32_t seed) {
  uint32_t h = gpu::lowbias32(i.x + gpu::lowbias32(i.y + gpu::lowbias32(i.z + gpu::lowbias32(seed))));
  return double(h >> 8) / 16777216.0;
}

double valueNoise(glm::dvec3 p, int dim, uint32_t cells, uint32_t octaves, uint32_t seed) {
  double sum = 0, amplitude = 1, total = 0;
  for (uint32_t o = 0; o < octaves; ++o) {
    uint32_t period = cells << o;
    glm::dvec3 q = p * double(period);
    if (dim < 2) q.y = 0;
    if (dim < 3) q.z = 0;
    glm::dvec3 cell = glm::floor(q);
    glm::dvec3 f = q - cell;
    f = f * f * (3.0 - 2.0 * f);
    glm::uvec3 i0 = glm::uvec3(cell) % period;
    glm::uvec3 i1 = (i0 + 1u) % period;
    uint32_t s = seed * 31u + o;
    auto c = [&](bool x, bool y, bool z) {
      return latticeValue({x ? i1.x : i0.x, y ? i1.y : i0.y, z ? i1.z : i0.z}, s);
    };
    auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    double x00 = lerp(c(0, 0, 0), c(1, 0, 0), f.x), x10 = lerp(c(0, 1, 0), c(1, 1, 0), f.x);
    double x01 = lerp(c(0, 0, 1), c(1, 0, 1), f.x), x11 = lerp(c(0, 1, 1), c(1, 1, 1), f.x);
    sum += amplitude * lerp(lerp(x00, x10, f.y), lerp(x01, x11, f.y), f.z);
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}

glm::dvec4 rampColor(const std::vector<RampStop>& stops, double x) {
  if (x <= stops.front().position) return stops.front().color;
  for (size_t i = 1; i < stops.size(); ++i) {
    double p0 = stops[i - 1].position, p1 = stops[i].position;
    if (x <= p1) {
      double t = p1 > p0 ? (x - p0) / (p1 - p0) : 1.0;
      return glm::mix(glm::dvec4(stops[i - 1].color), glm::dvec4(stops[i].color), t);
    }
  }
  return stops.back().color;
}

}  // namespace

std::vector<glm::dvec4> proceduralReference(const TextureDesc& desc) {
  const ProceduralDesc& p = desc.procedural;
  if (p.pattern == ProceduralPattern::ReactionDiffusion) return reactionDiffusionReference(desc);
  const glm::uvec3 size(desc.size[0], desc.size[1], desc.size[2]);
  const uint32_t cells = std::max(p.cells, 1);
  const glm::dvec4 a = p.color_a, b = p.color_b;
  std::vector<glm::dvec4> texels;
  texels.reserve(size_t(size.x) * size.y * size.z);
  for (uint32_t z = 0; z < size.z; ++z)
    for (uint32_t y = 0; y < size.y; ++y)
      for (uint32_t x = 0; x < size.x; ++x) {
        glm::uvec3 texel(x, y, z);
        glm::dvec3 pos = (glm::dvec3(texel) + 0.5) / glm::dvec3(size);
        glm::dvec4 color;
        switch (p.pattern) {
          case ProceduralPattern::Checkerboard: {
            glm::uvec3 cell = (texel * cells) / size;
            color = ((cell.x + cell.y + cell.z) & 1u) == 0 ? a : b;
            break;
          }
          case ProceduralPattern::GridLines: {
            glm::dvec2 f = glm::fract(glm::dvec2(pos) * double(cells));
            glm::dvec2 d = glm::min(f, 1.0 - f);
            color = std::min(d.x, d.y) < 0.5 * p.line_width ? a : b;
            break;
          }
          case ProceduralPattern::ZonePlate: {
            glm::dvec2 r = glm::dvec2(x, y) + 0.5 - 0.5 * glm::dvec2(size.x, size.y);
            double k = M_PI * p.frequency / size.x;
            color = glm::mix(b, a, 0.5 + 0.5 * std::cos(k * glm::dot(r, r)));
            break;
          }
          case ProceduralPattern::ValueNoise:
            color = glm::mix(b, a, valueNoise(pos, desc.dimension, cells, std::max(p.octaves, 1), p.seed));
            break;
          case ProceduralPattern::Ramp: color = rampColor(p.stops, pos.x); break;
          case ProceduralPattern::ReactionDiffusion:  // handled above
            break;
        }
        texels.push_back(color);
      }
  return texels;
}

}  // namespace tf
