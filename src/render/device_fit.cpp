// The checks of device_fit.h. Sizes follow what the builders allocate: the colour target and its
// readback are RGBA32F (scene_renderer.cpp), a texture is one image with its whole mip chain
// (gpu_texture.cpp) filled from a storage buffer of level 0 (procedural) or a staging buffer.
#include "render/device_fit.h"

#include <vulkan/vulkan.h>
#include <algorithm>
#include <array>
#include <iostream>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "render/mesh.h"
#include "texture/image_file.h"
#include "texture/open_image_files.h"
#include "texture/sat_builder.h"
#include "texture/texel_format.h"
#include "vk/device.h"

namespace tf {

namespace {

constexpr uint64_t kColorTargetBytesPerPixel = 16;    // VK_FORMAT_R32G32B32A32_SFLOAT
constexpr uint64_t kDepthBytesPerPixel = 4;           // VK_FORMAT_D32_SFLOAT
constexpr uint64_t kReactionDiffusionStateBytes = 8;  // (u, v) floats per texel

// Bytes of an image of `extent` with (when `mip_chain`) every level down to 1 texel.
uint64_t imageBytes(std::array<uint64_t, 3> extent, uint64_t bytes_per_texel, bool mip_chain) {
  uint64_t total = 0;
  for (;;) {
    total += extent[0] * extent[1] * extent[2] * bytes_per_texel;
    if (!mip_chain || (extent[0] == 1 && extent[1] == 1 && extent[2] == 1)) return total;
    for (auto& e : extent) e = std::max<uint64_t>(1, e / 2);
  }
}

class Checker {
 public:
  Checker(const SceneDesc& scene, const DeviceCapacity& device) : scene_(scene), device_(device) {}

  void axis(const std::string& field, uint64_t value, uint32_t limit, const char* limit_name) const {
    if (value > limit)
      fail(field + " " + std::to_string(value) + " exceeds this device's " + limit_name + " " + std::to_string(limit));
  }
  // `what` (`bytes` of it) in one allocation on the device.
  void allocation(const std::string& field, const std::string& what, uint64_t bytes) const {
    if (bytes > device_.max_allocation)
      fail(field + ": " + what + " needs " + std::to_string(bytes) + " bytes, more than this device's " +
           "maxMemoryAllocationSize " + std::to_string(device_.max_allocation));
    if (device_.largest_device_heap && bytes > device_.largest_device_heap)
      fail(field + ": " + what + " needs " + std::to_string(bytes) + " bytes, more than this device's largest " +
           "memory heap " + std::to_string(device_.largest_device_heap));
  }
  void storageBuffer(const std::string& field, const std::string& what, uint64_t bytes) const {
    if (bytes > device_.max_storage_buffer_range)
      fail(field + ": " + what + " needs " + std::to_string(bytes) + " bytes, more than this device's " +
           "maxStorageBufferRange " + std::to_string(device_.max_storage_buffer_range));
  }
  std::string sceneFile() const { return scene_.file.string(); }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(scene_.file.string() + ": " + message + " (" + device_.device_name + ")");
  }

 private:
  const SceneDesc& scene_;
  const DeviceCapacity& device_;
};

// Returns the device bytes the texture takes (its image, and its summed-area table when `sat`).
uint64_t checkTexture(const Checker& check, const DeviceCapacity& device, const TextureDesc& desc, bool mip_chain,
                      bool sat, OpenImageFiles* files) {
  const std::string field = "textures." + desc.name;
  std::array<uint64_t, 3> extent{desc.size[0], desc.size[1], desc.size[2]};
  TexelFormat format = desc.format;
  std::vector<std::string> axis_fields;
  const uint32_t limit = desc.dimension == 1   ? device.max_image_1d
                         : desc.dimension == 3 ? device.max_image_3d
                                               : device.max_image_2d;
  if (desc.source == TextureSource::File) {
    // The header only: a 16384^2 EXR was decoded (8.6 GB) before the device refused it. A decoder
    // kept in `files` decodes the pixels later, once the whole scene has been checked.
    ImageFileHeader header;
    const auto format_given = desc.format_given ? std::optional(desc.format) : std::nullopt;
    try {
      header = files ? files->readHeader(desc.path, limit, field + ".path", format_given)
                     : readImageFileHeader(desc.path, field + ".path", format_given);
    } catch (const InputError& e) {
      throw InputError(check.sceneFile() + ": " + e.what());  // several scenes may share an image
    }
    extent = {header.width, header.height, 1};
    format = header.format;
    const std::string file = field + ".path (" + desc.path.filename().string() + ", " + std::to_string(extent[0]) +
                             "x" + std::to_string(extent[1]) + ")";
    axis_fields = {file + " width", file + " height"};
  } else {
    axis_fields = {field + ".size[0]", field + ".size[1]", field + ".size[2]"};
  }
  const int axes = desc.source == TextureSource::File ? 2 : desc.dimension;
  const char* limit_name = desc.dimension == 1   ? "maxImageDimension1D"
                           : desc.dimension == 3 ? "maxImageDimension3D"
                                                 : "maxImageDimension2D";
  for (int a = 0; a < axes; ++a) check.axis(axis_fields[size_t(a)], extent[size_t(a)], limit, limit_name);
  const std::string where = desc.source == TextureSource::File ? field + ".path" : field + ".size";
  const uint64_t texel_bytes = bytesPerTexel(format);
  const std::string shape = std::to_string(extent[0]) + "x" + std::to_string(extent[1]) +
                            (desc.dimension == 3 ? "x" + std::to_string(extent[2]) : "") + " " +
                            texelFormatName(format) + " texture";
  const uint64_t image = imageBytes(extent, texel_bytes, mip_chain);
  check.allocation(where, "a " + shape + (mip_chain ? " with its mip chain" : ""), image);
  const uint64_t level0 = imageBytes(extent, texel_bytes, false);
  check.allocation(where, "the upload buffer of a " + shape, level0);
  if (desc.source == TextureSource::Procedural) {
    check.storageBuffer(where, "the texels of a " + shape, level0);
    if (desc.procedural.pattern == ProceduralPattern::ReactionDiffusion)
      check.storageBuffer(where, "the reaction-diffusion state of a " + shape,
                          extent[0] * extent[1] * kReactionDiffusionStateBytes);
  }
  // The smallest table encoding (u32, 16 bytes an entry): the estimate stays a lower bound.
  return image + (sat ? satTableBytes(uint32_t(extent[0]), uint32_t(extent[1]), SatEncoding::U32) : 0);
}

// Vertices and indices of one object's mesh (render/mesh.cpp), at most.
uint64_t meshBytes(const ObjectDesc& object) {
  const uint64_t segments = uint64_t(std::max(3, object.segments)), rings = uint64_t(std::max(2, object.rings));
  uint64_t vertices = 4, indices = 6;  // quad, plane
  switch (object.shape) {
    case ShapeType::Plane:
    case ShapeType::Quad: break;
    case ShapeType::Cube: vertices = 24, indices = 36; break;
    case ShapeType::Sphere: vertices = (segments + 1) * (rings + 1), indices = 6 * segments * rings; break;
    case ShapeType::Cylinder: vertices = 4 * (segments + 1), indices = 12 * segments; break;
  }
  return vertices * sizeof(Vertex) + indices * sizeof(uint32_t);
}

}  // namespace

void checkSceneFitsDevice(const SceneDesc& scene, const DeviceCapacity& device, bool mip_chain, bool sat,
                          OpenImageFiles* files) {
  Checker check(scene, device);
  check.axis("image.width", scene.width, device.max_image_2d, "maxImageDimension2D");
  check.axis("image.height", scene.height, device.max_image_2d, "maxImageDimension2D");
  // The colour target and the buffer it is read back into are one allocation each.
  check.allocation("image",
                   "a " + std::to_string(scene.width) + "x" + std::to_string(scene.height) + " RGBA32F colour target",
                   uint64_t(scene.width) * scene.height * kColorTargetBytesPerPixel);
  const uint64_t pixels = uint64_t(scene.width) * scene.height;
  uint64_t total = pixels * (kColorTargetBytesPerPixel + kDepthBytesPerPixel);
  std::set<std::string> used;
  for (const auto& object : scene.objects) used.insert(object.texture);
  for (const auto& name : used) total += checkTexture(check, device, scene.textures.at(name), mip_chain, sat, files);
  // The scene's budget: the largest device-local heap. 256 spheres of 1024x1024 segments (15 GB
  // of meshes) or 64 procedural 8192^2 textures ended in a raw vkAllocateMemory failure.
  std::string largest =
      "the image (" + std::to_string(pixels * (kColorTargetBytesPerPixel + kDepthBytesPerPixel)) + " bytes)";
  uint64_t largest_bytes = 0;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const uint64_t bytes = meshBytes(scene.objects[i]);
    total += bytes;
    if (bytes > largest_bytes) {
      largest_bytes = bytes;
      largest = "objects[" + std::to_string(i) + "] (" + std::to_string(bytes) + " bytes of mesh)";
    }
  }
  if (device.largest_device_heap && total > device.largest_device_heap)
    check.fail("the scene needs about " + std::to_string(total) + " bytes on the device (image, textures" +
               std::string(mip_chain ? " with mip chains" : "") + (sat ? ", summed-area tables" : "") +
               ", meshes), more than this device's largest memory heap " + std::to_string(device.largest_device_heap) +
               "; the largest mesh is " + largest);
}

DeviceCapacity deviceCapacity(const Device& device) {
  DeviceCapacity capacity;
  const VkPhysicalDeviceLimits& limits = device.properties().limits;
  capacity.device_name = device.name();
  capacity.max_image_1d = limits.maxImageDimension1D;
  capacity.max_image_2d = limits.maxImageDimension2D;
  capacity.max_image_3d = limits.maxImageDimension3D;
  capacity.max_storage_buffer_range = limits.maxStorageBufferRange;
  capacity.max_allocation = device.maxAllocationSize();
  VkPhysicalDeviceMemoryProperties memory{};
  vkGetPhysicalDeviceMemoryProperties(device.physical(), &memory);
  for (uint32_t i = 0; i < memory.memoryHeapCount; ++i)
    if (memory.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
      capacity.largest_device_heap = std::max<uint64_t>(capacity.largest_device_heap, memory.memoryHeaps[i].size);
  return capacity;
}

std::string featureModeLacks(const FilterMode& mode, const DeviceCapabilities& device) {
  if (mode.traits().sampler.anisotropic && !device.sampler_anisotropy) return "samplerAnisotropy";
  if (mode.needsSat() && !device.fp64Tables()) return device.fp64TablesLack() + " (for its summed-area table)";
  return "";
}

std::vector<std::string> dropModesDeviceLacks(SceneDesc& scene, const Device& device) {
  std::vector<FilterMode> kept;
  std::vector<std::string> names;
  std::string dropped;
  for (const auto& mode : scene.filters) {
    std::string lacks = featureModeLacks(mode, device.capabilities());
    if (lacks.empty()) {
      kept.push_back(mode);
      continue;
    }
    std::cerr << "texfilter: warning: " << scene.file.string() << ": " << device.name() << " lacks " << lacks
              << ", which filter mode '" << mode.name << "' needs; it is skipped, the other modes run\n";
    dropped += (dropped.empty() ? "" : ", ") + mode.name;
    names.push_back(mode.name);
  }
  if (kept.empty())
    throw DeviceError(scene.file.string() + ": " + device.name() + " can run none of the scene's filter modes (" +
                      dropped + "); pick another device with --device ('texfilter devices' lists them)");
  scene.filters = std::move(kept);
  return names;
}

}  // namespace tf
