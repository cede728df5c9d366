// The texel format table (src/texture/texel_format.*): the OpenImageIO channel type that image
// decoding and the mip chain writer both use agrees with the device format's size and kind.
#include <gtest/gtest.h>

#include "texture/texel_format.h"

namespace tf::test {
namespace {

TEST(TexelFormatTable, ChannelTypeIsAQuarterOfTheTexelAndOfItsKind) {
  for (TexelFormat format : {TexelFormat::Rgba8, TexelFormat::Rgba16, TexelFormat::Rgba16F, TexelFormat::Rgba32F}) {
    const OIIO::TypeDesc type = channelType(format);
    EXPECT_EQ(type.size() * 4, bytesPerTexel(format)) << texelFormatName(format);
    const bool float_format = format == TexelFormat::Rgba16F || format == TexelFormat::Rgba32F;
    EXPECT_EQ(type.is_floating_point(), float_format) << texelFormatName(format);
    EXPECT_FALSE(type.is_signed() && !float_format) << texelFormatName(format);  // UNORM: unsigned codes
  }
}

}  // namespace
}  // namespace tf::test
