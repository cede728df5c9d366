// Writes one linear RGBA texel into a uint buffer in the encoding its image format expects.
#ifndef TEXFILTER_TEXEL_ENCODING_GLSL
#define TEXFILTER_TEXEL_ENCODING_GLSL

#include "color.glsl"

uint texelWords(uint encoding) {
  if (encoding == TEXEL_RGBA32F) return 4u;
  if (encoding == TEXEL_RGBA16F || encoding == TEXEL_RGBA16_UNORM) return 2u;
  return 1u;
}

// `words` receives up to 4 uints; returns how many are used.
uint encodeTexel(vec4 c, uint encoding, out uvec4 words) {
  words = uvec4(0u);
  if (encoding == TEXEL_RGBA32F) {
    words = floatBitsToUint(c);
    return 4u;
  }
  if (encoding == TEXEL_RGBA16F) {
    words.x = packHalf2x16(c.xy);
    words.y = packHalf2x16(c.zw);
    return 2u;
  }
  if (encoding == TEXEL_RGBA16_UNORM) {
    words.x = packUnorm2x16(c.xy);
    words.y = packUnorm2x16(c.zw);
    return 2u;
  }
  if (encoding == TEXEL_RGBA8_SRGB) c = vec4(linearToSrgb(c.rgb), c.a);
  words.x = packUnorm4x8(c);
  return 1u;
}

#endif
