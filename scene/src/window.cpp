// GLFW window, Vulkan surface and swapchain, input for the orbit camera (meshtext/window.h).
//
// Synchronisation (Vulkan spec, "Synchronization and Cache Control"; the swapchain
// semaphore scheme of the Khronos "Swapchain semaphore reuse" guide): one acquire semaphore
// per frame slot — free again once the slot's fence has signalled, which beginFrame waits
// for — and one render-done semaphore per swapchain image, free again once that image is
// acquired anew.
#include "meshtext/window.h"

#include <algorithm>
#include <cassert>
#include <string>

#define GLFW_INCLUDE_NONE  // vulkan.h (VK_NO_PROTOTYPES) is already in: glfwCreateWindowSurface is declared
#include <GLFW/glfw3.h>

namespace meshtext {

namespace {

std::string g_glfwError;  // last GLFW error, for messages

void onGlfwError(int code, const char* text) { g_glfwError = "GLFW error " + std::to_string(code) + ": " + text; }

Window& owner(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

void onCursor(GLFWwindow* w, double x, double y) {
  Window& win = owner(w);
  if (win.dragging) {
    win.pending.dragPixelsX += float(x - win.cursorX);
    win.pending.dragPixelsY += float(y - win.cursorY);
  }
  win.cursorX = x;
  win.cursorY = y;
}
void onButton(GLFWwindow* w, int button, int action, int) {
  if (button == GLFW_MOUSE_BUTTON_LEFT) owner(w).dragging = action == GLFW_PRESS;
}
void onScroll(GLFWwindow* w, double, double dy) { owner(w).pending.scrollSteps += float(dy); }
void onResize(GLFWwindow* w, int, int) { owner(w).rebuild = true; }

VkSemaphore createSemaphore(const Context& ctx) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s;
  VK_CHECK(ctx.vk.CreateSemaphore(ctx.device, &info, ctx.hostAllocator, &s));
  return s;
}

void destroySemaphores(const Context& ctx, std::vector<VkSemaphore>& list) {
  for (VkSemaphore s : list) ctx.vk.DestroySemaphore(ctx.device, s, ctx.hostAllocator);
  list.clear();
}

// (Re)creates the swapchain for the current framebuffer size. False while minimised.
bool buildSwapchain(const Context& ctx, Window& w) {
  const VulkanFunctions& vk = ctx.vk;
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vk.GetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physicalDevice, w.surface, &caps));
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == 0xFFFFFFFFu) {  // the surface takes the swapchain's size
    const VkExtent2D fb = framebufferSize(w);
    extent.width = std::clamp(fb.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(fb.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) return false;

  uint32_t n = 0;
  VK_CHECK(vk.GetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, w.surface, &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  VK_CHECK(vk.GetPhysicalDeviceSurfaceFormatsKHR(ctx.physicalDevice, w.surface, &n, formats.data()));
  // UNORM, so the blit copies the render target's bytes unchanged (an SRGB swapchain would
  // re-encode them and the window would no longer match the headless capture).
  VkSurfaceFormatKHR chosen = formats[0];
  for (VkFormat want : {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM})
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) chosen = f;

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = w.surface;
  info.minImageCount = caps.maxImageCount ? std::min(caps.minImageCount + 1, caps.maxImageCount)
                                          : caps.minImageCount + 1;
  info.imageFormat = chosen.format;
  info.imageColorSpace = chosen.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;  // written by the blit only
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always offered (spec: "Surface Queries")
  info.clipped = VK_TRUE;
  info.oldSwapchain = w.swapchain.swapchain;
  VkSwapchainKHR created;
  VK_CHECK(vk.CreateSwapchainKHR(ctx.device, &info, ctx.hostAllocator, &created));
  if (w.swapchain.swapchain) vk.DestroySwapchainKHR(ctx.device, w.swapchain.swapchain, ctx.hostAllocator);
  destroySemaphores(ctx, w.swapchain.renderDone);

  Swapchain& s = w.swapchain;
  s.swapchain = created;
  s.format = chosen.format;
  s.extent = extent;
  VK_CHECK(vk.GetSwapchainImagesKHR(ctx.device, created, &n, nullptr));
  s.images.resize(n);
  VK_CHECK(vk.GetSwapchainImagesKHR(ctx.device, created, &n, s.images.data()));
  for (uint32_t i = 0; i < n; ++i) s.renderDone.push_back(createSemaphore(ctx));
  return true;
}

}  // namespace

Expected<std::vector<const char*>> initWindowSystem() {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit())
    return Error{"cannot open a window: " + (g_glfwError.empty() ? "glfwInit failed" : g_glfwError) +
                 " (is DISPLAY set? under CI run Xvfb)"};
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    return Error{"GLFW finds no Vulkan loader (libvulkan.so.1)"};
  }
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  if (!names) {
    glfwTerminate();
    return Error{"GLFW knows no Vulkan surface extension for this display: " + g_glfwError};
  }
  return std::vector<const char*>(names, names + n);  // GLFW owns the strings until glfwTerminate
}

void shutdownWindowSystem() { glfwTerminate(); }

Expected<std::unique_ptr<Window>> createWindow(const Context& ctx, const WindowDesc& desc, uint32_t framesInFlight) {
  if (!ctx.features.swapchain) return Error{"the context was created without ContextOptions::swapchain"};
  auto w = std::make_unique<Window>();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, desc.resizable ? GLFW_TRUE : GLFW_FALSE);
  w->handle = glfwCreateWindow(int(desc.width), int(desc.height), desc.title.c_str(), nullptr, nullptr);
  if (!w->handle)
    return Error{"cannot create a " + std::to_string(desc.width) + "x" + std::to_string(desc.height) +
                 " window: " + g_glfwError};
  glfwSetWindowUserPointer(w->handle, w.get());
  glfwSetCursorPosCallback(w->handle, onCursor);
  glfwSetMouseButtonCallback(w->handle, onButton);
  glfwSetScrollCallback(w->handle, onScroll);
  glfwSetFramebufferSizeCallback(w->handle, onResize);
  glfwGetCursorPos(w->handle, &w->cursorX, &w->cursorY);

  const VkResult r = glfwCreateWindowSurface(ctx.instance, w->handle, nullptr, &w->surface);
  if (r != VK_SUCCESS) {
    destroyWindow(ctx, *w);
    return Error{std::string("glfwCreateWindowSurface failed: ") + vkResultName(r) + " " + g_glfwError};
  }
  VkBool32 supported = VK_FALSE;
  VK_CHECK(ctx.vk.GetPhysicalDeviceSurfaceSupportKHR(ctx.physicalDevice, ctx.queueFamily, w->surface, &supported));
  if (!supported) {
    destroyWindow(ctx, *w);
    return Error{std::string(ctx.properties.deviceName) + " cannot present to this window from its graphics queue"};
  }
  buildSwapchain(ctx, *w);
  for (uint32_t i = 0; i < framesInFlight; ++i) w->acquired.push_back(createSemaphore(ctx));
  return w;
}

void destroyWindow(const Context& ctx, Window& w) {
  if (ctx.device) ctx.vk.DeviceWaitIdle(ctx.device);
  destroySemaphores(ctx, w.acquired);
  destroySemaphores(ctx, w.swapchain.renderDone);
  if (w.swapchain.swapchain) ctx.vk.DestroySwapchainKHR(ctx.device, w.swapchain.swapchain, ctx.hostAllocator);
  if (w.surface) ctx.vk.DestroySurfaceKHR(ctx.instance, w.surface, nullptr);
  if (w.handle) glfwDestroyWindow(w.handle);
  w.swapchain = Swapchain{};
  w.surface = VK_NULL_HANDLE;
  w.handle = nullptr;
}

WindowInput pollWindow(Window& w) {
  glfwPollEvents();
  WindowInput in;
  in.orbit = w.pending;
  w.pending = OrbitInput{};
  auto down = [&](int a, int b) {
    return glfwGetKey(w.handle, a) == GLFW_PRESS || glfwGetKey(w.handle, b) == GLFW_PRESS;
  };
  in.orbit.left = down(GLFW_KEY_LEFT, GLFW_KEY_A);
  in.orbit.right = down(GLFW_KEY_RIGHT, GLFW_KEY_D);
  in.orbit.up = down(GLFW_KEY_UP, GLFW_KEY_W);
  in.orbit.down = down(GLFW_KEY_DOWN, GLFW_KEY_S);
  in.orbit.zoomIn = down(GLFW_KEY_EQUAL, GLFW_KEY_E) || glfwGetKey(w.handle, GLFW_KEY_KP_ADD) == GLFW_PRESS;
  in.orbit.zoomOut = down(GLFW_KEY_MINUS, GLFW_KEY_Q) || glfwGetKey(w.handle, GLFW_KEY_KP_SUBTRACT) == GLFW_PRESS;
  in.closeRequested = glfwWindowShouldClose(w.handle) || glfwGetKey(w.handle, GLFW_KEY_ESCAPE) == GLFW_PRESS;
  return in;
}

VkExtent2D framebufferSize(const Window& w) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(w.handle, &width, &height);
  return VkExtent2D{uint32_t(std::max(width, 0)), uint32_t(std::max(height, 0))};
}

void setWindowSize(Window& w, uint32_t width, uint32_t height) { glfwSetWindowSize(w.handle, int(width), int(height)); }

bool acquireWindowImage(const Context& ctx, Window& w, const FrameRing& ring, const Frame& frame) {
  w.imageIndex = UINT32_MAX;
  w.acquiredSlot = uint32_t(&frame - ring.frames.data());
  assert(w.acquiredSlot < w.acquired.size() && "createWindow's framesInFlight must match the ring's");
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (w.rebuild || !w.swapchain.swapchain) {
      ctx.vk.DeviceWaitIdle(ctx.device);  // the old images may still be in use
      if (!buildSwapchain(ctx, w)) return false;
      w.rebuild = false;
    }
    const VkResult r = ctx.vk.AcquireNextImageKHR(ctx.device, w.swapchain.swapchain, UINT64_MAX,
                                                  w.acquired[w.acquiredSlot], VK_NULL_HANDLE, &w.imageIndex);
    if (r == VK_SUCCESS || r == VK_SUBOPTIMAL_KHR) {
      if (r == VK_SUBOPTIMAL_KHR) w.rebuild = true;  // present this one, rebuild next frame
      return true;
    }
    w.imageIndex = UINT32_MAX;
    if (r != VK_ERROR_OUT_OF_DATE_KHR) VK_CHECK(r);
    w.rebuild = true;
  }
  return false;
}

void recordPresentCopy(const Context& ctx, VkCommandBuffer cmd, Window& w, RenderTarget& target) {
  if (w.imageIndex == UINT32_MAX) return;
  imageBarrier(ctx, cmd, target.resolve, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
               VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  // The swapchain image is wholly overwritten: its old contents are discarded (UNDEFINED).
  // Its stage is the one the acquire semaphore is waited at (SubmitSemaphores::waitStage).
  Image image;
  image.image = w.swapchain.images[w.imageIndex];
  image.format = w.swapchain.format;
  imageBarrier(ctx, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT, 0,
               VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int32_t(target.desc.width), int32_t(target.desc.height), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {int32_t(w.swapchain.extent.width), int32_t(w.swapchain.extent.height), 1};
  ctx.vk.CmdBlitImage(cmd, target.resolve.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  // To the presentation engine: the semaphore signal orders it, no destination stage needed.
  imageBarrier(ctx, cmd, image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_BLIT_BIT,
               VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
}

void presentFrame(const Context& ctx, FrameRing& ring, Frame& frame, Window& w) {
  if (w.imageIndex == UINT32_MAX) {
    submitFrame(ctx, ring, frame);
    return;
  }
  SubmitSemaphores sem;
  sem.wait = w.acquired[w.acquiredSlot];
  sem.waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  sem.signal = w.swapchain.renderDone[w.imageIndex];
  submitFrame(ctx, ring, frame, sem);

  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &sem.signal;
  info.swapchainCount = 1;
  info.pSwapchains = &w.swapchain.swapchain;
  info.pImageIndices = &w.imageIndex;
  const VkResult r = ctx.vk.QueuePresentKHR(ctx.queue, &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) w.rebuild = true;
  else VK_CHECK(r);
  w.imageIndex = UINT32_MAX;
}

}  // namespace meshtext
