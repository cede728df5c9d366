// Descriptor sets for devices without VK_KHR_push_descriptor: each Pipeline::pushDescriptors call
// there allocates a set from this arena, writes it and binds it, and the sets a command buffer
// used go back to their pool once that command buffer has completed (releaseSets). The sets are
// owned per command buffer, so a set is never rewritten while a submitted command buffer may read
// it, which is the rule vkUpdateDescriptorSets states for sets without UPDATE_AFTER_BIND.
#pragma once

#include <vulkan/vulkan.h>

#include <map>
#include <mutex>
#include <utility>
#include <vector>

namespace tf {

class DescriptorArena {
 public:
  explicit DescriptorArena(VkDevice device) : device_(device) {}
  ~DescriptorArena();
  DescriptorArena(const DescriptorArena&) = delete;
  DescriptorArena& operator=(const DescriptorArena&) = delete;

  // A set of `layout` that stays valid until releaseSets(cmd). Opens a new pool when the open
  // ones are full.
  VkDescriptorSet allocate(VkCommandBuffer cmd, VkDescriptorSetLayout layout);
  // Frees every set allocated for `cmd`: call it only once `cmd` is no longer pending (its fence
  // waited for) or was never submitted.
  void releaseSets(VkCommandBuffer cmd);
  // Sets allocated and not yet released (tests: a command buffer's sets return).
  size_t liveSets() const;
  size_t poolCount() const;

 private:
  VkDescriptorPool openPool();
  VkDevice device_;
  mutable std::mutex mutex_;
  std::vector<VkDescriptorPool> pools_;
  std::map<VkCommandBuffer, std::vector<std::pair<VkDescriptorPool, VkDescriptorSet>>> sets_;
};

}  // namespace tf
