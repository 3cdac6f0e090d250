// Bring your own Vulkan (engine.h, "Bring your own Vulkan"; text_system.h, "Several views, and
// recording into the engine's own command buffers"): an engine's instance, device, queue,
// command buffers, images and per-frame ring, all made here with raw Vulkan calls (libvulkan
// linked, none of meshtext's engine helpers), drive the whole text system: glyph uploads
// recorded before the engine's vkCmdBeginRendering, the draw inside it, the engine's fence.
// The image must match what the convenient path (Context, Frame, recordTextSystem) renders of
// the same components. And a device made without what meshtext needs gets an Error naming it.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "meshtext/text.h"
#include "support/chunk_allocator.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 160, kH = 64;
constexpr VkFormat kColor = VK_FORMAT_R8G8B8A8_UNORM, kDepth = VK_FORMAT_D32_SFLOAT;

#define RAW_CHECK(call) ASSERT_EQ((call), VK_SUCCESS) << #call

VKAPI_ATTR VkBool32 VKAPI_CALL countMessages(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  if (severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    ++*static_cast<uint32_t*>(user);
    ADD_FAILURE() << "validation: " << data->pMessage;
  }
  return VK_FALSE;
}

// The engine: what a game engine has made before meshtext is linked in.
struct Engine {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  uint32_t messages = 0;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  uint32_t family = UINT32_MAX;
  std::vector<VkDevice> devices;
};

bool hasExtension(VkPhysicalDevice pd, const char* name) {
  uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> e(n);
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, e.data());
  for (const auto& x : e)
    if (std::strcmp(x.extensionName, name) == 0) return true;
  return false;
}

void createEngine(Engine& e) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* ext = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  mi.pfnUserCallback = countMessages;
  mi.pUserData = &e.messages;
  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, &mi};
  ici.pApplicationInfo = &app;
  ici.enabledLayerCount = 1;
  ici.ppEnabledLayerNames = &layer;
  ici.enabledExtensionCount = 1;
  ici.ppEnabledExtensionNames = &ext;
  RAW_CHECK(vkCreateInstance(&ici, nullptr, &e.instance));
  auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(e.instance, "vkCreateDebugUtilsMessengerEXT"));
  RAW_CHECK(createMessenger(e.instance, &mi, nullptr, &e.messenger));
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(e.instance, &n, nullptr);
  std::vector<VkPhysicalDevice> pds(n);
  vkEnumeratePhysicalDevices(e.instance, &n, pds.data());
  for (VkPhysicalDevice pd : pds)
    if (hasExtension(pd, VK_EXT_MESH_SHADER_EXTENSION_NAME)) {
      e.physical = pd;
      break;
    }
  ASSERT_TRUE(e.physical) << "no device with VK_EXT_mesh_shader";
  uint32_t qn = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(e.physical, &qn, nullptr);
  std::vector<VkQueueFamilyProperties> qs(qn);
  vkGetPhysicalDeviceQueueFamilyProperties(e.physical, &qn, qs.data());
  for (uint32_t i = 0; i < qn && e.family == UINT32_MAX; ++i)
    if (qs[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) e.family = i;
  ASSERT_NE(e.family, UINT32_MAX);
}

void destroyEngine(Engine& e) {
  for (VkDevice d : e.devices) vkDestroyDevice(d, nullptr);
  auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(e.instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (e.messenger) destroyMessenger(e.instance, e.messenger, nullptr);
  if (e.instance) vkDestroyInstance(e.instance, nullptr);
}

// The engine's device features, chained as the engine chose (no sampleRateShading: meshtext
// must not need it for analytic anti-aliasing).
struct DeviceRequest {
  VkPhysicalDeviceMeshShaderFeaturesEXT mesh{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MESH_SHADER_FEATURES_EXT};
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  std::vector<const char*> extensions;
  float priority = 1;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  DeviceRequest(uint32_t family, bool meshShader, bool bufferDeviceAddress, bool meshExtension,
                bool dynamicRendering = true) {
    mesh.meshShader = mesh.taskShader = meshShader;
    v13.pNext = &mesh;
    v13.dynamicRendering = dynamicRendering;
    v13.synchronization2 = v13.maintenance4 = VK_TRUE;
    v12.pNext = &v13;
    v12.bufferDeviceAddress = bufferDeviceAddress;
    f2.pNext = &v12;
    if (meshExtension) extensions.push_back(VK_EXT_MESH_SHADER_EXTENSION_NAME);
    queue.queueFamilyIndex = family;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    info.pNext = &f2;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
  }
};

ExternalVulkan external(const Engine& e, VkDevice device, const VkDeviceCreateInfo& info) {
  ExternalVulkan x;
  x.instance = e.instance;
  x.instanceApiVersion = VK_API_VERSION_1_3;
  x.physicalDevice = e.physical;
  x.device = device;
  vkGetDeviceQueue(device, e.family, 0, &x.queue);
  x.queueFamily = e.family;
  x.getInstanceProcAddr = vkGetInstanceProcAddr;
  x.getDeviceProcAddr = vkGetDeviceProcAddr;
  x.deviceInfo = &info;
  return x;
}

uint32_t memoryType(VkPhysicalDevice pd, uint32_t bits, VkMemoryPropertyFlags want) {
  VkPhysicalDeviceMemoryProperties m;
  vkGetPhysicalDeviceMemoryProperties(pd, &m);
  for (uint32_t i = 0; i < m.memoryTypeCount; ++i)
    if ((bits & (1u << i)) && (m.memoryTypes[i].propertyFlags & want) == want) return i;
  return 0;
}

// The engine's resources for one frame: images, readback, its own per-frame ring buffer.
struct EngineFrame {
  VkDevice device = VK_NULL_HANDLE;
  VkImage color = VK_NULL_HANDLE, depth = VK_NULL_HANDLE;
  VkImageView colorView = VK_NULL_HANDLE, depthView = VK_NULL_HANDLE;
  VkBuffer readback = VK_NULL_HANDLE, ring = VK_NULL_HANDLE;
  std::vector<VkDeviceMemory> memory;
  void* readbackData = nullptr;
  uint8_t* ringData = nullptr;
  VkDeviceAddress ringAddress = 0;
  VkDeviceSize ringUsed = 0, ringSize = 4 << 20;
  std::vector<Buffer> retired;  // meshtext's, destroyed after the fence
  size_t retiredTotal = 0;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  // An engine that draws in render passes instead of dynamic rendering.
  VkRenderPass renderPass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
};

VkDeviceMemory bindMemory(EngineFrame& f, VkPhysicalDevice pd, VkMemoryRequirements req, VkMemoryPropertyFlags want,
                          bool address) {
  VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, address ? &flags : nullptr};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = memoryType(pd, req.memoryTypeBits, want);
  VkDeviceMemory m = VK_NULL_HANDLE;
  vkAllocateMemory(f.device, &ai, nullptr, &m);
  f.memory.push_back(m);
  return m;
}

void makeImage(EngineFrame& f, VkPhysicalDevice pd, VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect,
               VkImage& image, VkImageView& view) {
  VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ii.imageType = VK_IMAGE_TYPE_2D;
  ii.format = format;
  ii.extent = {kW, kH, 1};
  ii.mipLevels = ii.arrayLayers = 1;
  ii.samples = VK_SAMPLE_COUNT_1_BIT;
  ii.usage = usage;
  vkCreateImage(f.device, &ii, nullptr, &image);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(f.device, image, &req);
  vkBindImageMemory(f.device, image, bindMemory(f, pd, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, false), 0);
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = image;
  vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vi.format = format;
  vi.subresourceRange = {aspect, 0, 1, 0, 1};
  vkCreateImageView(f.device, &vi, nullptr, &view);
}

VkBuffer makeBuffer(EngineFrame& f, VkPhysicalDevice pd, VkDeviceSize size, VkBufferUsageFlags usage, void** mapped) {
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = size;
  bi.usage = usage;
  VkBuffer b = VK_NULL_HANDLE;
  vkCreateBuffer(f.device, &bi, nullptr, &b);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(f.device, b, &req);
  const bool address = usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  VkDeviceMemory m =
      bindMemory(f, pd, req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT, address);
  vkBindBufferMemory(f.device, b, m, 0);
  vkMapMemory(f.device, m, 0, VK_WHOLE_SIZE, 0, mapped);
  return b;
}

void createFrame(EngineFrame& f, VkDevice device, VkPhysicalDevice pd, uint32_t family) {
  f.device = device;
  makeImage(f, pd, kColor, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
            VK_IMAGE_ASPECT_COLOR_BIT, f.color, f.colorView);
  makeImage(f, pd, kDepth, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT, f.depth,
            f.depthView);
  f.readback = makeBuffer(f, pd, kW * kH * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, &f.readbackData);
  void* ring = nullptr;
  f.ring = makeBuffer(f, pd, f.ringSize,
                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                          VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                      &ring);
  f.ringData = static_cast<uint8_t*>(ring);
  VkBufferDeviceAddressInfo ai{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
  ai.buffer = f.ring;
  f.ringAddress = vkGetBufferDeviceAddress(device, &ai);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = family;
  vkCreateCommandPool(device, &pci, nullptr, &f.pool);
  VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cai.commandPool = f.pool;
  cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cai.commandBufferCount = 1;
  vkAllocateCommandBuffers(device, &cai, &f.cmd);
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  vkCreateFence(device, &fi, nullptr, &f.fence);
}

// The render pass: colour cleared and stored (left ready to copy out), depth cleared.
void createRenderPass(EngineFrame& f) {
  VkAttachmentDescription a[2] = {};
  a[0].format = kColor;
  a[0].samples = VK_SAMPLE_COUNT_1_BIT;
  a[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  a[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  a[0].stencilLoadOp = a[1].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  a[0].stencilStoreOp = a[1].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  a[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  a[1].format = kDepth;
  a[1].samples = VK_SAMPLE_COUNT_1_BIT;
  a[1].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  a[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  a[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = 1;
  sub.pColorAttachments = &color;
  sub.pDepthStencilAttachment = &depth;
  // The copy out waits for the subpass's colour writes.
  VkSubpassDependency after{};
  after.srcSubpass = 0;
  after.dstSubpass = VK_SUBPASS_EXTERNAL;
  after.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  after.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  after.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  after.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpi.attachmentCount = 2;
  rpi.pAttachments = a;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &sub;
  rpi.dependencyCount = 1;
  rpi.pDependencies = &after;
  vkCreateRenderPass(f.device, &rpi, nullptr, &f.renderPass);
  const VkImageView views[2] = {f.colorView, f.depthView};
  VkFramebufferCreateInfo fbi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fbi.renderPass = f.renderPass;
  fbi.attachmentCount = 2;
  fbi.pAttachments = views;
  fbi.width = kW;
  fbi.height = kH;
  fbi.layers = 1;
  vkCreateFramebuffer(f.device, &fbi, nullptr, &f.framebuffer);
}

void destroyFrame(EngineFrame& f, const Context& ctx) {
  for (Buffer& b : f.retired) destroyBuffer(ctx, b);
  if (f.framebuffer) vkDestroyFramebuffer(f.device, f.framebuffer, nullptr);
  if (f.renderPass) vkDestroyRenderPass(f.device, f.renderPass, nullptr);
  vkDestroyFence(f.device, f.fence, nullptr);
  vkDestroyCommandPool(f.device, f.pool, nullptr);
  vkDestroyImageView(f.device, f.colorView, nullptr);
  vkDestroyImageView(f.device, f.depthView, nullptr);
  vkDestroyImage(f.device, f.color, nullptr);
  vkDestroyImage(f.device, f.depth, nullptr);
  vkDestroyBuffer(f.device, f.readback, nullptr);
  vkDestroyBuffer(f.device, f.ring, nullptr);
  for (VkDeviceMemory m : f.memory) vkFreeMemory(f.device, m, nullptr);
}

// The engine's ring as meshtext's FrameUpload: a bump allocator over one mapped buffer.
UploadSlice ringAllocate(void* user, VkDeviceSize bytes, VkDeviceSize alignment) {
  auto& f = *static_cast<EngineFrame*>(user);
  const VkDeviceSize offset = (f.ringUsed + alignment - 1) / alignment * alignment;
  if (offset + bytes > f.ringSize) throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "the engine's ring is full");
  f.ringUsed = offset + bytes;
  return UploadSlice{f.ringData + offset, f.ringAddress + offset, f.ring, offset};
}
void ringRetire(void* user, const Buffer& buffer) {
  auto& f = *static_cast<EngineFrame*>(user);
  f.retired.push_back(buffer);
  f.retiredTotal++;
}

void barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from, VkImageLayout to,
             VkPipelineStageFlags2 src, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dst, VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = src;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dst;
  b.dstAccessMask = dstAccess;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

// The engine's render pass begins (its clear values, viewport and scissor as below).
void beginEngineRenderPass(EngineFrame& f) {
  VkClearValue clear[2] = {};
  clear[0].color = {{0.1f, 0.2f, 0.3f, 1.0f}};
  clear[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  bi.renderPass = f.renderPass;
  bi.framebuffer = f.framebuffer;
  bi.renderArea = {{0, 0}, {kW, kH}};
  bi.clearValueCount = 2;
  bi.pClearValues = clear;
  vkCmdBeginRenderPass(f.cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
}

// The engine's pass begins: layouts, clear, viewport and scissor.
void beginEnginePass(EngineFrame& f) {
  const VkViewport viewport{0, 0, float(kW), float(kH), 0, 1};
  const VkRect2D scissor{{0, 0}, {kW, kH}};
  if (f.renderPass) {
    beginEngineRenderPass(f);
    vkCmdSetViewport(f.cmd, 0, 1, &viewport);
    vkCmdSetScissor(f.cmd, 0, 1, &scissor);
    return;
  }
  constexpr VkPipelineStageFlags2 kDepthStages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                                 VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  barrier(f.cmd, f.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  barrier(f.cmd, f.depth, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
          VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
          kDepthStages, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = f.colorView;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.clearValue.color = {{0.1f, 0.2f, 0.3f, 1.0f}};
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = f.depthView;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {kW, kH}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &color;
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(f.cmd, &ri);
  vkCmdSetViewport(f.cmd, 0, 1, &viewport);
  vkCmdSetScissor(f.cmd, 0, 1, &scissor);
}

void endEnginePass(EngineFrame& f) {
  if (f.renderPass) vkCmdEndRenderPass(f.cmd);  // leaves the colour image in TRANSFER_SRC_OPTIMAL
  else vkCmdEndRendering(f.cmd);
}

// After the pass: the image copied out to be read back.
void recordCopyOut(EngineFrame& f) {
  if (!f.renderPass)
    barrier(f.cmd, f.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {kW, kH, 1};
  vkCmdCopyImageToBuffer(f.cmd, f.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, f.readback, 1, &region);
}

// One engine frame: the text prepared, its uploads before the pass, its draw inside, the
// engine's submit and fence. The lines between the markers are README.md's "Existing Vulkan"
// example (tests/check_readme_snippet.sh).
std::vector<uint8_t> engineFrame(EngineFrame& f, const Context& ctx, VkQueue queue, TextSystem& sys, Registry& registry,
                                 const TextView& view) {
  vkResetCommandBuffer(f.cmd, 0);
  f.ringUsed = 0;
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &f.cmd;
  // readme external_frame: begin
  prepareText(ctx, sys, registry, view);  // CPU work only: no queue, no commands
  vkBeginCommandBuffer(f.cmd, &begin);
  // Before the pass: glyph uploads (copies, barriers) and the frame's characters and runs,
  // into the engine's own per-frame ring (or FrameUpload{&arena} for meshtext's).
  recordTextUploads(ctx, f.cmd, FrameUpload{nullptr, ringAllocate, ringRetire, &f}, sys);
  beginEnginePass(f);  // the engine's vkCmdBeginRendering (or render pass), viewport, scissor
  // ... the engine's draws ...
  recordTextDraw(ctx, f.cmd, sys);  // exactly one draw (per view: recordTextDraw(ctx, cmd, sys, v))
  endEnginePass(f);
  recordCopyOut(f);  // the engine's next passes
  vkEndCommandBuffer(f.cmd);
  vkQueueSubmit(queue, 1, &submit, f.fence);  // the engine's queue and fence
  // readme external_frame: end
  vkWaitForFences(f.device, 1, &f.fence, VK_TRUE, UINT64_MAX);
  vkResetFences(f.device, 1, &f.fence);
  for (Buffer& b : f.retired) destroyBuffer(ctx, b);  // the frame is done: meshtext's old tables go
  f.retired.clear();
  const auto* p = static_cast<const uint8_t*>(f.readbackData);
  return std::vector<uint8_t>(p, p + kW * kH * 4);
}

// The components: HUD text (translucent, so overlaps would show) and a world label.
Entity addComponents(Registry& registry, FontId font, const std::string& hud) {
  const Entity hudEntity = createEntity(registry);
  Text& t = add<Text>(registry, hudEntity);
  t.utf8 = hud;
  t.font = font;
  t.sizePx = 18;
  t.positionPx[0] = 4, t.positionPx[1] = 4;
  t.color[3] = 0.8f;
  const Entity e = createEntity(registry);
  add<Transform>(registry, e).translation = glm::vec3(0.5f, 0, 0);
  Label3D& l = add<Label3D>(registry, e);
  l.utf8 = "Town Hall";
  l.font = font;
  l.size = 16;
  l.color[0] = 1, l.color[1] = 0.8f, l.color[2] = 0.2f;
  updateTransforms(registry);
  return hudEntity;
}

TextView cameraView() {
  TextView v;
  v.width = kW, v.height = kH;
  v.cameraPosition = glm::vec3(0, 0.5f, 4);
  v.view = glm::lookAt(v.cameraPosition, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  v.projection = perspectiveVulkan(0.8f, float(kW) / float(kH), 0.1f, 100.0f);
  return v;
}

const TextPipelineDesc kDesc{.colorFormat = kColor,
                             .depthFormat = kDepth,
                             .samples = VK_SAMPLE_COUNT_1_BIT,
                             .antiAliasing = AntiAliasing::Analytic};
const std::string kFirst = "Hello", kSecond = "Score 42: quick brown fox jumps; LAZY DOG!";

// The same two frames through meshtext's own Context, Frame and recordTextSystem.
std::vector<uint8_t> convenientImage(Context& ctx) {
  auto target = createRenderTarget(ctx, RenderTargetDesc{kW, kH, VK_SAMPLE_COUNT_1_BIT, kColor, kDepth});
  EXPECT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(ctx, *target); });
  FrameRing ring = createFrameRing(ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(ctx, ring); });
  Expected<TextSystemPtr> sys = createTextSystem(ctx, kDesc);
  EXPECT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(ctx, **sys); });
  Expected<FontId> font = addSystemFont(**sys, fonts::kDejaVuSans);
  EXPECT_TRUE(font) << font.error();
  Registry registry;
  const Entity hudText = addComponents(registry, *font, kFirst);
  const TextView camera = cameraView();
  CapturedFrame frame;
  for (const std::string& hud : {kFirst, kSecond}) {
    get<Text>(registry, hudText).utf8 = hud;
    prepareText(ctx, **sys, registry, camera);
    frame = captureFrame(
        ctx, ring, *target, [&](Frame& f) { recordTextSystem(ctx, f, **sys, camera); },
        ClearValues{{0.1f, 0.2f, 0.3f, 1.0f}, 1.0f});
  }
  return frame.rgba;
}

// Each test: the engine's instance (its own validation messenger), devices made by addDevice.
class ExternalVulkanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    createEngine(engine);
    ASSERT_TRUE(engine.physical);
  }
  void TearDown() override {
    EXPECT_EQ(engine.messages, 0u) << "validation messages on the engine's instance";
    destroyEngine(engine);
  }
  VkDevice addDevice(const DeviceRequest& request) {
    VkDevice device = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateDevice(engine.physical, &request.info, nullptr, &device), VK_SUCCESS);
    if (device) engine.devices.push_back(device);
    return device;
  }
  // The convenient path's image, on meshtext's own validated context.
  std::vector<uint8_t> expectedImage() {
    Context* own = context();
    return own ? convenientImage(*own) : std::vector<uint8_t>{};
  }
  Engine engine;
};

TEST_F(ExternalVulkanTest, EngineDeviceAndCommandBuffersDrawWhatTheConvenientPathDraws) {
  const std::vector<uint8_t> expected = expectedImage();
  DeviceRequest request(engine.family, true, true, true);
  VkDevice device = addDevice(request);
  ASSERT_TRUE(device);
  VkQueue queue = VK_NULL_HANDLE;
  vkGetDeviceQueue(device, engine.family, 0, &queue);
  // readme external_setup: begin
  ExternalVulkan vulkan;
  vulkan.instance = engine.instance;
  vulkan.instanceApiVersion = VK_API_VERSION_1_3;  // the instance's VkApplicationInfo::apiVersion
  vulkan.physicalDevice = engine.physical;
  vulkan.device = device;
  vulkan.queue = queue;
  vulkan.queueFamily = engine.family;
  vulkan.getInstanceProcAddr = vkGetInstanceProcAddr;  // the engine's loader
  vulkan.getDeviceProcAddr = vkGetDeviceProcAddr;
  vulkan.deviceInfo = &request.info;  // what the device was created with: checked here
  Expected<std::unique_ptr<Context>> ctx = wrapContext(vulkan);
  ASSERT_TRUE(ctx) << ctx.error();  // names every missing feature and extension
  // The target's formats and samples, the depth convention; glyph uploads in the engine's
  // command buffers, so meshtext never submits while frames run.
  Expected<TextSystemPtr> sys =
      createTextSystem(**ctx, kDesc, TextSystemOptions{.glyphUploads = GlyphUploads::InCommandBuffer});
  ASSERT_TRUE(sys) << sys.error();
  // readme external_setup: end
  auto ctxGuard = atScopeExit([&] { destroyContext(**ctx); });
  auto sysGuard = atScopeExit([&] { destroyTextSystem(**ctx, **sys); });
  EXPECT_FALSE((*ctx)->features.sampleRateShading);
  // What the engine did not enable is named, not crashed on.
  Expected<TextSystemPtr> shading = createTextSystem(
      **ctx, TextPipelineDesc{.samples = VK_SAMPLE_COUNT_1_BIT, .antiAliasing = AntiAliasing::SampleShading});
  ASSERT_FALSE(shading);
  EXPECT_NE(shading.error().find("sampleRateShading"), std::string::npos) << shading.error();

  Expected<FontId> font = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(font) << font.error();
  EngineFrame frame;
  createFrame(frame, device, engine.physical, engine.family);
  auto frameGuard = atScopeExit([&] { destroyFrame(frame, **ctx); });
  Registry registry;
  const Entity hudText = addComponents(registry, *font, kFirst);
  const TextView camera = cameraView();
  std::vector<uint8_t> image;
  // The second frame's new glyphs outgrow the first frame's tables: growth copied in the
  // engine's command buffer, the old buffers handed to its ring.
  for (const std::string& hud : {kFirst, kSecond}) {
    get<Text>(registry, hudText).utf8 = hud;
    image = engineFrame(frame, **ctx, queue, **sys, registry, camera);
    EXPECT_GT(textStats(**sys).glyphsBuiltThisFrame, 0u);
  }
  EXPECT_GT(frame.retiredTotal, 0u) << "no glyph table grew in the engine's command buffer";
  EXPECT_EQ(textStats(**sys).draws, 1u);
  ASSERT_EQ(image.size(), expected.size());
  size_t differing = 0, inked = 0;
  for (size_t i = 0; i < image.size(); ++i) differing += image[i] != expected[i];
  for (size_t i = 0; i < image.size(); i += 4) inked += expected[i] > 60;
  EXPECT_GT(inked, 200u) << "the reference shows too little text to compare";
  EXPECT_EQ(differing, 0u) << "bytes differing from the convenient path's image";
  if (differing) {
    (void)writePng(outputDir() + "/external_vulkan.png", ImageRGBA8{kW, kH, image});
    (void)writePng(outputDir() + "/external_vulkan_expected.png", ImageRGBA8{kW, kH, expected});
  }
}

// An engine that draws in a VkRenderPass, never enabled dynamic rendering, and allocates the
// device memory itself.
TEST_F(ExternalVulkanTest, InsideTheEnginesRenderPass) {
  const std::vector<uint8_t> expected = expectedImage();
  DeviceRequest request(engine.family, true, true, true, false);
  VkDevice device = addDevice(request);
  ASSERT_TRUE(device);
  // The engine's own device-memory allocator: every block back once meshtext is gone.
  ChunkAllocator engineMemory;
  auto memoryCheck = atScopeExit([&] {
    EXPECT_GT(engineMemory.allocations, 0u);
    EXPECT_GT(engineMemory.shared, 0u);
    EXPECT_EQ(engineMemory.liveChunks(), 0u) << "blocks meshtext did not give back";
  });
  ExternalVulkan vulkan = external(engine, device, request.info);
  vulkan.memoryAllocator = &engineMemory;
  Expected<std::unique_ptr<Context>> ctx = wrapContext(vulkan);
  ASSERT_TRUE(ctx) << ctx.error();
  auto ctxGuard = atScopeExit([&] { destroyContext(**ctx); });
  EngineFrame frame;
  createFrame(frame, device, engine.physical, engine.family);
  auto frameGuard = atScopeExit([&] { destroyFrame(frame, **ctx); });
  createRenderPass(frame);
  Expected<TextSystemPtr> refused = createTextSystem(**ctx, kDesc);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("dynamicRendering"), std::string::npos) << refused.error();
  TextPipelineDesc desc = kDesc;
  desc.renderPass = frame.renderPass;
  Expected<TextSystemPtr> sys =
      createTextSystem(**ctx, desc, TextSystemOptions{.glyphUploads = GlyphUploads::InCommandBuffer});
  ASSERT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(**ctx, **sys); });
  Expected<FontId> font = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(font) << font.error();
  Registry registry;
  const Entity hudText = addComponents(registry, *font, kFirst);
  std::vector<uint8_t> image;
  for (const std::string& hud : {kFirst, kSecond}) {
    get<Text>(registry, hudText).utf8 = hud;
    image = engineFrame(frame, **ctx, (*ctx)->queue, **sys, registry, cameraView());
  }
  ASSERT_EQ(image.size(), expected.size());
  size_t differing = 0;
  for (size_t i = 0; i < image.size(); ++i) differing += image[i] != expected[i];
  EXPECT_EQ(differing, 0u) << "bytes differing from the convenient path's image";
}

TEST_F(ExternalVulkanTest, MissingFeaturesAndExtensionsAreNamed) {
  // The extension is enabled, its features and buffer device address are not.
  DeviceRequest noFeatures(engine.family, false, false, true);
  VkDevice device = addDevice(noFeatures);
  ASSERT_TRUE(device);
  Expected<std::unique_ptr<Context>> ctx = wrapContext(external(engine, device, noFeatures.info));
  ASSERT_FALSE(ctx);
  for (const char* name : {"meshShader", "taskShader", "bufferDeviceAddress"})
    EXPECT_NE(ctx.error().find(name), std::string::npos) << name << " not in: " << ctx.error();
  EXPECT_EQ(ctx.error().find("synchronization2"), std::string::npos) << ctx.error();
  // No VK_EXT_mesh_shader at all: the extension and the entry point it brings.
  DeviceRequest noExtension(engine.family, false, true, false);
  device = addDevice(noExtension);
  ASSERT_TRUE(device);
  ctx = wrapContext(external(engine, device, noExtension.info));
  ASSERT_FALSE(ctx);
  for (const char* name : {VK_EXT_MESH_SHADER_EXTENSION_NAME, "vkCmdDrawMeshTasksEXT"})
    EXPECT_NE(ctx.error().find(name), std::string::npos) << name << " not in: " << ctx.error();
  // A field left empty is named too.
  ExternalVulkan empty;
  ctx = wrapContext(empty);
  ASSERT_FALSE(ctx);
  EXPECT_NE(ctx.error().find("deviceInfo"), std::string::npos) << ctx.error();
}

}  // namespace
}  // namespace meshtext::test
