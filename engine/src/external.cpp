// wrapContext: a Context on an engine's own instance, device and queue (engine.h, "Bring your
// own Vulkan"). The engine's loader fills the function table; what the text pipeline needs is
// checked against what the engine enabled (its VkDeviceCreateInfo: Vulkan cannot be asked which
// features a device was created with), and every missing piece is named in one Error.
//
// Feature structs read from the chain (Vulkan spec, "Features"): VkPhysicalDeviceFeatures2,
// Vulkan12/13Features, and the promoted or extension structs with the same members
// (BufferDeviceAddress, DynamicRendering, Synchronization2, Maintenance4, MeshShaderEXT,
// FragmentShaderBarycentricKHR).
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "context_steps.h"
#include "meshtext/engine.h"

namespace meshtext {

namespace {

// The features meshtext looks at, as the engine enabled them.
struct EnabledFeatures {
  bool meshShader = false, taskShader = false, meshShaderQueries = false;
  bool dynamicRendering = false, synchronization2 = false, maintenance4 = false;
  bool bufferDeviceAddress = false, barycentrics = false, drawIndirectCount = false;
  VkPhysicalDeviceFeatures core{};
};

// Reads one struct of the create info's pNext chain into `f`.
void readFeatureStruct(const VkBaseInStructure* s, EnabledFeatures& f) {
  switch (s->sType) {
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2:
      f.core = reinterpret_cast<const VkPhysicalDeviceFeatures2*>(s)->features;
      break;
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES: {
      const auto* v = reinterpret_cast<const VkPhysicalDeviceVulkan12Features*>(s);
      f.bufferDeviceAddress |= v->bufferDeviceAddress;
      f.drawIndirectCount |= v->drawIndirectCount;
      break;
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES: {
      const auto* v = reinterpret_cast<const VkPhysicalDeviceVulkan13Features*>(s);
      f.dynamicRendering |= v->dynamicRendering;
      f.synchronization2 |= v->synchronization2;
      f.maintenance4 |= v->maintenance4;
      break;
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_BUFFER_DEVICE_ADDRESS_FEATURES:
      f.bufferDeviceAddress |=
          reinterpret_cast<const VkPhysicalDeviceBufferDeviceAddressFeatures*>(s)->bufferDeviceAddress;
      break;
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DYNAMIC_RENDERING_FEATURES:
      f.dynamicRendering |= reinterpret_cast<const VkPhysicalDeviceDynamicRenderingFeatures*>(s)->dynamicRendering;
      break;
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SYNCHRONIZATION_2_FEATURES:
      f.synchronization2 |= reinterpret_cast<const VkPhysicalDeviceSynchronization2Features*>(s)->synchronization2;
      break;
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_FEATURES:
      f.maintenance4 |= reinterpret_cast<const VkPhysicalDeviceMaintenance4Features*>(s)->maintenance4;
      break;
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MESH_SHADER_FEATURES_EXT: {
      const auto* m = reinterpret_cast<const VkPhysicalDeviceMeshShaderFeaturesEXT*>(s);
      f.meshShader |= m->meshShader;
      f.taskShader |= m->taskShader;
      f.meshShaderQueries |= m->meshShaderQueries;
      break;
    }
    case VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FRAGMENT_SHADER_BARYCENTRIC_FEATURES_KHR:
      f.barycentrics |=
          reinterpret_cast<const VkPhysicalDeviceFragmentShaderBarycentricFeaturesKHR*>(s)->fragmentShaderBarycentric;
      break;
    default: break;
  }
}

EnabledFeatures enabledFeatures(const VkDeviceCreateInfo& info) {
  EnabledFeatures f;
  if (info.pEnabledFeatures) f.core = *info.pEnabledFeatures;
  for (auto* s = static_cast<const VkBaseInStructure*>(info.pNext); s; s = s->pNext) readFeatureStruct(s, f);
  return f;
}

bool extensionEnabled(const VkDeviceCreateInfo& info, const char* name) {
  for (uint32_t i = 0; i < info.enabledExtensionCount; ++i)
    if (info.ppEnabledExtensionNames[i] && std::strcmp(info.ppEnabledExtensionNames[i], name) == 0) return true;
  return false;
}

// The handles and entry points that must be set, by field name.
std::vector<std::string> missingFields(const ExternalVulkan& e) {
  std::vector<std::string> missing;
  if (!e.instance) missing.push_back("instance");
  if (!e.physicalDevice) missing.push_back("physicalDevice");
  if (!e.device) missing.push_back("device");
  if (!e.queue) missing.push_back("queue");
  if (!e.getInstanceProcAddr) missing.push_back("getInstanceProcAddr");
  if (!e.deviceInfo) missing.push_back("deviceInfo");
  return missing;
}

// Loads the whole table through the engine's loader; global functions with a null instance.
void loadFunctions(VulkanFunctions& vk, const ExternalVulkan& e) {
  vk.GetInstanceProcAddr = e.getInstanceProcAddr;
#define MT_VK_LOAD_GLOBAL(name) detail::loadInto(vk.name, vk.GetInstanceProcAddr(VK_NULL_HANDLE, "vk" #name));
  MT_VK_GLOBAL_FUNCTIONS(MT_VK_LOAD_GLOBAL)
#undef MT_VK_LOAD_GLOBAL
#define MT_VK_LOAD_INSTANCE(name) detail::loadInto(vk.name, vk.GetInstanceProcAddr(e.instance, "vk" #name));
  MT_VK_INSTANCE_FUNCTIONS(MT_VK_LOAD_INSTANCE)
#undef MT_VK_LOAD_INSTANCE
  if (e.getDeviceProcAddr) vk.GetDeviceProcAddr = e.getDeviceProcAddr;
  if (vk.GetDeviceProcAddr) detail::loadDeviceFunctions(vk, e.device);
}

// Entry points an engine's device may lack without harm: presentation (meshtext draws into
// the engine's images), the debug messenger (the engine's), global functions (not called on a
// wrapped context) and the indirect-count mesh draw (unused).
bool optionalFunction(const char* name) {
  static const char* const kOptional[] = {"vkCreateInstance",
                                          "vkEnumerateInstanceExtensionProperties",
                                          "vkEnumerateInstanceLayerProperties",
                                          "vkEnumerateInstanceVersion",
                                          "vkCreateDebugUtilsMessengerEXT",
                                          "vkDestroyDebugUtilsMessengerEXT",
                                          "vkDestroySurfaceKHR",
                                          "vkGetPhysicalDeviceSurfaceSupportKHR",
                                          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR",
                                          "vkGetPhysicalDeviceSurfaceFormatsKHR",
                                          "vkGetPhysicalDeviceSurfacePresentModesKHR",
                                          "vkCreateSwapchainKHR",
                                          "vkDestroySwapchainKHR",
                                          "vkGetSwapchainImagesKHR",
                                          "vkAcquireNextImageKHR",
                                          "vkQueuePresentKHR",
                                          "vkCmdDrawMeshTasksIndirectCountEXT",
                                          "vkCmdDrawIndexedIndirectCount"};
  return std::any_of(std::begin(kOptional), std::end(kOptional),
                     [&](const char* o) { return std::strcmp(o, name) == 0; });
}

// Each table entry with its name: a table, as in context.cpp, so that the 100-odd checks are
// data and not one long function.
struct NamedEntry {
  const char* name;
  bool (*loaded)(const VulkanFunctions&);
};
#define MT_VK_NAMED(name) {"vk" #name, [](const VulkanFunctions& vk) { return vk.name != nullptr; }},
constexpr NamedEntry kEntries[] = {MT_VK_GLOBAL_FUNCTIONS(MT_VK_NAMED) MT_VK_INSTANCE_FUNCTIONS(MT_VK_NAMED)
                                       MT_VK_DEVICE_FUNCTIONS(MT_VK_NAMED)};
#undef MT_VK_NAMED

// The mesh draws, needed only when the text system may use mesh shaders.
bool meshFunction(const char* name) { return std::strncmp(name, "vkCmdDrawMeshTasks", 18) == 0; }

void missingFunctions(const VulkanFunctions& vk, bool mesh, std::vector<std::string>& missing) {
  if (!vk.GetDeviceProcAddr) missing.push_back("vkGetDeviceProcAddr");
  for (const NamedEntry& entry : kEntries)
    if (!entry.loaded(vk) && !optionalFunction(entry.name) && (mesh || !meshFunction(entry.name)))
      missing.push_back(entry.name);
}

// Mesh shaders are needed unless the device can draw the indirect vertex path
// (multiDrawIndirect with drawIndirectFirstInstance); they are used when enabled.
bool indirectCapable(const EnabledFeatures& f) { return f.core.multiDrawIndirect && f.core.drawIndirectFirstInstance; }
bool meshEnabled(const ExternalVulkan& e, const EnabledFeatures& f) {
  return extensionEnabled(*e.deviceInfo, VK_EXT_MESH_SHADER_EXTENSION_NAME) && f.meshShader && f.taskShader;
}

// What the text pipeline needs of the device (engine/src/context.cpp's list), each missing one
// by its Vulkan name and where it is enabled.
void missingRequirements(const Context& ctx, const ExternalVulkan& e, const EnabledFeatures& f,
                         std::vector<std::string>& missing) {
  if (ctx.properties.apiVersion < VK_API_VERSION_1_3)
    missing.push_back("Vulkan 1.3 (the physical device's apiVersion)");
  if (e.instanceApiVersion < VK_API_VERSION_1_3) missing.push_back("Vulkan 1.3 (instanceApiVersion)");
  if (!indirectCapable(f)) {  // then mesh shaders are the only renderer
    const char* orIndirect = ", or multiDrawIndirect with drawIndirectFirstInstance for the indirect renderer";
    if (!extensionEnabled(*e.deviceInfo, VK_EXT_MESH_SHADER_EXTENSION_NAME))
      missing.push_back(std::string(VK_EXT_MESH_SHADER_EXTENSION_NAME " (device extension)") + orIndirect);
    if (!f.meshShader)
      missing.push_back(std::string("meshShader (VkPhysicalDeviceMeshShaderFeaturesEXT)") + orIndirect);
    if (!f.taskShader)
      missing.push_back(std::string("taskShader (VkPhysicalDeviceMeshShaderFeaturesEXT)") + orIndirect);
  }
  if (!f.synchronization2) missing.push_back("synchronization2 (VkPhysicalDeviceVulkan13Features)");
  if (!f.maintenance4) missing.push_back("maintenance4 (VkPhysicalDeviceVulkan13Features)");
  if (!f.bufferDeviceAddress) missing.push_back("bufferDeviceAddress (VkPhysicalDeviceVulkan12Features)");
  uint32_t n = 0;
  ctx.vk.GetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  ctx.vk.GetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &n, families.data());
  if (e.queueFamily >= n || !(families[e.queueFamily].queueFlags & VK_QUEUE_GRAPHICS_BIT))
    missing.push_back("a graphics queue (queueFamily " + std::to_string(e.queueFamily) + " of " + std::to_string(n) +
                      ")");
}

// The properties, limits and driver of the engine's device, and the optional features it
// enabled.
void describeWrapped(Context& ctx, const ExternalVulkan& e, const EnabledFeatures& f) {
  VkPhysicalDeviceMeshShaderPropertiesEXT meshProps{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MESH_SHADER_PROPERTIES_EXT};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES, &meshProps};
  VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  ctx.vk.GetPhysicalDeviceProperties2(ctx.physicalDevice, &p2);
  ctx.driverName = std::string(driver.driverName) + " " + driver.driverInfo;
  ctx.limits = detail::deviceLimits(meshProps, ctx.properties.limits);
  ctx.vk.GetPhysicalDeviceMemoryProperties(ctx.physicalDevice, &ctx.memory);
  uint32_t n = 0;
  ctx.vk.GetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  ctx.vk.GetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &n, families.data());
  DeviceFeatures& F = ctx.features;
  F.meshShader = meshEnabled(e, f);
  F.taskShader = F.meshShader;
  F.drawIndirectCount = f.drawIndirectCount;
  F.sampleRateShading = f.core.sampleRateShading;
  F.pipelineStatistics = f.core.pipelineStatisticsQuery;
  F.meshShaderQueries = F.meshShader && F.pipelineStatistics && f.meshShaderQueries;
  F.barycentrics = f.barycentrics && extensionEnabled(*e.deviceInfo, VK_KHR_FRAGMENT_SHADER_BARYCENTRIC_EXTENSION_NAME);
  F.multiDrawIndirect = f.core.multiDrawIndirect && f.core.drawIndirectFirstInstance;
  F.timestamps = families[e.queueFamily].timestampValidBits > 0 && ctx.properties.limits.timestampPeriod > 0;
  F.swapchain = extensionEnabled(*e.deviceInfo, VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  F.dynamicRendering = f.dynamicRendering;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
  return s;
}

}  // namespace

Expected<std::unique_ptr<Context>> wrapContext(const ExternalVulkan& e) {
  if (std::vector<std::string> fields = missingFields(e); !fields.empty())
    return Error{"wrapContext: ExternalVulkan has no " + joined(fields)};
  auto ctx = std::make_unique<Context>();
  ctx->external = true;
  ctx->memoryAllocator = e.memoryAllocator;
  ctx->hostAllocator = e.hostAllocator;
  ctx->memoryCounters = std::make_shared<detail::MemoryCounters>();
  ctx->instance = e.instance;
  ctx->physicalDevice = e.physicalDevice;
  ctx->device = e.device;
  ctx->queue = e.queue;
  ctx->queueFamily = e.queueFamily;
  loadFunctions(ctx->vk, e);
  std::vector<std::string> missing;
  if (!ctx->vk.GetPhysicalDeviceProperties || !ctx->vk.GetPhysicalDeviceQueueFamilyProperties)
    return Error{"wrapContext: getInstanceProcAddr gives no vkGetPhysicalDeviceProperties for the instance"};
  ctx->vk.GetPhysicalDeviceProperties(e.physicalDevice, &ctx->properties);
  const EnabledFeatures f = enabledFeatures(*e.deviceInfo);
  missingRequirements(*ctx, e, f, missing);
  missingFunctions(ctx->vk, meshEnabled(e, f) || !indirectCapable(f), missing);
  if (!missing.empty())
    return Error{"wrapContext: the engine's device (" + std::string(ctx->properties.deviceName) +
                 ") lacks what meshtext needs: " + joined(missing)};
  describeWrapped(*ctx, e, f);
  ctx->transientPool = detail::createTransientPool(ctx->vk, ctx->device, ctx->queueFamily, ctx->hostAllocator);
  return ctx;
}

}  // namespace meshtext
