// Frames in flight, the growing per-frame upload arena, GPU timestamps, the command counter
// and pipeline-statistics counts (the tools later issues prove "one draw, nothing lost" with).
#include <cstring>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

using Frames = VulkanTest;

TEST_F(Frames, UploadArenaGrowsWithoutLosingDataAndSettles) {
  FrameRing ring = createFrameRing(*ctx, 2);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  // Frame 0: ask for far more than the first block; every slice must stay writable and
  // distinct, and the whole lot must reach the GPU (copied into a readback buffer).
  Frame& f = beginFrame(*ctx, ring);
  constexpr uint32_t kSlices = 40;
  constexpr VkDeviceSize kSliceBytes = 256 * 1024;  // 10 MiB in all
  Buffer readback = createBuffer(*ctx, kSlices * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  for (uint32_t i = 0; i < kSlices; ++i) {
    UploadSlice s = allocateUpload(*ctx, f.upload, kSliceBytes);
    std::memset(s.data, int(i + 1), kSliceBytes);
    VkBufferCopy copy{s.offset + kSliceBytes - 16, i * 16, 16};
    ctx->vk.CmdCopyBuffer(f.cmd, s.buffer, readback.buffer, 1, &copy);
  }
  EXPECT_GT(f.upload.blocks.size(), 1u);
  EXPECT_EQ(f.upload.peak, kSlices * kSliceBytes);
  submitFrame(*ctx, ring, f);
  waitFrames(*ctx, ring);
  invalidateBuffer(*ctx, readback);
  for (uint32_t i = 0; i < kSlices; ++i)
    EXPECT_EQ(static_cast<const uint8_t*>(readback.mapped)[i * 16 + 7], uint8_t(i + 1)) << "slice " << i;
  destroyBuffer(*ctx, readback);

  // The slot comes round again (two frames later): its blocks are merged into one, and the
  // same demand then fits without new allocations.
  Frame& g = beginFrame(*ctx, ring);
  submitFrame(*ctx, ring, g);
  Frame& h = beginFrame(*ctx, ring);
  ASSERT_EQ(&h, &f);
  ASSERT_EQ(h.upload.blocks.size(), 1u);
  VkBuffer before = h.upload.blocks[0].buffer;
  for (uint32_t i = 0; i < kSlices; ++i) (void)allocateUpload(*ctx, h.upload, kSliceBytes);
  EXPECT_EQ(h.upload.blocks.size(), 1u);
  EXPECT_EQ(h.upload.blocks[0].buffer, before);
  submitFrame(*ctx, ring, h);
}

TEST_F(Frames, OneDrawAndPipelineStatisticsOfTheParenGlyph) {
  RenderTargetDesc desc{64, 64, VK_SAMPLE_COUNT_4_BIT};
  auto target = createRenderTarget(*ctx, desc);
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  auto glyph = packSingleGlyphlet(parenMesh());
  ASSERT_TRUE(glyph);
  GlyphTables tables;
  const uint32_t base = appendFont(tables, {&*glyph, 1}, 1, kParenUnitsPerEm);
  GpuGlyphTables gpuTables;
  syncGlyphTables(*ctx, gpuTables, tables);
  auto gpuTablesGuard = atScopeExit([&] { destroyGpuGlyphTables(*ctx, gpuTables); });
  TextPipelineDesc pd;
  pd.samples = desc.samples;
  pd.renderer = Renderer::Mesh;  // its counts are the mesh path's
  auto pipeline = createTextPipeline(*ctx, pd);
  ASSERT_TRUE(pipeline) << pipeline.error();
  auto pipelineGuard = atScopeExit([&] { destroyTextPipeline(*ctx, *pipeline); });
  auto stats = createPipelineStatsQuery(*ctx);
  ASSERT_TRUE(stats) << stats.error();
  auto statsGuard = atScopeExit([&] { destroyPipelineStatsQuery(*ctx, *stats); });
  ASSERT_TRUE(stats->mesh) << "meshShaderQueries";

  FrameRing ring = createFrameRing(*ctx, 2);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  const float black[4] = {0, 0, 0, 1};
  const gpu::GpuCharacter character{{0, 0}, base, 0};
  const gpu::GpuRun run = hudRun(17, 56, 0.06f * kParenUnitsPerEm, desc.width, desc.height, black, 0.5f);
  CommandCounts counts;
  for (int frameIndex = 0; frameIndex < 3; ++frameIndex) {
    Frame& f = beginFrame(*ctx, ring);
    resetPipelineStats(*ctx, f.cmd, *stats);
    uint32_t region = beginGpuRegion(*ctx, f, "paren");
    beginRendering(*ctx, f.cmd, *target, ClearValues{});
    beginPipelineStats(*ctx, f.cmd, *stats);
    recordText(*ctx, f, *pipeline, gpuTables, {&character, 1}, {&run, 1}, desc.width, desc.height);
    endPipelineStats(*ctx, f.cmd, *stats);
    endRendering(*ctx, f.cmd, *target);
    endGpuRegion(*ctx, f, region);
    counts = recordedCommands(f.cmd);
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    EXPECT_GT(f.cpuRecordMs, 0.0);
    EXPECT_GT(f.cpuSubmitMs, 0.0);
    EXPECT_EQ(counts.meshDraws, 1u) << "frame " << frameIndex;  // counts restart at each begin
    EXPECT_EQ(counts.total(), 1u);
    if (ctx->features.timestamps) {
      ASSERT_EQ(f.lastGpuTimes.size(), 1u);
      EXPECT_EQ(f.lastGpuTimes[0].name, "paren");
      EXPECT_GE(f.lastGpuTimes[0].ms, 0.0);
    }
  }
  const PipelineStats s = readPipelineStats(*ctx, *stats);
  std::printf("task=%llu mesh=%llu fragment=%llu primitives=%llu\n", (unsigned long long)s.taskInvocations,
              (unsigned long long)s.meshInvocations, (unsigned long long)s.fragmentInvocations,
              (unsigned long long)s.clippingPrimitives);
  // One task workgroup for the one character, one mesh workgroup for its one glyphlet.
  EXPECT_EQ(s.taskInvocations, uint64_t(MT_TASK_WORKGROUP_SIZE));
  EXPECT_EQ(s.meshInvocations, uint64_t(MT_MESH_WORKGROUP_SIZE) * glyph->glyphlets.size());
  EXPECT_GT(s.fragmentInvocations, 0u);
}

TEST_F(Frames, UnsupportedSampleCountIsAClearError) {
  RenderTargetDesc desc{16, 16, VK_SAMPLE_COUNT_64_BIT};
  auto target = createRenderTarget(*ctx, desc);
  if (target) {
    destroyRenderTarget(*ctx, *target);
    GTEST_SKIP() << "device offers 64x";
  }
  EXPECT_NE(target.error().find("sample counts"), std::string::npos) << target.error();
}

}  // namespace
}  // namespace meshtext::test
