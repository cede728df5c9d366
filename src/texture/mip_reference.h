// The CPU twin of the compute mip chain (texture/mip_chain.h), in fp64, for the tests: the same
// per-axis weights (1/2,1/2 for even sizes, the 3-tap polyphase box (m-i)/n, m/n, (i+1)/n for odd
// n = 2m+1), sRGB averaged in linear light, and each level rounded to the storage format before
// the next is made from it, as on the device.
#pragma once

#include <cstddef>
#include <vector>

#include "scene/scene.h"
#include "texture/image_file.h"

namespace tf {

// The level below `level`: max(1, floor(size/2)) per axis.
TexelImage referenceDownsample(const TexelImage& level, ColorSpace color_space);

// Level 0 and every level below it, down to 1x1x1.
std::vector<TexelImage> referenceMipChain(const TexelImage& level0, ColorSpace color_space);

// Channel `channel` of texel `texel` as a linear value: unorm as a fraction of the maximum,
// sRGB colour decoded to linear light, floats as stored.
double linearChannel(const TexelImage& image, size_t texel, int channel, ColorSpace color_space);

}  // namespace tf
