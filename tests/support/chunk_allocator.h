// Test support: an engine-style device-memory allocator (meshtext/engine.h, MemoryAllocator)
// that suballocates shared chunks, so blocks sit at non-zero offsets of one VkDeviceMemory.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "meshtext/engine.h"

namespace meshtext::test {

// Suballocates 1 MiB chunks (or one chunk of the request's size when larger) per memory type
// with a bump pointer; a chunk goes back to Vulkan when its last block is freed.
class ChunkAllocator : public MemoryAllocator {
 public:
  struct Chunk {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0, used = 0;
    uint32_t type = 0, blocks = 0;
    bool deviceAddress = false;
    void* mapped = nullptr;
  };
  MemoryBlock allocate(const Context& ctx, const MemoryRequest& r) override {
    ++allocations;
    if (failNext) {
      failNext = false;
      throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "the test's allocator is out of memory");
    }
    const uint32_t type = findMemoryType(ctx, r.requirements.memoryTypeBits, r.required, r.preferred);
    const VkDeviceSize align =
        std::max<VkDeviceSize>({r.requirements.alignment, ctx.properties.limits.bufferImageGranularity, 1});
    for (size_t i = 0; i < chunks.size(); ++i) {
      Chunk& c = chunks[i];
      const VkDeviceSize at = (c.used + align - 1) / align * align;
      if (c.memory && c.type == type && c.deviceAddress == r.deviceAddress && at + r.requirements.size <= c.size)
        return take(ctx, i, at, r);
    }
    Chunk c;
    c.size = std::max<VkDeviceSize>(r.requirements.size, 1 << 20);
    c.type = type;
    c.deviceAddress = r.deviceAddress;
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, r.deviceAddress ? &flags : nullptr};
    info.allocationSize = c.size;
    info.memoryTypeIndex = type;
    VK_CHECK(ctx.vk.AllocateMemory(ctx.device, &info, ctx.hostAllocator, &c.memory));
    if (ctx.memory.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
      VK_CHECK(ctx.vk.MapMemory(ctx.device, c.memory, 0, VK_WHOLE_SIZE, 0, &c.mapped));
    chunks.push_back(c);
    return take(ctx, chunks.size() - 1, 0, r);
  }
  void free(const Context& ctx, const MemoryBlock& b) override {
    ++frees;
    Chunk& c = chunks.at(b.handle);
    EXPECT_EQ(c.memory, b.memory);
    if (--c.blocks == 0) {
      ctx.vk.FreeMemory(ctx.device, c.memory, ctx.hostAllocator);
      c = Chunk{};
    }
  }
  size_t liveChunks() const {
    return size_t(std::count_if(chunks.begin(), chunks.end(), [](const Chunk& c) { return c.memory != nullptr; }));
  }
  std::vector<Chunk> chunks;
  size_t allocations = 0, frees = 0, shared = 0;  // shared: blocks at a non-zero offset
  bool failNext = false;
  VkDeviceSize misalignBy = 0;  // added to the next block's offset (a broken allocator)

 private:
  MemoryBlock take(const Context& ctx, size_t i, VkDeviceSize at, const MemoryRequest& r) {
    Chunk& c = chunks[i];
    MemoryBlock b;
    b.memory = c.memory;
    b.offset = at + misalignBy;
    misalignBy = 0;
    b.size = r.requirements.size;
    b.flags = ctx.memory.memoryTypes[c.type].propertyFlags;
    b.mapped = c.mapped ? static_cast<char*>(c.mapped) + b.offset : nullptr;
    b.handle = i;
    c.used = at + r.requirements.size;
    ++c.blocks;
    shared += at != 0;
    return b;
  }
};

}  // namespace meshtext::test
