// Device loss and out-of-memory: faults injected through the engine's function
// table, the k-th call of one entry failing, each test on a Vulkan context of its own. The
// engine must throw a VulkanError naming the call, the result and what it was doing, never
// wait on a lost device, keep what was uploaded before an out-of-memory error, and shut down
// cleanly: no validation message (the layer also reports every object left at
// vkDestroyDevice, so a leak fails too), no crash, no hang.
#include <memory>
#include <string>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

// The armed fault: the k-th call of `call` (counted from arming) returns `result`. A device
// loss lasts, as on a real device: from then on submissions fail without running, and waits
// do the real wait (so the validation layer sees the work finish) and then report
// VK_ERROR_DEVICE_LOST, as a lost device answers waits in finite time.
struct Fault {
  std::string call;
  uint32_t k = 0;
  VkResult result = VK_SUCCESS;
  uint32_t seen = 0;
  bool lost = false;
};
Fault g_fault;
VulkanFunctions g_real;

VkResult inject(const char* call) {
  if (g_fault.call != call || ++g_fault.seen != g_fault.k) return VK_SUCCESS;
  if (g_fault.result == VK_ERROR_DEVICE_LOST) g_fault.lost = true;
  return g_fault.result;
}
VkResult afterWait(const char* call, VkResult real) {
  if (VkResult r = inject(call)) return r;
  return g_fault.lost ? VK_ERROR_DEVICE_LOST : real;
}

VKAPI_ATTR VkResult VKAPI_CALL faultySubmit(VkQueue q, uint32_t n, const VkSubmitInfo* s, VkFence f) {
  if (g_fault.lost) return VK_ERROR_DEVICE_LOST;
  if (VkResult r = inject("vkQueueSubmit")) return r;
  return g_real.QueueSubmit(q, n, s, f);
}
VKAPI_ATTR VkResult VKAPI_CALL faultyWaitForFences(VkDevice d, uint32_t n, const VkFence* f, VkBool32 all,
                                                   uint64_t timeout) {
  return afterWait("vkWaitForFences", g_real.WaitForFences(d, n, f, all, timeout));
}
VKAPI_ATTR VkResult VKAPI_CALL faultyQueueWaitIdle(VkQueue q) {
  return afterWait("vkQueueWaitIdle", g_real.QueueWaitIdle(q));
}
VKAPI_ATTR VkResult VKAPI_CALL faultyDeviceWaitIdle(VkDevice d) {
  return afterWait("vkDeviceWaitIdle", g_real.DeviceWaitIdle(d));
}
VKAPI_ATTR VkResult VKAPI_CALL faultyGetQueryPoolResults(VkDevice d, VkQueryPool p, uint32_t first, uint32_t count,
                                                         size_t size, void* data, VkDeviceSize stride,
                                                         VkQueryResultFlags flags) {
  if (g_fault.lost) return VK_ERROR_DEVICE_LOST;  // a lost device never makes results available
  return g_real.GetQueryPoolResults(d, p, first, count, size, data, stride, flags);
}
VKAPI_ATTR VkResult VKAPI_CALL faultyAllocateMemory(VkDevice d, const VkMemoryAllocateInfo* info,
                                                    const VkAllocationCallbacks* a, VkDeviceMemory* memory) {
  if (VkResult r = inject("vkAllocateMemory")) return r;
  return g_real.AllocateMemory(d, info, a, memory);
}

// `n` CJK ideographs from U+4E00 on, UTF-8 (three bytes each).
std::string ideographs(uint32_t n) {
  std::string s;
  for (char32_t cp = 0x4E00; cp < 0x4E00 + n; ++cp)
    s += {char(0xE0 | (cp >> 12)), char(0x80 | ((cp >> 6) & 0x3F)), char(0x80 | (cp & 0x3F))};
  return s;
}

// A text system drawing HUD text onto a small canvas, on a context of its own whose
// function table carries the faulty entries (nothing armed until arm()).
class Faults : public ::testing::Test {
 protected:
  std::unique_ptr<Context> ctx;
  RenderTarget target;
  FrameRing ring;
  TextSystemPtr sys;
  FontId sans, cjk;
  TextView view;
  Registry hello;  // one line of Latin text

  void SetUp() override {
    g_fault = Fault{};
    ContextOptions options;
    options.validation = true;
    auto created = createContext(options);
    ASSERT_TRUE(created) << created.error();
    ctx = std::move(*created);
    g_real = ctx->vk;
    ctx->vk.QueueSubmit = faultySubmit;
    ctx->vk.WaitForFences = faultyWaitForFences;
    ctx->vk.QueueWaitIdle = faultyQueueWaitIdle;
    ctx->vk.DeviceWaitIdle = faultyDeviceWaitIdle;
    ctx->vk.GetQueryPoolResults = faultyGetQueryPoolResults;
    ctx->vk.AllocateMemory = faultyAllocateMemory;
    auto t = createRenderTarget(*ctx, RenderTargetDesc{160, 48, VK_SAMPLE_COUNT_1_BIT});
    ASSERT_TRUE(t) << t.error();
    target = *t;
    ring = createFrameRing(*ctx, 2);
    TextPipelineDesc pd;
    pd.samples = VK_SAMPLE_COUNT_1_BIT;
    pd.renderer = Renderer::Mesh;  // a test drives its pipeline through recordText, the mesh path's
    auto s = createTextSystem(*ctx, pd);
    ASSERT_TRUE(s) << s.error();
    sys = std::move(*s);
    auto a = addSystemFont(*sys, fonts::kDejaVuSans);
    auto b = addSystemFont(*sys, fonts::kNotoSansCjk);
    ASSERT_TRUE(a && b);
    sans = *a;
    cjk = *b;
    view.width = target.desc.width;
    view.height = target.desc.height;
    addText(hello, "Hello, limits", sans);
  }

  void TearDown() override {
    if (ctx) shutDown();
  }

  // The whole teardown an application does after the error; then the messages the
  // validation layer sent over the context's whole life.
  void shutDown() {
    if (sys) destroyTextSystem(*ctx, *sys);
    destroyFrameRing(*ctx, ring);
    destroyRenderTarget(*ctx, target);
    destroyContext(*ctx);
    ValidationLog& log = *ctx->validation;
    std::string all;
    for (const std::string& m : log.messages) all += "\n  " + m;
    EXPECT_EQ(log.count, 0u) << "validation messages:" << all;
    ctx.reset();
  }

  void arm(const char* call, uint32_t k, VkResult result) { g_fault = Fault{call, k, result}; }

  static void addText(Registry& registry, const std::string& utf8, FontId font) {
    Text& t = add<Text>(registry, createEntity(registry));
    t.utf8 = utf8;
    t.font = font;
    t.sizePx = 20;
    t.positionPx[0] = 4;
    t.positionPx[1] = 8;
    t.color[0] = t.color[1] = t.color[2] = 0;
  }

  // One whole frame of `registry`; returns the image.
  std::vector<uint8_t> render(Registry& registry) {
    Frame& f = beginFrame(*ctx, ring);
    prepareText(*ctx, *sys, registry, view);
    beginRendering(*ctx, f.cmd, target, ClearValues{});
    recordTextSystem(*ctx, f, *sys, view);
    return finish(f);
  }
  // Ends rendering, reads back, submits and waits.
  std::vector<uint8_t> finish(Frame& f) {
    endRendering(*ctx, f.cmd, target);
    recordReadback(*ctx, f.cmd, target);
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    return readPixels(*ctx, target);
  }
  // Records and submits a frame of the hello text without waiting for it.
  void submitHello() {
    Frame& f = beginFrame(*ctx, ring);
    prepareText(*ctx, *sys, hello, view);
    beginRendering(*ctx, f.cmd, target, ClearValues{});
    recordTextSystem(*ctx, f, *sys, view);
    endRendering(*ctx, f.cmd, target);
    submitFrame(*ctx, ring, f);
  }
};

// `statement` throws a VulkanError with `result` whose message contains `text`.
#define EXPECT_VULKAN_ERROR(statement, expectedResult, text)                      \
  do {                                                                            \
    try {                                                                         \
      statement;                                                                  \
      ADD_FAILURE() << #statement " did not throw";                               \
    } catch (const VulkanError& e) {                                              \
      std::printf("VulkanError: %s\n", e.what());                                 \
      EXPECT_EQ(e.result, expectedResult) << e.what();                            \
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what(); \
    }                                                                             \
  } while (0)

TEST_F(Faults, DeviceLostAtSubmitIsReportedAndNothingWaits) {
  render(hello);  // frame 0
  arm("vkQueueSubmit", 1, VK_ERROR_DEVICE_LOST);
  Frame& f = beginFrame(*ctx, ring);  // frame 1
  prepareText(*ctx, *sys, hello, view);
  beginRendering(*ctx, f.cmd, target, ClearValues{});
  recordTextSystem(*ctx, f, *sys, view);
  endRendering(*ctx, f.cmd, target);
  EXPECT_VULKAN_ERROR(submitFrame(*ctx, ring, f), VK_ERROR_DEVICE_LOST,
                      "vkQueueSubmit failed: VK_ERROR_DEVICE_LOST while submitting frame 1");
  EXPECT_NE(ctx->deviceLost.find("vkQueueSubmit"), std::string::npos);
  // Nothing starts to wait on a lost device: the next frame, a wait and an upload fail at once.
  const CpuTimer timer;
  EXPECT_VULKAN_ERROR(beginFrame(*ctx, ring), VK_ERROR_DEVICE_LOST,
                      "the Vulkan device was lost, cannot begin a frame (first failure: vkQueueSubmit failed");
  EXPECT_VULKAN_ERROR(waitFrames(*ctx, ring), VK_ERROR_DEVICE_LOST, "cannot wait for frames");
  Registry more;
  addText(more, "new glyphs: xyz", sans);
  // (The first Vulkan call of the upload fails: growing a table waits for the queue, else the
  // one-shot copy refuses to record.)
  EXPECT_VULKAN_ERROR(prepareText(*ctx, *sys, more, view), VK_ERROR_DEVICE_LOST, "VK_ERROR_DEVICE_LOST");
  EXPECT_LT(timer.elapsedMs(), 1000.0);
  shutDown();
}

TEST_F(Faults, DeviceLostWhileWaitingForAFrameShutsDownCleanly) {
  render(hello);
  arm("vkWaitForFences", 1, VK_ERROR_DEVICE_LOST);
  submitHello();  // frame 1, slot 1
  submitHello();  // frame 2, slot 0
  EXPECT_VULKAN_ERROR(beginFrame(*ctx, ring), VK_ERROR_DEVICE_LOST,
                      "vkWaitForFences failed: VK_ERROR_DEVICE_LOST while waiting for frame 1 (frame slot 1)");
  auto query = createPipelineStatsQuery(*ctx);
  ASSERT_TRUE(query);
  EXPECT_VULKAN_ERROR(readPipelineStats(*ctx, *query), VK_ERROR_DEVICE_LOST, "cannot read pipeline statistics");
  destroyPipelineStatsQuery(*ctx, *query);
  shutDown();  // frame 2 is still submitted: its wait answers VK_ERROR_DEVICE_LOST, ignored
}

// The upload arena cannot grow for a frame of 100,000 characters: recordText throws before
// recording anything, the frame still ends and submits, and the next frame draws as before.
TEST_F(Faults, OutOfMemoryGrowingTheUploadArenaKeepsTheFrameUsable) {
  const std::vector<uint8_t> before = render(hello);
  const std::vector<gpu::GpuCharacter> hello1(frameCharacters(*sys).begin(), frameCharacters(*sys).end());
  std::vector<gpu::GpuCharacter> many;
  while (many.size() < 100'000) many.insert(many.end(), hello1.begin(), hello1.end());
  arm("vkAllocateMemory", 1, VK_ERROR_OUT_OF_DEVICE_MEMORY);
  Frame& f = beginFrame(*ctx, ring);
  const size_t blocks = f.upload.blocks.size();
  beginRendering(*ctx, f.cmd, target, ClearValues{});
  EXPECT_VULKAN_ERROR(recordText(*ctx, f, textPipeline(*sys), gpuGlyphTables(*sys), many, frameRuns(*sys), view.width,
                                 view.height),
                      VK_ERROR_OUT_OF_DEVICE_MEMORY,
                      "vkAllocateMemory failed: VK_ERROR_OUT_OF_DEVICE_MEMORY while allocating 2.0 MiB for a block "
                      "of the per-frame upload arena");
  EXPECT_EQ(f.upload.blocks.size(), blocks) << "the arena is as it was";
  const std::vector<uint8_t> empty = finish(f);
  EXPECT_EQ(empty, std::vector<uint8_t>(empty.size(), 255)) << "nothing was drawn";
  EXPECT_EQ(render(hello), before);
  shutDown();
}

// The glyph tables cannot grow for 400 new CJK glyphs: prepareText throws naming the table,
// that frame draws nothing, and the previous content renders as before.
TEST_F(Faults, OutOfMemoryGrowingTheGlyphTablesKeepsWhatWasUploaded) {
  const std::vector<uint8_t> before = render(hello);
  Registry bigger;
  addText(bigger, "Hello, limits", sans);
  addText(bigger, ideographs(400), cjk);
  const GpuGlyphTables tablesBefore = gpuGlyphTables(*sys);
  arm("vkAllocateMemory", 1, VK_ERROR_OUT_OF_DEVICE_MEMORY);
  Frame& f = beginFrame(*ctx, ring);
  EXPECT_VULKAN_ERROR(prepareText(*ctx, *sys, bigger, view), VK_ERROR_OUT_OF_DEVICE_MEMORY,
                      "vkAllocateMemory failed: VK_ERROR_OUT_OF_DEVICE_MEMORY while allocating 10.6 KiB for the "
                      "glyphlet table");
  EXPECT_EQ(gpuGlyphTables(*sys).glyphlets.buffer, tablesBefore.glyphlets.buffer) << "the old table is kept";
  EXPECT_EQ(gpuGlyphTables(*sys).uploaded.glyphlets, tablesBefore.uploaded.glyphlets);
  beginRendering(*ctx, f.cmd, target, ClearValues{});
  recordTextSystem(*ctx, f, *sys, view);
  EXPECT_EQ(textStats(*sys).draws, 0u) << "the frame draws nothing rather than glyphs the GPU lacks";
  finish(f);
  EXPECT_EQ(render(hello), before) << "the smaller input renders as before";
  const std::vector<uint8_t> after = render(bigger);  // the pending glyphs went up with that frame
  EXPECT_NE(after, before);
  shutDown();
}

// GlyphUploads::InCommandBuffer: out of memory while recording the uploads is met before
// anything is recorded or changed; the frame draws nothing, and the next one uploads it all
// and draws what the one-shot path draws.
TEST_F(Faults, OutOfMemoryRecordingGlyphUploadsChangesNothing) {
  Registry bigger;
  addText(bigger, "Hello, limits", sans);
  addText(bigger, ideographs(100), cjk);
  const std::vector<uint8_t> expected = render(bigger);  // the fixture's one-shot system
  TextPipelineDesc pd;
  pd.samples = VK_SAMPLE_COUNT_1_BIT;
  pd.renderer = Renderer::Mesh;  // compared byte for byte with the fixture's mesh-path image
  auto made = createTextSystem(*ctx, pd, TextSystemOptions{.glyphUploads = GlyphUploads::InCommandBuffer});
  ASSERT_TRUE(made) << made.error();
  TextSystem& recorded = **made;
  ASSERT_TRUE(addSystemFont(recorded, fonts::kDejaVuSans) && addSystemFont(recorded, fonts::kNotoSansCjk));
  // Two frames: out of memory at the first allocation, then the same frame again.
  std::vector<uint8_t> image;
  for (int attempt = 0; attempt < 2; ++attempt) {
    Frame& f = beginFrame(*ctx, ring);
    prepareText(*ctx, recorded, bigger, view);  // no queue, nothing to fail
    if (attempt == 0) {
      arm("vkAllocateMemory", 1, VK_ERROR_OUT_OF_DEVICE_MEMORY);
      EXPECT_VULKAN_ERROR(recordTextUploads(*ctx, f.cmd, FrameUpload{&f.upload}, recorded),
                          VK_ERROR_OUT_OF_DEVICE_MEMORY, "vkAllocateMemory failed");
      EXPECT_EQ(gpuGlyphTables(recorded).uploaded.glyphlets, 0u) << "nothing counts as uploaded";
      EXPECT_EQ(gpuGlyphTables(recorded).glyphlets.buffer, VK_NULL_HANDLE) << "no table was made";
    } else {
      recordTextUploads(*ctx, f.cmd, FrameUpload{&f.upload}, recorded);
    }
    beginRendering(*ctx, f.cmd, target, ClearValues{});
    recordTextDraw(*ctx, f.cmd, recorded);
    EXPECT_EQ(textStats(recorded).draws, attempt == 0 ? 0u : 1u);
    image = finish(f);
  }
  EXPECT_EQ(image, expected);
  destroyTextSystem(*ctx, recorded);
  made->reset();
  shutDown();
}

// The device is lost while a glyph table grows (the wait before copying the old table): the
// new buffer is released, the error names the table, and teardown is clean.
TEST_F(Faults, DeviceLostGrowingTheGlyphTablesLeaksNothing) {
  render(hello);
  Registry bigger;
  addText(bigger, ideographs(400), cjk);
  arm("vkQueueWaitIdle", 1, VK_ERROR_DEVICE_LOST);
  Frame& f = beginFrame(*ctx, ring);
  EXPECT_VULKAN_ERROR(prepareText(*ctx, *sys, bigger, view), VK_ERROR_DEVICE_LOST,
                      "vkQueueWaitIdle failed: VK_ERROR_DEVICE_LOST while growing the glyphlet table");
  EXPECT_TRUE(f.submitted == false);
  shutDown();
}

}  // namespace
}  // namespace meshtext::test
