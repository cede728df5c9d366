// Descriptor sets allocated per command buffer, for devices without push descriptors.
#include "vk/descriptor_arena.h"

#include <iterator>

#include "vk/vk_check.h"

namespace tf {

namespace {

// Room in one pool: every descriptor type texfilter's shaders declare, with more descriptors than
// the largest pipeline layout (at most 8 bindings) needs for every set.
constexpr uint32_t kSetsPerPool = 256;
constexpr uint32_t kDescriptorsPerType = 8 * kSetsPerPool;

}  // namespace

DescriptorArena::~DescriptorArena() {
  for (VkDescriptorPool pool : pools_) vkDestroyDescriptorPool(device_, pool, nullptr);
}

VkDescriptorPool DescriptorArena::openPool() {
  const VkDescriptorType types[] = {VK_DESCRIPTOR_TYPE_SAMPLER,        VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                    VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE,  VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                                    VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
  std::vector<VkDescriptorPoolSize> sizes;
  for (VkDescriptorType type : types) sizes.push_back({type, kDescriptorsPerType});
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  info.maxSets = kSetsPerPool;
  info.poolSizeCount = static_cast<uint32_t>(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device_, &info, nullptr, &pool));
  pools_.push_back(pool);
  return pool;
}

VkDescriptorSet DescriptorArena::allocate(VkCommandBuffer cmd, VkDescriptorSetLayout layout) {
  std::lock_guard lock(mutex_);
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  // The newest pool first: the older ones are full or nearly so.
  for (auto pool = pools_.rbegin(); pool != pools_.rend(); ++pool) {
    info.descriptorPool = *pool;
    VkResult result = vkAllocateDescriptorSets(device_, &info, &set);
    if (result == VK_SUCCESS) {
      sets_[cmd].emplace_back(*pool, set);
      return set;
    }
    // A full pool answers one of these two; anything else is an error.
    if (result != VK_ERROR_OUT_OF_POOL_MEMORY && result != VK_ERROR_FRAGMENTED_POOL) VK_CHECK(result);
  }
  info.descriptorPool = openPool();
  VK_CHECK(vkAllocateDescriptorSets(device_, &info, &set));
  sets_[cmd].emplace_back(info.descriptorPool, set);
  return set;
}

void DescriptorArena::releaseSets(VkCommandBuffer cmd) {
  std::lock_guard lock(mutex_);
  auto found = sets_.find(cmd);
  if (found == sets_.end()) return;
  for (auto [pool, set] : found->second) VK_CHECK(vkFreeDescriptorSets(device_, pool, 1, &set));
  sets_.erase(found);
}

size_t DescriptorArena::liveSets() const {
  std::lock_guard lock(mutex_);
  size_t count = 0;
  for (const auto& [cmd, sets] : sets_) count += sets.size();
  return count;
}

size_t DescriptorArena::poolCount() const {
  std::lock_guard lock(mutex_);
  return pools_.size();
}

}  // namespace tf
