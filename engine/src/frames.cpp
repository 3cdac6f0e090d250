// Frames in flight, the per-frame upload arena, GPU timestamps and pipeline statistics.
#include <algorithm>
#include <cassert>
#include <string>

#include "context_steps.h"
#include "meshtext/engine.h"

namespace meshtext {

namespace {

constexpr VkDeviceSize kInitialUploadBytes = 1 << 20;  // grows geometrically from here
constexpr VkBufferUsageFlags kUploadUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
    VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
    VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;

void collectGpuTimes(const Context& ctx, Frame& f) {
  f.lastGpuTimes.clear();
  if (!f.timestamps || f.regionNames.empty()) return;
  const uint32_t n = static_cast<uint32_t>(f.regionNames.size()) * 2;
  uint64_t ticks[kMaxGpuRegionsPerFrame * 4] = {};
  VK_CHECK_CTX(ctx,
               ctx.vk.GetQueryPoolResults(ctx.device, f.timestamps, 0, n, sizeof(uint64_t) * 2 * n, ticks,
                                          sizeof(uint64_t) * 2,
                                          VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT),
               "reading the GPU times of frame " + std::to_string(f.frameNumber));
  for (uint32_t i = 0; i < f.regionNames.size(); ++i) {
    const uint64_t* b = ticks + 4 * i;  // value, availability, value, availability
    GpuRegionTime t{f.regionNames[i], -1.0};
    if (b[1] && b[3]) t.ms = double(b[2] - b[0]) * ctx.limits.timestampPeriodNs * 1e-6;
    f.lastGpuTimes.push_back(t);
  }
}

}  // namespace

UploadSlice allocateUpload(const Context& ctx, UploadArena& a, VkDeviceSize size, VkDeviceSize alignment) {
  VkDeviceSize offset = a.blocks.empty() ? 0 : detail::alignUp(a.used, alignment);
  if (a.blocks.empty() || offset + size > a.blocks.back().size) {
    VkDeviceSize last = a.blocks.empty() ? kInitialUploadBytes / 2 : a.blocks.back().size;
    VkDeviceSize bytes = std::max(last * 2, detail::alignUp(size, kInitialUploadBytes));
    // Created before anything changes: out of memory leaves the arena and its slices as they were.
    a.blocks.push_back(createBuffer(ctx, bytes, kUploadUsage, MemoryUse::Upload,
                                    "a block of the per-frame upload arena"));
    offset = 0;
  }
  Buffer& b = a.blocks.back();
  a.used = offset + size;
  a.peak += size;
  UploadSlice s;
  s.data = static_cast<uint8_t*>(b.mapped) + offset;
  s.address = b.address + offset;
  s.buffer = b.buffer;
  s.offset = offset;
  return s;
}

UploadSlice allocateUpload(const Context& ctx, const FrameUpload& upload, VkDeviceSize size, VkDeviceSize alignment) {
  if (upload.arena) return allocateUpload(ctx, *upload.arena, size, alignment);
  assert(upload.allocate && "FrameUpload needs an arena or an allocate function");
  return upload.allocate(upload.user, size, alignment);
}

void retireBuffer(const FrameUpload& upload, Buffer& buffer) {
  if (upload.arena) upload.arena->retired.push_back(buffer);
  else upload.retire(upload.user, buffer);
  buffer = Buffer{};
}

void resetUploadArena(const Context& ctx, UploadArena& a) {
  // The frame's fence has signalled, and with it every submission before it on the queue
  // (a fence signal's first scope holds all earlier commands in submission order, Vulkan spec
  // "Fences"): nothing reads the retired buffers any more.
  for (Buffer& b : a.retired) destroyBuffer(ctx, b);
  a.retired.clear();
  if (a.blocks.size() > 1) {
    // Several blocks were needed: replace them by one that holds them all.
    VkDeviceSize total = 0;
    for (Buffer& b : a.blocks) {
      total += b.size;
      destroyBuffer(ctx, b);
    }
    a.blocks.clear();
    // The merge is an optimisation: out of memory here leaves the arena empty, and the next
    // allocateUpload asks for what it needs (and reports it if that fails too).
    try {
      a.blocks.push_back(createBuffer(ctx, total, kUploadUsage, MemoryUse::Upload, "the per-frame upload arena"));
    } catch (const VulkanError& e) {
      if (e.result == VK_ERROR_DEVICE_LOST) throw;
    }
  }
  a.used = 0;
  a.peak = 0;
}

void destroyUploadArena(const Context& ctx, UploadArena& a) {
  for (Buffer& b : a.blocks) destroyBuffer(ctx, b);
  for (Buffer& b : a.retired) destroyBuffer(ctx, b);
  a = UploadArena{};
}

FrameRing createFrameRing(const Context& ctx, uint32_t framesInFlight) {
  const VulkanFunctions& vk = ctx.vk;
  FrameRing ring;
  ring.frames.resize(std::clamp(framesInFlight, 1u, 3u));
  for (Frame& f : ring.frames) {
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pci.queueFamilyIndex = ctx.queueFamily;
    VK_CHECK(vk.CreateCommandPool(ctx.device, &pci, ctx.hostAllocator, &f.pool));
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = f.pool;
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    VK_CHECK(vk.AllocateCommandBuffers(ctx.device, &ai, &f.cmd));
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vk.CreateFence(ctx.device, &fi, ctx.hostAllocator, &f.fence));
    if (ctx.features.timestamps) {
      VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
      qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
      qi.queryCount = kMaxGpuRegionsPerFrame * 2;
      VK_CHECK(vk.CreateQueryPool(ctx.device, &qi, ctx.hostAllocator, &f.timestamps));
    }
  }
  return ring;
}

void destroyFrameRing(const Context& ctx, FrameRing& ring) {
  // Never throws: a lost device answers these waits at once (VK_ERROR_DEVICE_LOST, ignored);
  // frames whose submission failed were never marked submitted, so nothing waits for them.
  for (Frame& f : ring.frames)
    if (f.submitted) ctx.vk.WaitForFences(ctx.device, 1, &f.fence, VK_TRUE, UINT64_MAX);
  for (Frame& f : ring.frames) {
    destroyUploadArena(ctx, f.upload);
    if (f.timestamps) ctx.vk.DestroyQueryPool(ctx.device, f.timestamps, ctx.hostAllocator);
    ctx.vk.DestroyFence(ctx.device, f.fence, ctx.hostAllocator);
    ctx.vk.DestroyCommandPool(ctx.device, f.pool, ctx.hostAllocator);
  }
  ring.frames.clear();
}

Frame& beginFrame(const Context& ctx, FrameRing& ring) {
  const VulkanFunctions& vk = ctx.vk;
  throwIfDeviceLost(ctx, "begin a frame");
  Frame& f = ring.frames[ring.current];
  if (f.submitted) {
    VK_CHECK_CTX(ctx, vk.WaitForFences(ctx.device, 1, &f.fence, VK_TRUE, UINT64_MAX),
                 "waiting for frame " + std::to_string(f.frameNumber) + " (frame slot " + std::to_string(ring.current) +
                     ")");
    collectGpuTimes(ctx, f);
    f.submitted = false;
  }
  // The message is only made on failure: a frame allocates nothing.
  auto beginning = [&] { return "beginning frame " + std::to_string(ring.frameCounter); };
  VK_CHECK_CTX(ctx, vk.ResetFences(ctx.device, 1, &f.fence), beginning());
  resetUploadArena(ctx, f.upload);
  VK_CHECK_CTX(ctx, vk.ResetCommandPool(ctx.device, f.pool, 0), beginning());
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK_CTX(ctx, vk.BeginCommandBuffer(f.cmd, &bi), beginning());
  f.regionNames.clear();
  if (f.timestamps) vk.CmdResetQueryPool(f.cmd, f.timestamps, 0, kMaxGpuRegionsPerFrame * 2);
  f.frameNumber = ring.frameCounter++;
  f.recordTimer = CpuTimer{};
  return f;
}

void submitFrame(const Context& ctx, FrameRing& ring, Frame& f, const SubmitSemaphores& sem) {
  throwIfDeviceLost(ctx, "submit a frame");
  f.cpuRecordMs = f.recordTimer.elapsedMs();
  const CpuTimer submitTimer;
  VK_CHECK_CTX(ctx, ctx.vk.EndCommandBuffer(f.cmd), "ending frame " + std::to_string(f.frameNumber));
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &f.cmd;
  if (sem.wait) {
    si.waitSemaphoreCount = 1;
    si.pWaitSemaphores = &sem.wait;
    si.pWaitDstStageMask = &sem.waitStage;
  }
  if (sem.signal) {
    si.signalSemaphoreCount = 1;
    si.pSignalSemaphores = &sem.signal;
  }
  VK_CHECK_CTX(ctx, ctx.vk.QueueSubmit(ctx.queue, 1, &si, f.fence),
               "submitting frame " + std::to_string(f.frameNumber));
  f.cpuSubmitMs = submitTimer.elapsedMs();
  f.submitted = true;
  ring.current = (ring.current + 1) % static_cast<uint32_t>(ring.frames.size());
}

void waitFrames(const Context& ctx, FrameRing& ring) {
  throwIfDeviceLost(ctx, "wait for frames");
  for (Frame& f : ring.frames) {
    if (!f.submitted) continue;
    VK_CHECK_CTX(ctx, ctx.vk.WaitForFences(ctx.device, 1, &f.fence, VK_TRUE, UINT64_MAX),
                 "waiting for frame " + std::to_string(f.frameNumber));
    collectGpuTimes(ctx, f);
    f.submitted = false;
  }
}

uint32_t beginGpuRegion(const Context& ctx, Frame& f, const char* name) {
  const uint32_t id = static_cast<uint32_t>(f.regionNames.size());
  if (!f.timestamps || id >= kMaxGpuRegionsPerFrame) return UINT32_MAX;
  f.regionNames.emplace_back(name);
  ctx.vk.CmdWriteTimestamp2(f.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, f.timestamps, 2 * id);
  return id;
}

void endGpuRegion(const Context& ctx, Frame& f, uint32_t region) {
  if (region == UINT32_MAX) return;
  ctx.vk.CmdWriteTimestamp2(f.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, f.timestamps, 2 * region + 1);
}

// ---- pipeline statistics --------------------------------------------------------------------

namespace {
VkQueryPipelineStatisticFlags statFlags(bool mesh) {
  VkQueryPipelineStatisticFlags f = VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT |
                                    VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT;
  if (mesh)
    f |= VK_QUERY_PIPELINE_STATISTIC_TASK_SHADER_INVOCATIONS_BIT_EXT |
         VK_QUERY_PIPELINE_STATISTIC_MESH_SHADER_INVOCATIONS_BIT_EXT;
  return f;
}
}  // namespace

Expected<PipelineStatsQuery> createPipelineStatsQuery(const Context& ctx) {
  if (!ctx.features.pipelineStatistics)
    return Error{std::string(ctx.properties.deviceName) + " has no pipelineStatisticsQuery"};
  PipelineStatsQuery q;
  q.mesh = ctx.features.meshShaderQueries;
  VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  qi.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
  qi.queryCount = 1;
  qi.pipelineStatistics = statFlags(q.mesh);
  VK_CHECK(ctx.vk.CreateQueryPool(ctx.device, &qi, ctx.hostAllocator, &q.pool));
  return q;
}

void destroyPipelineStatsQuery(const Context& ctx, PipelineStatsQuery& q) {
  if (q.pool) ctx.vk.DestroyQueryPool(ctx.device, q.pool, ctx.hostAllocator);
  q = PipelineStatsQuery{};
}

void resetPipelineStats(const Context& ctx, VkCommandBuffer cmd, const PipelineStatsQuery& q) {
  ctx.vk.CmdResetQueryPool(cmd, q.pool, 0, 1);
}
void beginPipelineStats(const Context& ctx, VkCommandBuffer cmd, const PipelineStatsQuery& q) {
  ctx.vk.CmdBeginQuery(cmd, q.pool, 0, 0);
}
void endPipelineStats(const Context& ctx, VkCommandBuffer cmd, const PipelineStatsQuery& q) {
  ctx.vk.CmdEndQuery(cmd, q.pool, 0);
}

PipelineStats readPipelineStats(const Context& ctx, const PipelineStatsQuery& q) {
  // Results come in the order of the flag bits (Vulkan spec, "Pipeline Statistics Queries"):
  // clipping primitives (bit 6), fragment invocations (bit 7), task (bit 11), mesh (bit 12).
  // A lost device never makes the query available: do not wait for it.
  throwIfDeviceLost(ctx, "read pipeline statistics");
  uint64_t v[4] = {};
  const uint32_t n = q.mesh ? 4 : 2;
  VK_CHECK_CTX(ctx,
               ctx.vk.GetQueryPoolResults(ctx.device, q.pool, 0, 1, sizeof(uint64_t) * n, v, sizeof(uint64_t) * n,
                                          VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
               "reading pipeline statistics");
  PipelineStats s;
  s.clippingPrimitives = v[0];
  s.fragmentInvocations = v[1];
  if (q.mesh) {
    s.taskInvocations = v[2];
    s.meshInvocations = v[3];
  }
  return s;
}

}  // namespace meshtext
