// The G-buffer pass: three draws of eval/gbuffer.frag, one per part, over a zero background.
#include "eval/gbuffer_pass.h"

namespace tf {

GBuffer renderGBuffer(SceneRenderer& renderer) {
  constexpr const char* kGBufferShader = "eval/gbuffer.frag";
  GBuffer gbuffer;
  std::vector<float>* parts[3] = {&gbuffer.coord, &gbuffer.dx, &gbuffer.dy};
  for (uint32_t part = 0; part < 3; ++part) {
    PassConstants constants;
    constants.gbuffer_part = part;
    RenderedImage image =
        renderer.renderShader(kGBufferShader, constants, PassPush{}, glm::vec4(0.0f));  // w = 0: background
    gbuffer.width = image.width;
    gbuffer.height = image.height;
    *parts[part] = std::move(image.rgba);
  }
  return gbuffer;
}

}  // namespace tf
