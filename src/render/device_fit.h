// Checks a scene against the device's limits before anything is built: the image and every
// texture an object uses (size per axis against maxImageDimension1D/2D/3D, bytes against
// maxMemoryAllocationSize, maxStorageBufferRange and the largest device-local heap). Without it
// a scene past a limit ended in a raw Vulkan allocation failure (exit 3) that named no scene, or
// after decoding gigabytes of an image file; with it the scene file, the field and the limit are
// named (exit 2) and nothing large has been allocated. Image files are checked from their header.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace tf {

class Device;
class OpenImageFiles;
struct DeviceCapabilities;

// The limits checkSceneFitsDevice compares against (a struct, so that tests can state them).
struct DeviceCapacity {
  std::string device_name;
  uint32_t max_image_1d = 0;
  uint32_t max_image_2d = 0;
  uint32_t max_image_3d = 0;
  uint64_t max_allocation = 0;            // maxMemoryAllocationSize (Vulkan 1.1)
  uint64_t max_storage_buffer_range = 0;  // maxStorageBufferRange
  uint64_t largest_device_heap = 0;       // the largest DEVICE_LOCAL heap, bytes
};

DeviceCapacity deviceCapacity(const Device& device);

// Throws InputError "<scene file>: <field> ... exceeds this device's <limit> <value>" for the
// first thing that does not fit. `mip_chain`: the textures get their full mip chain; `sat`: a
// summed-area table each. Then the scene's budget: what it needs on the device all together
// (image, textures, tables, meshes; an estimate) may not exceed the largest device-local heap.
// With `files`, an image file's header is read by a decoder that is kept waiting there for the
// texture's build (one decoder start per file); without it, by one that ends after the header.
void checkSceneFitsDevice(const SceneDesc& scene, const DeviceCapacity& device, bool mip_chain, bool sat,
                          OpenImageFiles* files = nullptr);

// The optional device feature `mode` needs and `device` lacks, or "" when it has them:
// samplerAnisotropy for the hardware anisotropic modes; shaderFloat64, shaderInt64 and
// bufferDeviceAddress for the modes that read a summed-area table (built-in or `needs: ["sat"]`).
std::string featureModeLacks(const FilterMode& mode, const DeviceCapabilities& device);

// Removes from scene.filters the modes the device cannot run, each with one warning line on stderr
// naming the scene, the mode and the missing feature; the other modes run as usual. Returns the
// names of the removed modes. Throws DeviceError when no mode is left.
std::vector<std::string> dropModesDeviceLacks(SceneDesc& scene, const Device& device);

}  // namespace tf
