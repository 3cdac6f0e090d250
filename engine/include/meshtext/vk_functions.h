// meshtext engine — the Vulkan function table.
//
// meshtext never calls a Vulkan prototype: every call goes through Context::vk, loaded with
// vkGetInstanceProcAddr / vkGetDeviceProcAddr from libvulkan.so.1 opened at run time. Its own
// libraries compile with VK_NO_PROTOTYPES (a private definition of their CMake targets), so a
// call that bypassed the table would not compile; this header does not define it, so code
// that includes meshtext's headers keeps vulkan.h's prototypes (and links libvulkan itself to
// call them). Tests replace entries of this table to count recorded commands (draws,
// dispatches) and to inject faults (device loss, out-of-memory) without touching the engine.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

// Functions reached before an instance exists.
#define MT_VK_GLOBAL_FUNCTIONS(X)         \
  X(CreateInstance)                       \
  X(EnumerateInstanceExtensionProperties) \
  X(EnumerateInstanceLayerProperties)     \
  X(EnumerateInstanceVersion)

#define MT_VK_INSTANCE_FUNCTIONS(X)          \
  X(DestroyInstance)                         \
  X(EnumeratePhysicalDevices)                \
  X(GetPhysicalDeviceProperties)             \
  X(GetPhysicalDeviceProperties2)            \
  X(GetPhysicalDeviceFeatures2)              \
  X(GetPhysicalDeviceMemoryProperties)       \
  X(GetPhysicalDeviceQueueFamilyProperties)  \
  X(GetPhysicalDeviceFormatProperties)       \
  X(EnumerateDeviceExtensionProperties)      \
  X(CreateDevice)                            \
  X(GetDeviceProcAddr)                       \
  X(CreateDebugUtilsMessengerEXT)            \
  X(DestroyDebugUtilsMessengerEXT)           \
  X(DestroySurfaceKHR)                       \
  X(GetPhysicalDeviceSurfaceSupportKHR)      \
  X(GetPhysicalDeviceSurfaceCapabilitiesKHR) \
  X(GetPhysicalDeviceSurfaceFormatsKHR)      \
  X(GetPhysicalDeviceSurfacePresentModesKHR)

#define MT_VK_DEVICE_FUNCTIONS(X)     \
  X(DestroyDevice)                    \
  X(GetDeviceQueue)                   \
  X(DeviceWaitIdle)                   \
  X(QueueSubmit)                      \
  X(QueueWaitIdle)                    \
  X(AllocateMemory)                   \
  X(FreeMemory)                       \
  X(MapMemory)                        \
  X(UnmapMemory)                      \
  X(FlushMappedMemoryRanges)          \
  X(InvalidateMappedMemoryRanges)     \
  X(CreateBuffer)                     \
  X(DestroyBuffer)                    \
  X(GetBufferMemoryRequirements)      \
  X(BindBufferMemory)                 \
  X(GetBufferDeviceAddress)           \
  X(CreateImage)                      \
  X(DestroyImage)                     \
  X(GetImageMemoryRequirements)       \
  X(BindImageMemory)                  \
  X(CreateImageView)                  \
  X(DestroyImageView)                 \
  X(CreateShaderModule)               \
  X(DestroyShaderModule)              \
  X(CreatePipelineLayout)             \
  X(DestroyPipelineLayout)            \
  X(CreateGraphicsPipelines)          \
  X(CreateComputePipelines)           \
  X(DestroyPipeline)                  \
  X(CreatePipelineCache)              \
  X(DestroyPipelineCache)             \
  X(GetPipelineCacheData)             \
  X(CreateDescriptorSetLayout)        \
  X(DestroyDescriptorSetLayout)       \
  X(CreateDescriptorPool)             \
  X(DestroyDescriptorPool)            \
  X(AllocateDescriptorSets)           \
  X(UpdateDescriptorSets)             \
  X(CmdBindDescriptorSets)            \
  X(CreateSampler)                    \
  X(DestroySampler)                   \
  X(CreateCommandPool)                \
  X(DestroyCommandPool)               \
  X(ResetCommandPool)                 \
  X(AllocateCommandBuffers)           \
  X(FreeCommandBuffers)               \
  X(BeginCommandBuffer)               \
  X(EndCommandBuffer)                 \
  X(CreateFence)                      \
  X(DestroyFence)                     \
  X(WaitForFences)                    \
  X(ResetFences)                      \
  X(CreateSemaphore)                  \
  X(DestroySemaphore)                 \
  X(CreateQueryPool)                  \
  X(DestroyQueryPool)                 \
  X(GetQueryPoolResults)              \
  X(CmdResetQueryPool)                \
  X(CmdWriteTimestamp2)               \
  X(CmdBeginQuery)                    \
  X(CmdEndQuery)                      \
  X(CmdPipelineBarrier2)              \
  X(CmdBeginRendering)                \
  X(CmdEndRendering)                  \
  X(CmdBindPipeline)                  \
  X(CmdBindVertexBuffers)             \
  X(CmdBindIndexBuffer)               \
  X(CmdPushConstants)                 \
  X(CmdSetViewport)                   \
  X(CmdSetScissor)                    \
  X(CmdCopyBuffer)                    \
  X(CmdCopyImageToBuffer)             \
  X(CmdCopyBufferToImage)             \
  X(CmdBlitImage)                     \
  X(CmdFillBuffer)                    \
  X(CmdDraw)                          \
  X(CmdDrawIndexed)                   \
  X(CmdDrawIndirect)                  \
  X(CmdDrawIndirectCount)             \
  X(CmdDrawIndexedIndirect)           \
  X(CmdDrawIndexedIndirectCount)      \
  X(CmdDrawMeshTasksEXT)              \
  X(CmdDrawMeshTasksIndirectEXT)      \
  X(CmdDrawMeshTasksIndirectCountEXT) \
  X(CmdDispatch)                      \
  X(CmdDispatchIndirect)              \
  X(CreateSwapchainKHR)               \
  X(DestroySwapchainKHR)              \
  X(GetSwapchainImagesKHR)            \
  X(AcquireNextImageKHR)              \
  X(QueuePresentKHR)

namespace meshtext {

// Every Vulkan entry point the engine uses; a null entry is an extension the device lacks.
struct VulkanFunctions {
  PFN_vkGetInstanceProcAddr GetInstanceProcAddr = nullptr;
#define MT_VK_DECLARE(name) PFN_vk##name name = nullptr;
  MT_VK_GLOBAL_FUNCTIONS(MT_VK_DECLARE)
  MT_VK_INSTANCE_FUNCTIONS(MT_VK_DECLARE)
  MT_VK_DEVICE_FUNCTIONS(MT_VK_DECLARE)
#undef MT_VK_DECLARE
};

const char* vkResultName(VkResult result);

// A failure a correct program can meet at any frame: the device lost (driver reset, GPU
// hang, removal), out of device or host memory (also a failed map). Thrown, not returned:
// the call that meets it is usually deep inside a frame. what() names the Vulkan call, the
// result and what the engine was doing, e.g.
//   "vkQueueSubmit failed: VK_ERROR_DEVICE_LOST while submitting frame 12 (frames.cpp:171)".
// After a device loss the Context is unusable (Context::deviceLost): destroy it; teardown
// does not throw. After an out-of-memory error everything created before is intact.
class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const std::string& message) : std::runtime_error(message), result(result) {}
  VkResult result;
};

// True for the results VulkanError carries (the runtime tier).
bool isRuntimeFailure(VkResult result);

// "vkQueueSubmit failed: VK_ERROR_DEVICE_LOST while <doing> (file:line)" for a call written
// as in the source ("ctx.vk.QueueSubmit(...)"); `doing` may be empty.
std::string vkFailureMessage(const char* call, VkResult result, const char* file, int line, const std::string& doing);

// Two tiers (docs/CONTRIBUTING.md §6): a runtime failure (isRuntimeFailure) throws VulkanError; any other
// failing result is a programming error: prints the call, the VkResult name and file:line,
// then aborts.
[[noreturn]] void vkCheckFailed(const char* call, VkResult result, const char* file, int line,
                                const std::string& doing = {});

}  // namespace meshtext

// `doing` (a std::string expression: what the engine was doing) is evaluated only when the
// call fails, so it costs nothing on the hot path.
#define VK_CHECK_DOING(call, doing)                                                                            \
  do {                                                                                                         \
    VkResult vk_check_result_ = (call);                                                                        \
    if (vk_check_result_ < 0) ::meshtext::vkCheckFailed(#call, vk_check_result_, __FILE__, __LINE__, (doing)); \
  } while (0)
#define VK_CHECK(call) VK_CHECK_DOING(call, std::string())
