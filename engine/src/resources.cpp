// Buffers, images, one-shot submissions and offscreen render targets.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "context_steps.h"
#include "meshtext/engine.h"

namespace meshtext {

uint32_t findMemoryType(const Context& ctx, uint32_t typeBits, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred) {
  const VkPhysicalDeviceMemoryProperties& m = ctx.memory;
  for (uint32_t pass = 0; pass < 2; ++pass) {
    VkMemoryPropertyFlags want = pass == 0 ? required | preferred : required;
    for (uint32_t i = 0; i < m.memoryTypeCount; ++i)
      if ((typeBits & (1u << i)) && (m.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  vkCheckFailed("findMemoryType (no memory type fits)", VK_ERROR_OUT_OF_DEVICE_MEMORY, __FILE__, __LINE__);
}

MemoryStats memoryStats(const Context& ctx) {
  MemoryStats s;
  if (const detail::MemoryCounters* c = ctx.memoryCounters.get()) {
    s.liveBytes = c->liveBytes.load();
    s.peakBytes = c->peakBytes.load();
    s.allocations = c->allocations.load();
    s.frees = c->frees.load();
  }
  return s;
}

namespace {

// "4.0 MiB", for messages.
std::string sizeText(VkDeviceSize bytes) {
  char text[32];
  if (bytes >= (1u << 20)) std::snprintf(text, sizeof text, "%.1f MiB", double(bytes) / (1 << 20));
  else if (bytes >= 1024) std::snprintf(text, sizeof text, "%.1f KiB", double(bytes) / 1024);
  else std::snprintf(text, sizeof text, "%llu bytes", (unsigned long long)bytes);
  return text;
}

// meshtext's own allocator: one vkAllocateMemory per resource, mapped whole.
MemoryBlock ownAllocate(const Context& ctx, const MemoryRequest& r) {
  VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, r.deviceAddress ? &flags : nullptr};
  info.allocationSize = r.requirements.size;
  info.memoryTypeIndex = findMemoryType(ctx, r.requirements.memoryTypeBits, r.required, r.preferred);
  MemoryBlock b;
  b.size = r.requirements.size;
  b.flags = ctx.memory.memoryTypes[info.memoryTypeIndex].propertyFlags;
  VK_CHECK_CTX(ctx, ctx.vk.AllocateMemory(ctx.device, &info, ctx.hostAllocator, &b.memory),
               "allocating " + sizeText(b.size) + " for " + r.purpose);
  if (r.mapped) {
    VkResult mr = ctx.vk.MapMemory(ctx.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped);
    if (mr != VK_SUCCESS) {
      ctx.vk.FreeMemory(ctx.device, b.memory, ctx.hostAllocator);
      VK_CHECK_CTX(ctx, mr, std::string("mapping the memory of ") + r.purpose);
    }
  }
  return b;
}

void ownFree(const Context& ctx, const MemoryBlock& b) {
  if (b.memory) ctx.vk.FreeMemory(ctx.device, b.memory, ctx.hostAllocator);  // unmaps too
}

// The context's allocator, checked: a block that breaks the request is an error naming it.
MemoryBlock allocate(const Context& ctx, MemoryRequest r) {
  if (r.mapped) {
    const VkDeviceSize atom = ctx.properties.limits.nonCoherentAtomSize;
    r.requirements.alignment = std::max(r.requirements.alignment, atom);
    r.requirements.size = detail::alignUp(r.requirements.size, atom);
  }
  MemoryBlock b = ctx.memoryAllocator ? ctx.memoryAllocator->allocate(ctx, r) : ownAllocate(ctx, r);
  const char* broken = nullptr;
  if (!b.memory) broken = "no memory";
  else if (b.size < r.requirements.size) broken = "a block smaller than the request";
  else if (r.requirements.alignment > 1 && b.offset % r.requirements.alignment) broken = "a misaligned block";
  else if ((b.flags & r.required) != r.required) broken = "memory without the required properties";
  else if (r.mapped && !b.mapped) broken = "an unmapped block for a mapped request";
  if (broken) {
    if (b.memory && ctx.memoryAllocator) ctx.memoryAllocator->free(ctx, b);
    throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "the memory allocator returned " + std::string(broken) + " for " +
                                                         r.purpose + " (" + sizeText(r.requirements.size) + ")");
  }
  if (detail::MemoryCounters* c = ctx.memoryCounters.get()) {
    const uint64_t live = c->liveBytes += b.size;
    uint64_t peak = c->peakBytes.load();
    while (live > peak && !c->peakBytes.compare_exchange_weak(peak, live)) {}
    ++c->allocations;
  }
  return b;
}

void release(const Context& ctx, MemoryBlock& b) {
  if (!b.memory) return;
  if (detail::MemoryCounters* c = ctx.memoryCounters.get()) {
    c->liveBytes -= b.size;
    ++c->frees;
  }
  if (ctx.memoryAllocator) ctx.memoryAllocator->free(ctx, b);
  else ownFree(ctx, b);
  b = MemoryBlock{};
}

// Memory, binding, mapping and address of a created buffer.
void fillBuffer(const Context& ctx, Buffer& b, VkBufferUsageFlags usage, MemoryUse use, const char* purpose) {
  const VulkanFunctions& vk = ctx.vk;
  MemoryRequest r;
  vk.GetBufferMemoryRequirements(ctx.device, b.buffer, &r.requirements);
  switch (use) {
    case MemoryUse::DeviceLocal: r.preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
    case MemoryUse::Upload:
      r.required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::Readback:
      r.required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
      r.preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  r.deviceAddress = (usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) != 0;
  r.mapped = use != MemoryUse::DeviceLocal;
  r.purpose = purpose;
  b.memory = allocate(ctx, r);
  VK_CHECK_CTX(ctx, vk.BindBufferMemory(ctx.device, b.buffer, b.memory.memory, b.memory.offset),
               std::string("binding memory for ") + purpose);
  b.coherent = (b.memory.flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
  b.mapped = b.memory.mapped;
  if (r.deviceAddress) {
    VkBufferDeviceAddressInfo ai{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    ai.buffer = b.buffer;
    b.address = vk.GetBufferDeviceAddress(ctx.device, &ai);
  }
}

// The memory range of bytes [offset, offset + size) of a mapped buffer, widened to whole
// non-coherent atoms inside its block (MemoryRequest::requirements).
VkMappedMemoryRange mappedRange(const Context& ctx, const Buffer& b, VkDeviceSize offset, VkDeviceSize size) {
  const VkDeviceSize atom = std::max<VkDeviceSize>(ctx.properties.limits.nonCoherentAtomSize, 1);
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = b.memory.memory;
  const VkDeviceSize limit = b.memory.size / atom * atom;  // >= the request, rounded to atoms
  const VkDeviceSize end = size == VK_WHOLE_SIZE ? limit : std::min(offset + size, limit);
  const VkDeviceSize begin = std::min(offset / atom * atom, limit);
  range.offset = b.memory.offset + begin;
  range.size = std::min(detail::alignUp(end, atom), limit) - begin;
  return range;
}

}  // namespace

Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
                    const char* purpose) {
  const VulkanFunctions& vk = ctx.vk;
  Buffer b;
  b.size = size;
  if (use == MemoryUse::DeviceLocal) usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK_CTX(ctx, vk.CreateBuffer(ctx.device, &info, ctx.hostAllocator, &b.buffer),
               "creating a buffer of " + sizeText(size) + " for " + purpose);
  try {
    fillBuffer(ctx, b, usage, use, purpose);
  } catch (...) {
    destroyBuffer(ctx, b);  // nothing stays allocated
    throw;
  }
  return b;
}

Buffer createBufferWithData(const Context& ctx, const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage) {
  Buffer b = createBuffer(ctx, bytes < 16 ? 16 : bytes, usage, MemoryUse::DeviceLocal);
  try {
    uploadToBuffer(ctx, b, 0, data, bytes);
  } catch (...) {
    destroyBuffer(ctx, b);
    throw;
  }
  return b;
}

void destroyBuffer(const Context& ctx, Buffer& b) {
  if (b.buffer) ctx.vk.DestroyBuffer(ctx.device, b.buffer, ctx.hostAllocator);
  release(ctx, b.memory);
  b = Buffer{};
}

void flushBuffer(const Context& ctx, const Buffer& b, VkDeviceSize offset, VkDeviceSize size) {
  if (b.coherent) return;
  const VkMappedMemoryRange range = mappedRange(ctx, b, offset, size);
  if (range.size == 0) return;
  VK_CHECK(ctx.vk.FlushMappedMemoryRanges(ctx.device, 1, &range));
}

void invalidateBuffer(const Context& ctx, const Buffer& b) {
  if (b.coherent) return;
  const VkMappedMemoryRange range = mappedRange(ctx, b, 0, VK_WHOLE_SIZE);
  VK_CHECK(ctx.vk.InvalidateMappedMemoryRanges(ctx.device, 1, &range));
}

VkCommandBuffer beginOneShot(const Context& ctx) {
  throwIfDeviceLost(ctx, "record a one-shot command buffer");
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = ctx.transientPool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd;
  VK_CHECK_CTX(ctx, ctx.vk.AllocateCommandBuffers(ctx.device, &ai, &cmd), "beginning a one-shot command buffer");
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  const VkResult r = ctx.vk.BeginCommandBuffer(cmd, &bi);
  if (r < 0) ctx.vk.FreeCommandBuffers(ctx.device, ctx.transientPool, 1, &cmd);
  VK_CHECK_CTX(ctx, r, "beginning a one-shot command buffer");
  return cmd;
}

void endOneShot(const Context& ctx, VkCommandBuffer cmd) {
  // The fence and the command buffer are released whatever fails (a failed submission is
  // never waited for; a failed wait means the device is lost and will not run it).
  VkFence fence = VK_NULL_HANDLE;
  auto release = [&] {
    if (fence) ctx.vk.DestroyFence(ctx.device, fence, ctx.hostAllocator);
    ctx.vk.FreeCommandBuffers(ctx.device, ctx.transientPool, 1, &cmd);
  };
  try {
    throwIfDeviceLost(ctx, "submit a one-shot command buffer");
    VK_CHECK_CTX(ctx, ctx.vk.EndCommandBuffer(cmd), "ending a one-shot command buffer");
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK_CTX(ctx, ctx.vk.CreateFence(ctx.device, &fi, ctx.hostAllocator, &fence), "creating a one-shot fence");
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    VK_CHECK_CTX(ctx, ctx.vk.QueueSubmit(ctx.queue, 1, &si, fence), "submitting a one-shot upload or copy");
    VK_CHECK_CTX(ctx, ctx.vk.WaitForFences(ctx.device, 1, &fence, VK_TRUE, UINT64_MAX),
                 "waiting for a one-shot upload or copy");
  } catch (...) {
    release();
    throw;
  }
  release();
}

void uploadToBuffer(const Context& ctx, const Buffer& dst, VkDeviceSize dstOffset, const void* data,
                    VkDeviceSize size) {
  if (size == 0) return;
  Buffer staging = createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload, "a staging buffer");
  struct Release {  // the staging buffer goes whatever fails
    const Context& ctx;
    Buffer& b;
    ~Release() { destroyBuffer(ctx, b); }
  } release{ctx, staging};
  std::memcpy(staging.mapped, data, size);
  flushBuffer(ctx, staging, 0, VK_WHOLE_SIZE);
  submitOneShot(ctx, [&](VkCommandBuffer cmd) {
    VkBufferCopy copy{0, dstOffset, size};
    ctx.vk.CmdCopyBuffer(cmd, staging.buffer, dst.buffer, 1, &copy);
    memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  });
}

void memoryBarrier(const Context& ctx, VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  mb.srcStageMask = srcStage;
  mb.srcAccessMask = srcAccess;
  mb.dstStageMask = dstStage;
  mb.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &mb;
  ctx.vk.CmdPipelineBarrier2(cmd, &dep);
}

// ---- images ---------------------------------------------------------------------------------

Image createImage(const Context& ctx, uint32_t w, uint32_t h, VkFormat format, VkSampleCountFlagBits samples,
                  VkImageUsageFlags usage, VkImageAspectFlags aspect) {
  const VulkanFunctions& vk = ctx.vk;
  Image img;
  img.format = format;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {w, h, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK_CTX(ctx, vk.CreateImage(ctx.device, &info, ctx.hostAllocator, &img.image),
               "creating a " + std::to_string(w) + "x" + std::to_string(h) + " image");
  VkMemoryRequirements req;
  vk.GetImageMemoryRequirements(ctx.device, img.image, &req);
  img.bytes = req.size;
  try {
    MemoryRequest r;
    r.requirements = req;
    r.preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    r.image = true;
    r.purpose = "an image";
    img.memory = allocate(ctx, r);
    VK_CHECK_CTX(ctx, vk.BindImageMemory(ctx.device, img.image, img.memory.memory, img.memory.offset),
                 "binding memory for an image");
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = img.image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = format;
    vi.subresourceRange = {aspect, 0, 1, 0, 1};
    VK_CHECK_CTX(ctx, vk.CreateImageView(ctx.device, &vi, ctx.hostAllocator, &img.view), "creating an image view");
  } catch (...) {
    destroyImage(ctx, img);  // nothing stays allocated
    throw;
  }
  return img;
}

void destroyImage(const Context& ctx, Image& img) {
  if (img.view) ctx.vk.DestroyImageView(ctx.device, img.view, ctx.hostAllocator);
  if (img.image) ctx.vk.DestroyImage(ctx.device, img.image, ctx.hostAllocator);
  release(ctx, img.memory);
  img = Image{};
}

void imageBarrier(const Context& ctx, VkCommandBuffer cmd, Image& image, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, VkImageAspectFlags aspect) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  b.oldLayout = image.layout;
  b.newLayout = newLayout;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image.image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  ctx.vk.CmdPipelineBarrier2(cmd, &dep);
  image.layout = newLayout;
}

namespace {
// The images and readback buffer of t.desc (createRenderTarget checked it).
void fillRenderTarget(const Context& ctx, RenderTarget& t) {
  const RenderTargetDesc& desc = t.desc;
  const VkImageUsageFlags resolveUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (desc.samples != VK_SAMPLE_COUNT_1_BIT)
    t.color = createImage(ctx, desc.width, desc.height, desc.colorFormat, desc.samples,
                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                          VK_IMAGE_ASPECT_COLOR_BIT);
  t.resolve = createImage(ctx, desc.width, desc.height, desc.colorFormat, VK_SAMPLE_COUNT_1_BIT, resolveUsage,
                          VK_IMAGE_ASPECT_COLOR_BIT);
  if (desc.depthFormat != VK_FORMAT_UNDEFINED)
    t.depth = createImage(ctx, desc.width, desc.height, desc.depthFormat, desc.samples,
                          VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  t.readback = createBuffer(ctx, VkDeviceSize(desc.width) * desc.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            MemoryUse::Readback, "the render target's readback buffer");
}
}  // namespace

Expected<RenderTarget> createRenderTarget(const Context& ctx, const RenderTargetDesc& desc) {
  if (desc.width == 0 || desc.height == 0)
    return Error{"render target size must be positive, got " + std::to_string(desc.width) + "x" +
                 std::to_string(desc.height)};
  if (!(ctx.limits.colorSampleCounts & desc.samples)) {
    std::string offered;
    for (uint32_t bit = 1; bit <= 64; bit <<= 1)
      if (ctx.limits.colorSampleCounts & bit) offered += (offered.empty() ? "" : ", ") + std::to_string(bit);
    return Error{"MSAA " + std::to_string(desc.samples) + "x is not offered by " + ctx.properties.deviceName +
                 " (sample counts: " + offered + ")"};
  }
  RenderTarget t;
  t.desc = desc;
  try {
    fillRenderTarget(ctx, t);
  } catch (...) {
    destroyRenderTarget(ctx, t);  // what was created so far
    throw;
  }
  return t;
}

void destroyRenderTarget(const Context& ctx, RenderTarget& t) {
  destroyImage(ctx, t.color);
  destroyImage(ctx, t.resolve);
  destroyImage(ctx, t.depth);
  destroyBuffer(ctx, t.readback);
}

void beginRendering(const Context& ctx, VkCommandBuffer cmd, RenderTarget& t, const ClearValues& clear) {
  const bool msaa = t.desc.samples != VK_SAMPLE_COUNT_1_BIT;
  const VkPipelineStageFlags2 colorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  const VkAccessFlags2 colorAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
  // Contents are cleared, so the old layout is discarded (UNDEFINED -> attachment).
  if (msaa) {
    t.color.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    imageBarrier(ctx, cmd, t.color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, colorStage, 0, colorStage, colorAccess);
  }
  t.resolve.layout = VK_IMAGE_LAYOUT_UNDEFINED;
  // Waits for earlier reads of the resolve image: the readback copy, and the blit into a
  // swapchain image (window.cpp) of the previous frame.
  imageBarrier(ctx, cmd, t.resolve, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
               VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT | colorStage, 0, colorStage, colorAccess);
  if (t.depth.image) {
    const VkPipelineStageFlags2 depthStages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                              VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    t.depth.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    imageBarrier(ctx, cmd, t.depth, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depthStages,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, depthStages,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                 VK_IMAGE_ASPECT_DEPTH_BIT);
  }

  VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = msaa ? t.color.view : t.resolve.view;
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  std::memcpy(color.clearValue.color.float32, clear.color, sizeof(clear.color));
  if (msaa) {
    color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
    color.resolveImageView = t.resolve.view;
    color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = t.depth.view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {clear.depth, 0};

  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {t.desc.width, t.desc.height}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &color;
  ri.pDepthAttachment = t.depth.image ? &depth : nullptr;
  ctx.vk.CmdBeginRendering(cmd, &ri);
  setViewportScissor(ctx, cmd, t.desc.width, t.desc.height);
}

void endRendering(const Context& ctx, VkCommandBuffer cmd, RenderTarget&) { ctx.vk.CmdEndRendering(cmd); }

void recordReadback(const Context& ctx, VkCommandBuffer cmd, RenderTarget& t) {
  imageBarrier(ctx, cmd, t.resolve, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {t.desc.width, t.desc.height, 1};
  ctx.vk.CmdCopyImageToBuffer(cmd, t.resolve.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.readback.buffer, 1,
                              &region);
  memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
}

std::vector<uint8_t> readPixels(const Context& ctx, const RenderTarget& t) {
  invalidateBuffer(ctx, t.readback);
  const auto* p = static_cast<const uint8_t*>(t.readback.mapped);
  return std::vector<uint8_t>(p, p + size_t(t.desc.width) * t.desc.height * 4);
}

void setViewportScissor(const Context& ctx, VkCommandBuffer cmd, uint32_t width, uint32_t height) {
  VkViewport vp{0, 0, float(width), float(height), 0, 1};
  VkRect2D sc{{0, 0}, {width, height}};
  ctx.vk.CmdSetViewport(cmd, 0, 1, &vp);
  ctx.vk.CmdSetScissor(cmd, 0, 1, &sc);
}

}  // namespace meshtext

namespace meshtext {

std::span<const float[2]> standardSampleLocations(VkSampleCountFlagBits samples) {
  static const float s1[1][2] = {{0.5f, 0.5f}};
  static const float s2[2][2] = {{0.75f, 0.75f}, {0.25f, 0.25f}};
  static const float s4[4][2] = {{0.375f, 0.125f}, {0.875f, 0.375f}, {0.125f, 0.625f}, {0.625f, 0.875f}};
  static const float s8[8][2] = {{0.5625f, 0.3125f}, {0.4375f, 0.6875f}, {0.8125f, 0.5625f}, {0.3125f, 0.1875f},
                                 {0.1875f, 0.8125f}, {0.0625f, 0.4375f}, {0.6875f, 0.9375f}, {0.9375f, 0.0625f}};
  static const float s16[16][2] = {{0.5625f, 0.5625f}, {0.4375f, 0.3125f}, {0.3125f, 0.625f},  {0.75f, 0.4375f},
                                   {0.1875f, 0.375f},  {0.625f, 0.8125f},  {0.8125f, 0.6875f}, {0.6875f, 0.1875f},
                                   {0.375f, 0.875f},   {0.5f, 0.0625f},    {0.25f, 0.125f},    {0.125f, 0.75f},
                                   {0.0f, 0.5f},       {0.9375f, 0.25f},   {0.875f, 0.9375f},  {0.0625f, 0.0f}};
  switch (samples) {
    case VK_SAMPLE_COUNT_1_BIT: return s1;
    case VK_SAMPLE_COUNT_2_BIT: return s2;
    case VK_SAMPLE_COUNT_4_BIT: return s4;
    case VK_SAMPLE_COUNT_8_BIT: return s8;
    case VK_SAMPLE_COUNT_16_BIT: return s16;
    default: return {};
  }
}

void planeToClip(double scale, double originX, double originY, uint32_t width, uint32_t height, float out[16]) {
  for (int i = 0; i < 16; ++i) out[i] = 0;
  out[0] = float(2.0 * scale / width);    // x scale
  out[5] = float(-2.0 * scale / height);  // y scale (y up -> pixel y down)
  out[10] = 1.0f;
  out[12] = float(2.0 * originX / width - 1.0);   // x offset
  out[13] = float(2.0 * originY / height - 1.0);  // y offset
  out[15] = 1.0f;
}

}  // namespace meshtext
