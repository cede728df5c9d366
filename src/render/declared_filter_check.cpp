// What a scene's filter module may declare (declared_filter_check.h).
#include "render/declared_filter_check.h"

#include <algorithm>
#include <string>

#include "core/errors.h"
#include "shared_types.h"
#include "vk/spirv_reflect.h"

namespace tf {

namespace {

// The fragment stage's share of what SceneRenderer::recordObjects binds for every draw.
struct InterfaceBinding {
  uint32_t binding;
  VkDescriptorType type;
  const char* what;
  bool required;  // the interface's own code reads it, so a module built on it always declares it
};
constexpr InterfaceBinding kInterface[] = {
    {BINDING_SCENE, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, "the scene's uniforms", true},
    {BINDING_OBJECTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, "the objects' data", false},
    {BINDING_TEXTURE_1D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, "the 1D texture", true},
    {BINDING_TEXTURE_2D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, "the 2D texture", true},
    {BINDING_TEXTURE_3D, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, "the 3D texture", true},
};

// Per invocation: a filter's local arrays and private globals. lavapipe gives every pixel of a
// SIMD batch its own copy (a 400 MB array ended in std::bad_alloc). 64 KiB, with the interface's
// own 276 bytes inside it, holds a 32x32 table of vec4 weights three times over.
constexpr uint64_t kMaxPrivateBytes = 64 * 1024;

const char* kUseTheInterface =
    "a filter includes \"texfilter/filter_v1.glsl\" and defines vec4 filterTexture(Footprint f), without main(), "
    "descriptors or push constants of its own (docs/writing-a-filter.md)";

}  // namespace

void checkDeclaredFilterModule(const std::vector<uint32_t>& spirv, const FilterMode& mode) {
  const std::string file = mode.traits().fragment_shader.string();
  const std::string where = file + " (filter mode '" + mode.name + "'): ";
  const PipelineLayoutDesc layout = reflectLayout(spirv, file);
  for (const DescriptorBinding& b : layout.bindings) {
    const auto* known = std::find_if(std::begin(kInterface), std::end(kInterface),
                                     [&](const InterfaceBinding& i) { return i.binding == b.binding; });
    if (known == std::end(kInterface) || known->type != b.type || b.count != 1)
      throw InputError(where + "declares a descriptor at binding " + std::to_string(b.binding) +
                       " that the filter interface does not give; " + kUseTheInterface);
  }
  for (const InterfaceBinding& i : kInterface) {
    const bool declared = std::any_of(layout.bindings.begin(), layout.bindings.end(),
                                      [&](const DescriptorBinding& b) { return b.binding == i.binding; });
    if (i.required && !declared)
      throw InputError(where + "is not built on the filter interface (it lacks " + i.what +
                       "; a main() of its own?); " + kUseTheInterface);
  }
  if (layout.push_constant_size > sizeof(gpu::DrawPush))
    throw InputError(where + "declares " + std::to_string(layout.push_constant_size) +
                     " bytes of push constants, more than the interface's " + std::to_string(sizeof(gpu::DrawPush)) +
                     "; " + kUseTheInterface);
  if (const uint64_t bytes = privateVariableBytes(spirv, file); bytes > kMaxPrivateBytes)
    throw InputError(where + "declares " + std::to_string(bytes) +
                     " bytes of local and private variables, more than the " + std::to_string(kMaxPrivateBytes) +
                     " a filter may have per pixel; compute the values, or read "
                     "them from the texture, instead of keeping them in an array");
  if (!mode.needsSat() && declaresBufferReference(spirv, file))
    throw InputError(where +
                     "reads a summed-area table (satMean() or a buffer reference) but its needs lack \"sat\": "
                     "add \"needs\": [\"sat\"] to the mode");
}

}  // namespace tf
