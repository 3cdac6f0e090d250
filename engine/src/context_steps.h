// Internal (not installed): the steps createContext (context.cpp) and wrapContext
// (external.cpp) share, and small helpers of the engine's sources.
#pragma once

#include "meshtext/engine.h"

namespace meshtext::detail {

// v rounded up to a multiple of a (a <= 1: v).
inline VkDeviceSize alignUp(VkDeviceSize v, VkDeviceSize a) { return a > 1 ? (v + a - 1) / a * a : v; }

template <class T>
void loadInto(T& slot, PFN_vkVoidFunction fn) {
  slot = reinterpret_cast<T>(fn);
}

// The mesh-shader and core limits the engine sizes its work by, copied into DeviceLimits.
DeviceLimits deviceLimits(const VkPhysicalDeviceMeshShaderPropertiesEXT& meshProps, const VkPhysicalDeviceLimits& dl);
// Loads the device-level functions of `device` into the table, past the loader's dispatch.
void loadDeviceFunctions(VulkanFunctions& vk, VkDevice device);
// The command pool for one-shot uploads (transient, resettable), on the queue's family.
VkCommandPool createTransientPool(const VulkanFunctions& vk, VkDevice device, uint32_t queueFamily,
                                  const VkAllocationCallbacks* hostAllocator);

}  // namespace meshtext::detail
