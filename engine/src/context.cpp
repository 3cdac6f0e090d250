// Vulkan context: loader, instance (+ validation), physical-device choice, logical device.
//
// Requirements of the text pipeline (docs/DESIGN.md §2): VK_EXT_mesh_shader (mesh + task) or,
// for the indirect vertex path, multiDrawIndirect with drawIndirectFirstInstance; Vulkan 1.3 dynamic rendering and synchronization2, maintenance4 (glslang 12 emits
// LocalSizeId for mesh shaders under --target-env vulkan1.3), buffer device address
// (per-frame buffers), sampleRateShading (per-sample f evaluation). Optional:
// VK_KHR_fragment_shader_barycentric, pipeline statistics with mesh-shader queries.
#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "context_steps.h"
#include "meshtext/engine.h"

namespace meshtext {

using detail::loadInto;

namespace {

// Validation messages that are false positives of the Debian 12 layer (1.3.239) against
// newer drivers. One entry per message id, with the reason. Keep it short and justified.
struct Suppression {
  const char* messageId;
  const char* reason;
};
constexpr Suppression kSuppressions[] = {
    // (none needed so far)
    {nullptr, nullptr},
};

VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
  const char* id = data->pMessageIdName ? data->pMessageIdName : "";
  for (const Suppression& s : kSuppressions) {
    if (s.messageId && std::strcmp(s.messageId, id) == 0) {
      log->suppressed++;
      return VK_FALSE;
    }
  }
  log->count++;
  std::string text = std::string(id) + ": " + (data->pMessage ? data->pMessage : "");
  if (log->messages.size() < 32) log->messages.push_back(text);
  if (log->print) std::fprintf(stderr, "[validation] %s\n", text.c_str());
  return VK_FALSE;
}

bool hasExtension(const std::vector<VkExtensionProperties>& list, const char* name) {
  return std::any_of(list.begin(), list.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Candidate {
  VkPhysicalDevice device;
  VkPhysicalDeviceProperties props;
  uint32_t queueFamily;
  std::string missing;  // empty: fits
  bool barycentrics;
  bool meshShaders;  // VK_EXT_mesh_shader with meshShader and taskShader
};

// What the device has of what meshtext needs. Mesh shaders are optional: a device without
// them (or a context asked not to use them) fits when it can draw the indirect vertex path
// (multiDrawIndirect and drawIndirectFirstInstance).
Candidate inspect(const VulkanFunctions& vk, VkPhysicalDevice pd) {
  Candidate c{pd, {}, 0, {}, false, false};
  vk.GetPhysicalDeviceProperties(pd, &c.props);
  uint32_t n = 0;
  vk.EnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vk.EnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data());

  std::vector<std::string> missing;
  if (c.props.apiVersion < VK_API_VERSION_1_3) missing.push_back("Vulkan 1.3");
  const bool meshExtension = hasExtension(exts, VK_EXT_MESH_SHADER_EXTENSION_NAME);
  c.barycentrics = hasExtension(exts, VK_KHR_FRAGMENT_SHADER_BARYCENTRIC_EXTENSION_NAME);

  if (missing.empty()) {
    VkPhysicalDeviceMeshShaderFeaturesEXT mesh{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MESH_SHADER_FEATURES_EXT};
    VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                         meshExtension ? &mesh : nullptr};
    VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
    vk.GetPhysicalDeviceFeatures2(pd, &f2);
    c.meshShaders = meshExtension && mesh.meshShader && mesh.taskShader;
    if (!c.meshShaders && !(f2.features.multiDrawIndirect && f2.features.drawIndirectFirstInstance))
      missing.push_back(std::string(VK_EXT_MESH_SHADER_EXTENSION_NAME) +
                        " (meshShader, taskShader) or multiDrawIndirect with drawIndirectFirstInstance");
    if (!v13.maintenance4) missing.push_back("maintenance4");
    if (!v13.dynamicRendering) missing.push_back("dynamicRendering");
    if (!v13.synchronization2) missing.push_back("synchronization2");
    if (!v12.bufferDeviceAddress) missing.push_back("bufferDeviceAddress");
    if (!f2.features.sampleRateShading) missing.push_back("sampleRateShading");
  }

  uint32_t qn = 0;
  vk.GetPhysicalDeviceQueueFamilyProperties(pd, &qn, nullptr);
  std::vector<VkQueueFamilyProperties> qs(qn);
  vk.GetPhysicalDeviceQueueFamilyProperties(pd, &qn, qs.data());
  bool found = false;
  for (uint32_t i = 0; i < qn; ++i) {
    if (qs[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      c.queueFamily = i;
      found = true;
      break;
    }
  }
  if (!found) missing.push_back("a graphics queue");
  for (size_t i = 0; i < missing.size(); ++i) c.missing += (i ? ", " : "") + missing[i];
  return c;
}

// ---- The steps of createContext (docs/CONTRIBUTING.md §13), in the order it runs them -------

// Opens libvulkan.so.1 and loads the global functions: dlopen-ed, not linked, so a machine
// without the loader gets an Error that says what to install instead of failing to start.
Status loadVulkanLoader(Context& ctx) {
  VulkanFunctions& vk = ctx.vk;
  ctx.loader = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);
  if (!ctx.loader)
    return Error{"cannot load the Vulkan loader libvulkan.so.1 (" + std::string(dlerror()) +
                 "); install Debian's libvulkan1 (scripts/setup.sh does)"};
  vk.GetInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(ctx.loader, "vkGetInstanceProcAddr"));
  if (!vk.GetInstanceProcAddr) return Error{"libvulkan.so.1 has no vkGetInstanceProcAddr"};
#define MT_VK_LOAD_GLOBAL(name) loadInto(vk.name, vk.GetInstanceProcAddr(VK_NULL_HANDLE, "vk" #name));
  MT_VK_GLOBAL_FUNCTIONS(MT_VK_LOAD_GLOBAL)
#undef MT_VK_LOAD_GLOBAL
  return Ok{};
}

// The layers and instance extensions to enable.
struct InstanceRequest {
  std::vector<const char*> layers;
  std::vector<const char*> extensions;
};

// The caller's instance extensions, plus the validation layer and debug utils when validation
// is asked for; an Error when the layer is not installed, since validation was asked for.
Expected<InstanceRequest> instanceRequest(const VulkanFunctions& vk, const ContextOptions& options) {
  InstanceRequest request{{}, options.instanceExtensions};
  if (options.validation) {
    uint32_t n = 0;
    vk.EnumerateInstanceLayerProperties(&n, nullptr);
    std::vector<VkLayerProperties> props(n);
    vk.EnumerateInstanceLayerProperties(&n, props.data());
    bool have = std::any_of(props.begin(), props.end(), [](const VkLayerProperties& p) {
      return std::strcmp(p.layerName, "VK_LAYER_KHRONOS_validation") == 0;
    });
    if (!have)
      return Error{"validation was asked for but VK_LAYER_KHRONOS_validation is not installed "
                   "(Debian package vulkan-validationlayers; scripts/setup.sh installs it)"};
    request.layers.push_back("VK_LAYER_KHRONOS_validation");
    request.extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  return request;
}

// The debug messenger's settings (warnings and errors of every type, into `log`): one struct,
// used both for the instance's own create/destroy and for the messenger itself.
VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                  VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = debugCallback;
  messengerInfo.pUserData = log;
  return messengerInfo;
}

// Creates the Vulkan 1.3 instance, loads the instance functions and, with validation, the
// debug messenger, so that every later step runs under the layer and reports into ctx.validation.
Status createInstanceAndMessenger(Context& ctx, const ContextOptions& options) {
  VulkanFunctions& vk = ctx.vk;
  Expected<InstanceRequest> request = instanceRequest(vk, options);
  if (!request) return Error{request.error()};
  if (options.validation) ctx.validation = std::make_unique<ValidationLog>();

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "meshtext";
  app.pEngineName = "meshtext";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messengerInfo = messengerCreateInfo(ctx.validation.get());

  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pNext = options.validation ? &messengerInfo : nullptr;  // also covers create/destroy
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = static_cast<uint32_t>(request->layers.size());
  ici.ppEnabledLayerNames = request->layers.data();
  ici.enabledExtensionCount = static_cast<uint32_t>(request->extensions.size());
  ici.ppEnabledExtensionNames = request->extensions.data();
  VkResult r = vk.CreateInstance(&ici, ctx.hostAllocator, &ctx.instance);
  if (r != VK_SUCCESS) return Error{std::string("vkCreateInstance failed: ") + vkResultName(r)};

#define MT_VK_LOAD_INSTANCE(name) loadInto(vk.name, vk.GetInstanceProcAddr(ctx.instance, "vk" #name));
  MT_VK_INSTANCE_FUNCTIONS(MT_VK_LOAD_INSTANCE)
#undef MT_VK_LOAD_INSTANCE
  if (options.validation)
    VK_CHECK(vk.CreateDebugUtilsMessengerEXT(ctx.instance, &messengerInfo, ctx.hostAllocator, &ctx.messenger));
  return Ok{};
}

// The part of a device name to look for: options.deviceName, else $MESHTEXT_DEVICE, so tests
// and tools can pick a device without a flag of their own; empty: any device.
std::string wantedDeviceName(const ContextOptions& options) {
  std::string wanted = options.deviceName;
  if (wanted.empty()) {
    if (const char* env = std::getenv("MESHTEXT_DEVICE")) wanted = env;
  }
  return wanted;
}

// Every physical device of the instance with what it lacks, so a failed choice can list them all.
std::vector<Candidate> inspectDevices(const VulkanFunctions& vk, VkInstance instance) {
  uint32_t count = 0;
  vk.EnumeratePhysicalDevices(instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vk.EnumeratePhysicalDevices(instance, &count, devices.data());
  std::vector<Candidate> candidates;
  for (VkPhysicalDevice pd : devices) candidates.push_back(inspect(vk, pd));
  return candidates;
}

// The first discrete GPU that fits and matches `wanted` (case-insensitive substring), else the
// first that does; null when none does.
const Candidate* chooseCandidate(const std::vector<Candidate>& candidates, const std::string& wanted) {
  const Candidate* chosen = nullptr;
  for (const Candidate& c : candidates) {
    if (!c.missing.empty()) continue;
    if (!wanted.empty() && lower(c.props.deviceName).find(lower(wanted)) == std::string::npos) continue;
    if (!chosen || (c.props.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU &&
                    chosen->props.deviceType != VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU))
      chosen = &c;
  }
  return chosen;
}

// The Error text when no device fits: the name asked for, and each device seen with what it
// lacks, so the user knows what to install or which name to pass.
std::string noDeviceFitsMessage(const std::vector<Candidate>& candidates, const std::string& wanted) {
  std::ostringstream msg;
  msg << "no Vulkan device fits meshtext";
  if (!wanted.empty()) msg << " with a name containing '" << wanted << "' (MESHTEXT_DEVICE or --device)";
  msg << ". Devices seen:";
  if (candidates.empty())
    msg << " none (is a Vulkan driver installed? Mesa >= 25 lavapipe comes from bookworm-backports)";
  for (const Candidate& c : candidates)
    msg << "\n  " << c.props.deviceName << ": " << (c.missing.empty() ? "fits" : "missing " + c.missing);
  return msg.str();
}

// Chooses the physical device (by options.deviceName or $MESHTEXT_DEVICE, discrete first) among
// those that have everything the text pipeline needs; an Error listing the devices seen if none.
Expected<Candidate> choosePhysicalDevice(const VulkanFunctions& vk, VkInstance instance,
                                         const ContextOptions& options) {
  std::vector<Candidate> candidates = inspectDevices(vk, instance);
  std::string wanted = wantedDeviceName(options);
  const Candidate* chosen = chooseCandidate(candidates, wanted);
  if (!chosen) return Error{noDeviceFitsMessage(candidates, wanted)};
  return *chosen;
}

// What createContext learns of the chosen device before creating it.
struct DeviceCapabilities {
  DeviceFeatures features;
  DeviceLimits limits;
  std::string driverName;  // VkPhysicalDeviceDriverProperties driverName + driverInfo
};

// Queries the optional features, the mesh-shader limits and the driver of the chosen device,
// and decides which optional features to turn on (DeviceFeatures), so the device is created
// with exactly those.
DeviceCapabilities queryCapabilities(const VulkanFunctions& vk, const Candidate& chosen,
                                     const ContextOptions& options) {
  VkPhysicalDeviceFragmentShaderBarycentricFeaturesKHR baryQ{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FRAGMENT_SHADER_BARYCENTRIC_FEATURES_KHR};
  const bool mesh = chosen.meshShaders && options.enableMeshShaders;
  VkPhysicalDeviceMeshShaderFeaturesEXT meshQ{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MESH_SHADER_FEATURES_EXT,
                                              chosen.barycentrics ? &baryQ : nullptr};
  VkPhysicalDeviceVulkan12Features v12Q{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                        mesh                  ? static_cast<void*>(&meshQ)
                                        : chosen.barycentrics ? &baryQ
                                                              : nullptr};
  VkPhysicalDeviceFeatures2 f2Q{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12Q};
  vk.GetPhysicalDeviceFeatures2(chosen.device, &f2Q);

  // Without the extension the mesh limits stay 0 (the struct is not chained).
  VkPhysicalDeviceMeshShaderPropertiesEXT meshProps{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MESH_SHADER_PROPERTIES_EXT};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES,
                                          mesh ? &meshProps : nullptr};
  VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &driver};
  vk.GetPhysicalDeviceProperties2(chosen.device, &p2);

  DeviceCapabilities caps;
  caps.driverName = std::string(driver.driverName) + " " + driver.driverInfo;
  caps.limits = detail::deviceLimits(meshProps, chosen.props.limits);

  uint32_t qn = 0;
  vk.GetPhysicalDeviceQueueFamilyProperties(chosen.device, &qn, nullptr);
  std::vector<VkQueueFamilyProperties> qs(qn);
  vk.GetPhysicalDeviceQueueFamilyProperties(chosen.device, &qn, qs.data());

  DeviceFeatures& F = caps.features;
  F.meshShader = mesh;
  F.taskShader = mesh;
  F.sampleRateShading = true;
  F.pipelineStatistics = f2Q.features.pipelineStatisticsQuery;
  F.meshShaderQueries = mesh && F.pipelineStatistics && meshQ.meshShaderQueries;
  F.barycentrics = options.enableBarycentrics && chosen.barycentrics && baryQ.fragmentShaderBarycentric;
  // The indirect vertex baseline (modules/text/src/gpu/indirect_renderer.cpp): one
  // vkCmdDrawIndexedIndirect with a command per character and firstInstance = character.
  F.multiDrawIndirect = f2Q.features.multiDrawIndirect && f2Q.features.drawIndirectFirstInstance;
  // The text system's indirect path draws a compacted command list with it (core in 1.2).
  F.drawIndirectCount = v12Q.drawIndirectCount;
  F.timestamps = qs[chosen.queueFamily].timestampValidBits > 0 && chosen.props.limits.timestampPeriod > 0;
  F.swapchain = options.swapchain;  // VK_KHR_swapchain is enabled on the device when asked for
  return caps;
}

// The device extensions: mesh shaders, barycentrics and the swapchain when turned on.
std::vector<const char*> deviceExtensionNames(const DeviceFeatures& F) {
  std::vector<const char*> deviceExtensions;
  if (F.meshShader) deviceExtensions.push_back(VK_EXT_MESH_SHADER_EXTENSION_NAME);
  if (F.barycentrics) deviceExtensions.push_back(VK_KHR_FRAGMENT_SHADER_BARYCENTRIC_EXTENSION_NAME);
  if (F.swapchain) deviceExtensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  return deviceExtensions;
}

// Creates the logical device with the required features and the optional ones of ctx.features,
// loads the device functions and gets the one queue; an Error naming the device on failure.
Status createDeviceAndQueue(Context& ctx) {
  VulkanFunctions& vk = ctx.vk;
  const DeviceFeatures& F = ctx.features;
  std::vector<const char*> deviceExtensions = deviceExtensionNames(F);

  VkPhysicalDeviceFragmentShaderBarycentricFeaturesKHR bary{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FRAGMENT_SHADER_BARYCENTRIC_FEATURES_KHR};
  bary.fragmentShaderBarycentric = VK_TRUE;
  VkPhysicalDeviceMeshShaderFeaturesEXT mesh{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MESH_SHADER_FEATURES_EXT,
                                             F.barycentrics ? &bary : nullptr};
  mesh.meshShader = VK_TRUE;
  mesh.taskShader = VK_TRUE;
  mesh.meshShaderQueries = F.meshShaderQueries ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                       F.meshShader     ? static_cast<void*>(&mesh)
                                       : F.barycentrics ? &bary
                                                        : nullptr};
  v13.maintenance4 = VK_TRUE;
  v13.dynamicRendering = VK_TRUE;
  v13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13};
  v12.bufferDeviceAddress = VK_TRUE;
  v12.drawIndirectCount = F.drawIndirectCount ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v12};
  f2.features.sampleRateShading = VK_TRUE;
  f2.features.pipelineStatisticsQuery = F.pipelineStatistics ? VK_TRUE : VK_FALSE;
  f2.features.multiDrawIndirect = F.multiDrawIndirect ? VK_TRUE : VK_FALSE;
  f2.features.drawIndirectFirstInstance = F.multiDrawIndirect ? VK_TRUE : VK_FALSE;

  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = ctx.queueFamily;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;

  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &f2};
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = static_cast<uint32_t>(deviceExtensions.size());
  dci.ppEnabledExtensionNames = deviceExtensions.data();
  VkResult r = vk.CreateDevice(ctx.physicalDevice, &dci, ctx.hostAllocator, &ctx.device);
  if (r != VK_SUCCESS)
    return Error{"vkCreateDevice failed on " + std::string(ctx.properties.deviceName) + ": " + vkResultName(r)};

  detail::loadDeviceFunctions(vk, ctx.device);
  vk.GetDeviceQueue(ctx.device, ctx.queueFamily, 0, &ctx.queue);
  return Ok{};
}

}  // namespace

namespace detail {

// The mesh-shader and core limits the engine sizes its work by, copied into DeviceLimits.
DeviceLimits deviceLimits(const VkPhysicalDeviceMeshShaderPropertiesEXT& meshProps, const VkPhysicalDeviceLimits& dl) {
  DeviceLimits L;
  L.maxTaskWorkGroupInvocations = meshProps.maxTaskWorkGroupInvocations;
  L.maxTaskWorkGroupTotalCount = meshProps.maxTaskWorkGroupTotalCount;
  L.maxTaskPayloadSize = meshProps.maxTaskPayloadSize;
  L.maxMeshWorkGroupInvocations = meshProps.maxMeshWorkGroupInvocations;
  L.maxMeshWorkGroupTotalCount = meshProps.maxMeshWorkGroupTotalCount;
  for (int i = 0; i < 3; ++i) {
    L.maxTaskWorkGroupCount[i] = meshProps.maxTaskWorkGroupCount[i];
    L.maxMeshWorkGroupCount[i] = meshProps.maxMeshWorkGroupCount[i];
  }
  L.maxMeshOutputVertices = meshProps.maxMeshOutputVertices;
  L.maxMeshOutputPrimitives = meshProps.maxMeshOutputPrimitives;
  L.maxPreferredTaskWorkGroupInvocations = meshProps.maxPreferredTaskWorkGroupInvocations;
  L.maxPreferredMeshWorkGroupInvocations = meshProps.maxPreferredMeshWorkGroupInvocations;
  L.prefersLocalInvocationVertexOutput = meshProps.prefersLocalInvocationVertexOutput;
  L.prefersLocalInvocationPrimitiveOutput = meshProps.prefersLocalInvocationPrimitiveOutput;
  L.colorSampleCounts = dl.framebufferColorSampleCounts & dl.framebufferDepthSampleCounts;
  L.timestampPeriodNs = dl.timestampPeriod;
  L.maxStorageBufferRange = dl.maxStorageBufferRange;
  L.maxPushConstantsSize = dl.maxPushConstantsSize;
  L.standardSampleLocations = dl.standardSampleLocations;
  L.maxDrawIndirectCount = dl.maxDrawIndirectCount;
  return L;
}

// One loader per MT_VK_DEVICE_FUNCTIONS entry, in the list's order: a table, because as
// statements its 86 loads would make one function over readability-function-size's 80.
using DeviceLoader = void (*)(VulkanFunctions&, VkDevice);
#define MT_VK_LOAD_DEVICE(name) \
  [](VulkanFunctions& vk, VkDevice device) { loadInto(vk.name, vk.GetDeviceProcAddr(device, "vk" #name)); },
constexpr DeviceLoader kDeviceLoaders[] = {MT_VK_DEVICE_FUNCTIONS(MT_VK_LOAD_DEVICE)};
#undef MT_VK_LOAD_DEVICE

// Loads the device-level functions of `device` into the table, past the loader's dispatch.
void loadDeviceFunctions(VulkanFunctions& vk, VkDevice device) {
  for (DeviceLoader load : kDeviceLoaders) load(vk, device);
}

// The command pool for one-shot uploads (transient, resettable), on the queue's family.
VkCommandPool createTransientPool(const VulkanFunctions& vk, VkDevice device, uint32_t queueFamily,
                                  const VkAllocationCallbacks* hostAllocator) {
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT | VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = queueFamily;
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vk.CreateCommandPool(device, &pci, hostAllocator, &pool));
  return pool;
}

}  // namespace detail

Expected<std::unique_ptr<Context>> createContext(const ContextOptions& options) {
  auto ctx = std::make_unique<Context>();
  ctx->memoryAllocator = options.memoryAllocator;
  ctx->hostAllocator = options.hostAllocator;
  ctx->memoryCounters = std::make_shared<detail::MemoryCounters>();

  // Loader, then instance (+ validation layer and messenger). A failure here returns at once.
  if (Status loaded = loadVulkanLoader(*ctx); !loaded) return Error{loaded.error()};
  if (Status instance = createInstanceAndMessenger(*ctx, options); !instance) return Error{instance.error()};

  // Physical device. From here a failure releases what the steps before created.
  Expected<Candidate> chosen = choosePhysicalDevice(ctx->vk, ctx->instance, options);
  if (!chosen) {
    destroyContext(*ctx);
    return Error{chosen.error()};
  }
  ctx->physicalDevice = chosen->device;
  ctx->properties = chosen->props;
  ctx->queueFamily = chosen->queueFamily;
  ctx->vk.GetPhysicalDeviceMemoryProperties(ctx->physicalDevice, &ctx->memory);

  // Query optional features and properties.
  DeviceCapabilities caps = queryCapabilities(ctx->vk, *chosen, options);
  ctx->features = caps.features;
  ctx->limits = caps.limits;
  ctx->driverName = std::move(caps.driverName);

  // Logical device and queue, then the pool for one-shot uploads.
  if (Status device = createDeviceAndQueue(*ctx); !device) {
    destroyContext(*ctx);
    return Error{device.error()};
  }
  ctx->transientPool = detail::createTransientPool(ctx->vk, ctx->device, ctx->queueFamily, ctx->hostAllocator);
  return ctx;
}

void waitIdleForTeardown(const Context& ctx) {
  if (ctx.device) ctx.vk.DeviceWaitIdle(ctx.device);  // result ignored: a lost device answers at once
}

void destroyContext(Context& ctx) {
  VulkanFunctions& vk = ctx.vk;
  if (ctx.external) {  // the engine's instance and device: only meshtext's pool goes
    if (ctx.device && ctx.transientPool) {
      waitIdleForTeardown(ctx);
      vk.DestroyCommandPool(ctx.device, ctx.transientPool, ctx.hostAllocator);
    }
    ctx.transientPool = VK_NULL_HANDLE;
    ctx.device = VK_NULL_HANDLE;
    ctx.instance = VK_NULL_HANDLE;
    return;
  }
  if (ctx.device) {
    waitIdleForTeardown(ctx);
    if (ctx.transientPool) vk.DestroyCommandPool(ctx.device, ctx.transientPool, ctx.hostAllocator);
    vk.DestroyDevice(ctx.device, ctx.hostAllocator);
  }
  if (ctx.messenger) vk.DestroyDebugUtilsMessengerEXT(ctx.instance, ctx.messenger, ctx.hostAllocator);
  if (ctx.instance) vk.DestroyInstance(ctx.instance, ctx.hostAllocator);
  if (ctx.loader) dlclose(ctx.loader);
  ctx.transientPool = VK_NULL_HANDLE;
  ctx.device = VK_NULL_HANDLE;
  ctx.messenger = VK_NULL_HANDLE;
  ctx.instance = VK_NULL_HANDLE;
  ctx.loader = nullptr;
}

std::string describeDevice(const Context& ctx) {
  const DeviceLimits& L = ctx.limits;
  const DeviceFeatures& F = ctx.features;
  auto counts = [](VkSampleCountFlags flags) {
    std::string s;
    for (uint32_t bit = 1; bit <= 64; bit <<= 1)
      if (flags & bit) s += (s.empty() ? "" : " ") + std::to_string(bit);
    return s;
  };
  const uint32_t v = ctx.properties.apiVersion;
  std::ostringstream o;
  o << "device: " << ctx.properties.deviceName << "\n"
    << "driver: " << ctx.driverName << "\n"
    << "vulkan: " << VK_API_VERSION_MAJOR(v) << "." << VK_API_VERSION_MINOR(v) << "." << VK_API_VERSION_PATCH(v) << "\n"
    << "type: "
    << (ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU     ? "discrete"
        : ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU            ? "cpu"
        : ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? "integrated"
                                                                              : "other")
    << "\n"
    << "task: maxWorkGroupInvocations=" << L.maxTaskWorkGroupInvocations << " maxWorkGroupCount=("
    << L.maxTaskWorkGroupCount[0] << "," << L.maxTaskWorkGroupCount[1] << "," << L.maxTaskWorkGroupCount[2]
    << ") maxWorkGroupTotalCount=" << L.maxTaskWorkGroupTotalCount << " maxPayloadSize=" << L.maxTaskPayloadSize
    << " preferredInvocations=" << L.maxPreferredTaskWorkGroupInvocations << "\n"
    << "mesh: maxWorkGroupInvocations=" << L.maxMeshWorkGroupInvocations << " maxWorkGroupCount=("
    << L.maxMeshWorkGroupCount[0] << "," << L.maxMeshWorkGroupCount[1] << "," << L.maxMeshWorkGroupCount[2]
    << ") maxWorkGroupTotalCount=" << L.maxMeshWorkGroupTotalCount << " maxOutputVertices=" << L.maxMeshOutputVertices
    << " maxOutputPrimitives=" << L.maxMeshOutputPrimitives
    << " preferredInvocations=" << L.maxPreferredMeshWorkGroupInvocations
    << " prefersLocalInvocationVertexOutput=" << L.prefersLocalInvocationVertexOutput
    << " prefersLocalInvocationPrimitiveOutput=" << L.prefersLocalInvocationPrimitiveOutput << "\n"
    << "mesh shaders: " << (F.meshShader ? "yes" : "no") << "\n"
    << "barycentrics: " << (F.barycentrics ? "yes" : "no") << "\n"
    << "draw indirect count: " << (F.drawIndirectCount ? "yes" : "no") << "\n"
    << "sample counts: " << counts(L.colorSampleCounts) << (L.standardSampleLocations ? " (standard locations)" : "")
    << "\n"
    << "pipeline statistics: " << (F.pipelineStatistics ? "yes" : "no")
    << " (mesh-shader queries: " << (F.meshShaderQueries ? "yes" : "no") << ")\n"
    << "timestamps: " << (F.timestamps ? "yes" : "no") << " period=" << L.timestampPeriodNs << " ns\n"
    << "maxStorageBufferRange: " << L.maxStorageBufferRange << "\n";
  return o.str();
}

const char* vkResultName(VkResult result) {
  switch (result) {
#define MT_CASE(x) \
  case x: return #x;
    MT_CASE(VK_SUCCESS)
    MT_CASE(VK_NOT_READY)
    MT_CASE(VK_TIMEOUT)
    MT_CASE(VK_EVENT_SET)
    MT_CASE(VK_EVENT_RESET)
    MT_CASE(VK_INCOMPLETE)
    MT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    MT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    MT_CASE(VK_ERROR_INITIALIZATION_FAILED)
    MT_CASE(VK_ERROR_DEVICE_LOST)
    MT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    MT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    MT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    MT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    MT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    MT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    MT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    MT_CASE(VK_ERROR_FRAGMENTED_POOL)
    MT_CASE(VK_ERROR_UNKNOWN)
    MT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    MT_CASE(VK_ERROR_SURFACE_LOST_KHR)
    MT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    MT_CASE(VK_SUBOPTIMAL_KHR)
    MT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef MT_CASE
    default: return "VK_RESULT_UNKNOWN";
  }
}

void deviceCallFailed(const Context& ctx, const char* call, VkResult result, const char* file, int line,
                      const std::string& doing) {
  if (result == VK_ERROR_DEVICE_LOST && ctx.deviceLost.empty())
    ctx.deviceLost = vkFailureMessage(call, result, file, line, doing);
  vkCheckFailed(call, result, file, line, doing);
}

void deviceLostError(const Context& ctx, const char* cannot) {
  throw VulkanError(VK_ERROR_DEVICE_LOST, std::string("the Vulkan device was lost, cannot ") + cannot +
                                              " (first failure: " + ctx.deviceLost + ")");
}

bool isRuntimeFailure(VkResult result) {
  return result == VK_ERROR_DEVICE_LOST || result == VK_ERROR_OUT_OF_DEVICE_MEMORY ||
         result == VK_ERROR_OUT_OF_HOST_MEMORY || result == VK_ERROR_MEMORY_MAP_FAILED;
}

std::string vkFailureMessage(const char* call, VkResult result, const char* file, int line, const std::string& doing) {
  // "ctx.vk.QueueSubmit(ctx.queue, ...)" -> "vkQueueSubmit".
  std::string name(call, std::strcspn(call, "("));
  const size_t dot = name.rfind('.');
  if (dot != std::string::npos) name = "vk" + name.substr(dot + 1);
  const char* base = std::strrchr(file, '/');
  std::string m = name + " failed: " + vkResultName(result);
  if (!doing.empty()) m += " while " + doing;
  return m + " (" + (base ? base + 1 : file) + ":" + std::to_string(line) + ")";
}

void vkCheckFailed(const char* call, VkResult result, const char* file, int line, const std::string& doing) {
  if (isRuntimeFailure(result)) throw VulkanError(result, vkFailureMessage(call, result, file, line, doing));
  std::fprintf(stderr, "meshtext: Vulkan call failed: %s returned %s (%d) at %s:%d\n", call, vkResultName(result),
               static_cast<int>(result), file, line);
  std::fflush(stderr);
  std::abort();
}

}  // namespace meshtext
