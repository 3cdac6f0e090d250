// The engine's allocators and pipeline cache (meshtext/engine.h, "Allocators" and
// createPipelineCache): a context whose device memory comes from a suballocating allocator of
// the test's and whose Vulkan objects take the test's VkAllocationCallbacks draws a text frame
// byte-identical to the process-wide context's, validation-clean, and gives every block and
// every host allocation back; an allocator that breaks its contract is an error naming it; a
// pipeline cache passed to the text pipeline fills, saves and starts a second one, and data for
// another device is refused with the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "meshtext/text.h"
#include "support/chunk_allocator.h"
#include "support/systems_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 160, kH = 40;

// VkAllocationCallbacks that count what is live (pUserData: the HostCounts).
struct HostCounts {
  std::mutex mutex;
  std::map<void*, size_t> live;
  size_t allocations = 0;
};
void* hostAlloc(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
  auto* h = static_cast<HostCounts*>(user);
  alignment = std::max<size_t>(alignment, sizeof(void*));
  void* p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  if (!p) return nullptr;
  std::lock_guard<std::mutex> lock(h->mutex);
  h->live[p] = size;
  ++h->allocations;
  return p;
}
void hostFree(void* user, void* p) {
  if (!p) return;
  auto* h = static_cast<HostCounts*>(user);
  {
    std::lock_guard<std::mutex> lock(h->mutex);
    h->live.erase(p);
  }
  std::free(p);
}
void* hostRealloc(void* user, void* old, size_t size, size_t alignment, VkSystemAllocationScope scope) {
  if (!old) return hostAlloc(user, size, alignment, scope);
  if (size == 0) {
    hostFree(user, old);
    return nullptr;
  }
  auto* h = static_cast<HostCounts*>(user);
  size_t oldSize;
  {
    std::lock_guard<std::mutex> lock(h->mutex);
    oldSize = h->live.at(old);
  }
  void* p = hostAlloc(user, size, alignment, scope);
  if (!p) return nullptr;
  std::memcpy(p, old, std::min(oldSize, size));
  hostFree(user, old);
  return p;
}

// "Hello, allocators" in white on black through `ctx`'s own text system.
std::vector<uint8_t> renderHello(Context& ctx, const TextPipelineDesc& desc = {}) {
  FontId font;
  TextSystemPtr sys = createTestTextSystem(ctx, font, desc);
  if (!sys) return {};
  auto sysGuard = atScopeExit([&] { destroyTextSystem(ctx, *sys); });
  auto target = createRenderTarget(ctx, RenderTargetDesc{kW, kH});
  EXPECT_TRUE(target) << target.error();
  if (!target) return {};
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(ctx, *target); });
  TextItem item;
  item.key = 1;
  item.utf8 = "Hello, allocators";
  item.font = font;
  item.sizePx = 18;
  item.positionPx[0] = 6, item.positionPx[1] = 8;
  TextView view;
  view.width = kW, view.height = kH;
  prepareText(ctx, *sys, TextFrameItems{std::span<const TextItem>(&item, 1), {}, {}, {}}, view);
  return drawTextSystem(ctx, *sys, view, *target);
}

size_t inkPixels(const std::vector<uint8_t>& rgba) {
  size_t n = 0;
  for (size_t i = 0; i + 3 < rgba.size(); i += 4) n += rgba[i] != 0;
  return n;
}

class AllocatorsTest : public VulkanTest {};

TEST_F(AllocatorsTest, EnginesAllocatorsDrawTheSameFrameAndGetEverythingBack) {
  const std::vector<uint8_t> reference = renderHello(*ctx);
  ASSERT_GT(inkPixels(reference), 200u);

  ChunkAllocator memory;
  HostCounts host;
  VkAllocationCallbacks callbacks{};
  callbacks.pUserData = &host;
  callbacks.pfnAllocation = hostAlloc;
  callbacks.pfnReallocation = hostRealloc;
  callbacks.pfnFree = hostFree;
  ContextOptions options;
  options.validation = true;
  options.memoryAllocator = &memory;
  options.hostAllocator = &callbacks;
  auto made = createContext(options);
  ASSERT_TRUE(made) << made.error();
  Context& own = **made;
  EXPECT_EQ(own.memoryAllocator, &memory);

  const std::vector<uint8_t> image = renderHello(own);
  EXPECT_EQ(image, reference) << "the engine's allocators changed the image";
  EXPECT_GT(memory.allocations, 5u);
  EXPECT_GT(memory.shared, 0u) << "no block shared a chunk: the offsets were never exercised";
  const MemoryStats stats = memoryStats(own);
  EXPECT_EQ(stats.allocations, memory.allocations);
  EXPECT_EQ(stats.frees, memory.frees);
  EXPECT_EQ(stats.liveBytes, 0u);
  EXPECT_GT(stats.peakBytes, 64u * 1024);
  EXPECT_EQ(memory.liveChunks(), 0u) << "blocks not given back";
  EXPECT_GT(host.allocations, 0u) << "the host allocator was never called";
  ASSERT_TRUE(own.validation);
  EXPECT_EQ(own.validation->count, 0u) << (own.validation->messages.empty() ? "" : own.validation->messages.front());

  destroyContext(own);
  made->reset();
  EXPECT_TRUE(host.live.empty()) << host.live.size() << " host allocations still live after destroyContext";
}

TEST_F(AllocatorsTest, BrokenAllocatorIsAnErrorAndNothingLeaks) {
  ChunkAllocator memory;
  ContextOptions options;
  options.validation = true;
  options.memoryAllocator = &memory;
  auto made = createContext(options);
  ASSERT_TRUE(made) << made.error();
  Context& own = **made;
  auto guard = atScopeExit([&] { destroyContext(own); });

  memory.misalignBy = 4;  // breaks the 16-byte (or larger) alignment of a storage buffer
  try {
    Buffer b = createBuffer(own, 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal, "the test table");
    destroyBuffer(own, b);
    ADD_FAILURE() << "a misaligned block was accepted";
  } catch (const VulkanError& e) {
    EXPECT_NE(std::string(e.what()).find("misaligned block for the test table"), std::string::npos) << e.what();
  }
  memory.failNext = true;
  try {
    Buffer b = createBuffer(own, 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload, "the second table");
    destroyBuffer(own, b);
    ADD_FAILURE() << "an allocator's failure was swallowed";
  } catch (const VulkanError& e) {
    EXPECT_EQ(e.result, VK_ERROR_OUT_OF_DEVICE_MEMORY);
  }
  EXPECT_EQ(memory.liveChunks(), 0u);
  EXPECT_EQ(memoryStats(own).liveBytes, 0u);
  EXPECT_EQ(own.validation->count, 0u) << (own.validation->messages.empty() ? "" : own.validation->messages.front());
}

// Which caches the context's pipelines were created through (ctx.vk wrapped for one test).
struct CacheSpy {
  static inline std::vector<VkPipelineCache> seen;
  static inline size_t computeCalls = 0;
  static inline PFN_vkCreateGraphicsPipelines graphics = nullptr;
  static inline PFN_vkCreateComputePipelines compute = nullptr;
  static VKAPI_ATTR VkResult VKAPI_CALL createGraphics(VkDevice d, VkPipelineCache c, uint32_t n,
                                                       const VkGraphicsPipelineCreateInfo* i,
                                                       const VkAllocationCallbacks* a, VkPipeline* p) {
    seen.push_back(c);
    return graphics(d, c, n, i, a, p);
  }
  static VKAPI_ATTR VkResult VKAPI_CALL createCompute(VkDevice d, VkPipelineCache c, uint32_t n,
                                                      const VkComputePipelineCreateInfo* i,
                                                      const VkAllocationCallbacks* a, VkPipeline* p) {
    seen.push_back(c);
    ++computeCalls;
    return compute(d, c, n, i, a, p);
  }
  explicit CacheSpy(Context& ctx) : ctx(ctx) {
    graphics = ctx.vk.CreateGraphicsPipelines, compute = ctx.vk.CreateComputePipelines;
    ctx.vk.CreateGraphicsPipelines = createGraphics, ctx.vk.CreateComputePipelines = createCompute;
    seen.clear();
    computeCalls = 0;
  }
  ~CacheSpy() { ctx.vk.CreateGraphicsPipelines = graphics, ctx.vk.CreateComputePipelines = compute; }
  Context& ctx;
};

TEST_F(AllocatorsTest, PipelineCacheFillsSavesAndRestarts) {
  std::string ignored = "unset";
  VkPipelineCache cache = createPipelineCache(*ctx, {}, &ignored);
  auto cacheGuard = atScopeExit([&] { destroyPipelineCache(*ctx, cache); });
  EXPECT_TRUE(ignored.empty());
  const size_t emptyBytes = pipelineCacheData(*ctx, cache).size();

  TextPipelineDesc desc;
  desc.pipelineCache = cache;
  std::vector<uint8_t> first;
  {
    CacheSpy spy(*ctx);
    first = renderHello(*ctx, desc);
    TextPipelineDesc indirect = desc;  // its culling passes are compute pipelines
    indirect.renderer = Renderer::Indirect;
    EXPECT_GT(inkPixels(renderHello(*ctx, indirect)), 200u);
    EXPECT_GT(CacheSpy::computeCalls, 0u);
    ASSERT_FALSE(CacheSpy::seen.empty());
    for (VkPipelineCache c : CacheSpy::seen) EXPECT_EQ(c, cache) << "a text pipeline was created without the cache";
  }
  ASSERT_GT(inkPixels(first), 200u);
  // What the driver keeps is its own (lavapipe keeps only the header); at least the header.
  std::vector<uint8_t> saved = pipelineCacheData(*ctx, cache);
  ASSERT_GE(saved.size(), std::max<size_t>(emptyBytes, 16u + VK_UUID_SIZE));
  EXPECT_EQ(std::memcmp(saved.data() + 16, ctx->properties.pipelineCacheUUID, VK_UUID_SIZE), 0);

  VkPipelineCache restarted = createPipelineCache(*ctx, saved, &ignored);
  auto restartedGuard = atScopeExit([&] { destroyPipelineCache(*ctx, restarted); });
  EXPECT_TRUE(ignored.empty()) << ignored;
  desc.pipelineCache = restarted;
  EXPECT_EQ(renderHello(*ctx, desc), first);

  struct Bad {
    size_t at;  // byte changed (or the length kept, for truncation)
    bool truncate;
    const char* why;  // in the reason
  };
  for (const Bad& bad : {Bad{10, true, "shorter than its header"}, Bad{4, false, "header version"},
                         Bad{8, false, "another device"}, Bad{20, false, "pipelineCacheUUID"}}) {
    std::vector<uint8_t> data = saved;
    if (bad.truncate) data.resize(bad.at);
    else data[bad.at] ^= 0x5a;
    VkPipelineCache c = createPipelineCache(*ctx, data, &ignored);
    EXPECT_NE(c, VkPipelineCache(VK_NULL_HANDLE));
    EXPECT_NE(ignored.find(bad.why), std::string::npos) << "byte " << bad.at << ": " << ignored;
    destroyPipelineCache(*ctx, c);
  }
}

}  // namespace
}  // namespace meshtext::test
