// Texel access and read-back for the CPU twins.
#include "filters/cpu_texture.h"

#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "core/color.h"
#include "texture/gpu_texture.h"
#include "texture/texel_format.h"
#include "vk/image_readback.h"

namespace tf {

bool wrapTexel(int& i, int size, WrapMode mode) {
  if (mode == WrapMode::ClampToEdge) {
    i = std::clamp(i, 0, size - 1);
    return true;
  }
  if (mode == WrapMode::ClampToBorder) return i >= 0 && i < size;
  int period = mode == WrapMode::MirroredRepeat ? 2 * size : size;
  int r = i % period;
  if (r < 0) r += period;
  if (r >= size) r = period - 1 - r;
  i = r;
  return true;
}

glm::dvec4 CpuTexture::fetch(glm::ivec3 t, int level) const {
  const glm::ivec3 size = sizes[level];
  bool inside = wrapTexel(t.x, size.x, wrap[0]);
  if (dimension >= 2)
    inside = wrapTexel(t.y, size.y, wrap[1]) && inside;
  else
    t.y = 0;
  if (dimension == 3)
    inside = wrapTexel(t.z, size.z, wrap[2]) && inside;
  else
    t.z = 0;
  if (!inside) return border;
  return levels[level][(size_t(t.z) * size.y + t.y) * size.x + t.x];
}

glm::dvec4 CpuTexture::nearest(glm::dvec3 coord, int level) const {
  return fetch(glm::ivec3(glm::floor(coord * glm::dvec3(sizes[level]))), level);
}

glm::dvec4 CpuTexture::linear(glm::dvec3 coord, int level) const {
  glm::dvec3 x = coord * glm::dvec3(sizes[level]) - 0.5;
  glm::dvec3 base = glm::floor(x);
  glm::dvec3 f = x - base;
  glm::ivec3 i(base);
  auto at = [&](int dx, int dy, int dz) { return fetch(i + glm::ivec3(dx, dy, dz), level); };
  if (dimension == 1) return glm::mix(at(0, 0, 0), at(1, 0, 0), f.x);
  glm::dvec4 c0 = glm::mix(glm::mix(at(0, 0, 0), at(1, 0, 0), f.x), glm::mix(at(0, 1, 0), at(1, 1, 0), f.x), f.y);
  if (dimension == 2) return c0;
  glm::dvec4 c1 = glm::mix(glm::mix(at(0, 0, 1), at(1, 0, 1), f.x), glm::mix(at(0, 1, 1), at(1, 1, 1), f.x), f.y);
  return glm::mix(c0, c1, f.z);
}

glm::dvec4 borderColorOf(BorderColor color) {
  switch (color) {
    case BorderColor::TransparentBlack: return {0, 0, 0, 0};
    case BorderColor::OpaqueBlack: return {0, 0, 0, 1};
    case BorderColor::OpaqueWhite: return {1, 1, 1, 1};
  }
  return {0, 0, 0, 1};
}

namespace {

glm::dvec4 decodeTexel(const uint8_t* p, TexelFormat format, ColorSpace space) {
  glm::dvec4 c;
  switch (format) {
    case TexelFormat::Rgba8:
      for (int k = 0; k < 4; ++k) c[k] = p[k] / 255.0;
      if (space == ColorSpace::Srgb)
        for (int k = 0; k < 3; ++k) c[k] = srgbToLinear(c[k]);
      return c;
    case TexelFormat::Rgba16:
      for (int k = 0; k < 4; ++k) {
        uint16_t v;
        std::memcpy(&v, p + 2 * k, 2);
        c[k] = v / 65535.0;
      }
      return c;
    case TexelFormat::Rgba16F:
      for (int k = 0; k < 4; ++k) {
        uint16_t v;
        std::memcpy(&v, p + 2 * k, 2);
        c[k] = glm::unpackHalf1x16(v);
      }
      return c;
    case TexelFormat::Rgba32F:
      for (int k = 0; k < 4; ++k) {
        float v;
        std::memcpy(&v, p + 4 * k, 4);
        c[k] = v;
      }
      return c;
  }
  return c;
}

}  // namespace

CpuTexture readBackTexture(const Device& device, const GpuTexture& texture, const SamplerDesc& sampler) {
  CpuTexture cpu;
  cpu.dimension = texture.dimension;
  cpu.wrap = sampler.wrap;
  cpu.border = borderColorOf(sampler.border_color);
  const uint32_t bytes = bytesPerTexel(texture.format);
  for (uint32_t level = 0; level < texture.levels; ++level) {
    VkExtent3D e = mipExtent(texture.extent, level);
    cpu.sizes.push_back(glm::ivec3(e.width, e.height, e.depth));
    auto raw = readImageLevel(device, texture.image, level, bytes);
    std::vector<glm::dvec4> texels(raw.size() / bytes);
    for (size_t i = 0; i < texels.size(); ++i)
      texels[i] = decodeTexel(&raw[i * bytes], texture.format, texture.color_space);
    cpu.levels.push_back(std::move(texels));
  }
  return cpu;
}

}  // namespace tf
