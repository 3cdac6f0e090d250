#include "vk_test.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <unordered_map>

namespace meshtext::test {

namespace {

std::unique_ptr<Context> g_context;
std::string g_contextError;
bool g_tried = false;

std::mutex g_countMutex;
std::unordered_map<VkCommandBuffer, CommandCounts> g_counts;
VulkanFunctions g_real;  // the entries the counter forwards to

template <class M>
void bump(VkCommandBuffer cmd, M member) {
  std::lock_guard<std::mutex> lock(g_countMutex);
  (g_counts[cmd].*member)++;
}

VKAPI_ATTR VkResult VKAPI_CALL countingBegin(VkCommandBuffer cmd, const VkCommandBufferBeginInfo* info) {
  {
    std::lock_guard<std::mutex> lock(g_countMutex);
    g_counts[cmd] = CommandCounts{};
  }
  return g_real.BeginCommandBuffer(cmd, info);
}
VKAPI_ATTR void VKAPI_CALL countingDraw(VkCommandBuffer c, uint32_t a, uint32_t b, uint32_t d, uint32_t e) {
  bump(c, &CommandCounts::draws);
  g_real.CmdDraw(c, a, b, d, e);
}
VKAPI_ATTR void VKAPI_CALL countingDrawIndexed(VkCommandBuffer c, uint32_t a, uint32_t b, uint32_t d, int32_t e,
                                               uint32_t f) {
  bump(c, &CommandCounts::draws);
  g_real.CmdDrawIndexed(c, a, b, d, e, f);
}
VKAPI_ATTR void VKAPI_CALL countingDrawIndirect(VkCommandBuffer c, VkBuffer b, VkDeviceSize o, uint32_t n, uint32_t s) {
  bump(c, &CommandCounts::indirectDraws);
  g_real.CmdDrawIndirect(c, b, o, n, s);
}
VKAPI_ATTR void VKAPI_CALL countingDrawIndexedIndirect(VkCommandBuffer c, VkBuffer b, VkDeviceSize o, uint32_t n,
                                                       uint32_t s) {
  bump(c, &CommandCounts::indirectDraws);
  g_real.CmdDrawIndexedIndirect(c, b, o, n, s);
}
VKAPI_ATTR void VKAPI_CALL countingDrawIndirectCount(VkCommandBuffer c, VkBuffer b, VkDeviceSize o, VkBuffer cb,
                                                     VkDeviceSize co, uint32_t n, uint32_t s) {
  bump(c, &CommandCounts::indirectDraws);
  g_real.CmdDrawIndirectCount(c, b, o, cb, co, n, s);
}
VKAPI_ATTR void VKAPI_CALL countingDrawIndexedIndirectCount(VkCommandBuffer c, VkBuffer b, VkDeviceSize o, VkBuffer cb,
                                                            VkDeviceSize co, uint32_t n, uint32_t s) {
  bump(c, &CommandCounts::indirectDraws);
  g_real.CmdDrawIndexedIndirectCount(c, b, o, cb, co, n, s);
}
VKAPI_ATTR void VKAPI_CALL countingMesh(VkCommandBuffer c, uint32_t x, uint32_t y, uint32_t z) {
  bump(c, &CommandCounts::meshDraws);
  g_real.CmdDrawMeshTasksEXT(c, x, y, z);
}
VKAPI_ATTR void VKAPI_CALL countingMeshIndirect(VkCommandBuffer c, VkBuffer b, VkDeviceSize o, uint32_t n, uint32_t s) {
  bump(c, &CommandCounts::meshDraws);
  g_real.CmdDrawMeshTasksIndirectEXT(c, b, o, n, s);
}
VKAPI_ATTR void VKAPI_CALL countingMeshIndirectCount(VkCommandBuffer c, VkBuffer b, VkDeviceSize o, VkBuffer cb,
                                                     VkDeviceSize co, uint32_t n, uint32_t s) {
  bump(c, &CommandCounts::meshDraws);
  g_real.CmdDrawMeshTasksIndirectCountEXT(c, b, o, cb, co, n, s);
}
VKAPI_ATTR void VKAPI_CALL countingDispatch(VkCommandBuffer c, uint32_t x, uint32_t y, uint32_t z) {
  bump(c, &CommandCounts::dispatches);
  g_real.CmdDispatch(c, x, y, z);
}
VKAPI_ATTR void VKAPI_CALL countingDispatchIndirect(VkCommandBuffer c, VkBuffer b, VkDeviceSize o) {
  bump(c, &CommandCounts::dispatches);
  g_real.CmdDispatchIndirect(c, b, o);
}

// Destroys the context after the last test and fails the run on any message seen while
// creating or destroying it (those fall outside every test's SetUp/TearDown).
class VulkanEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    if (!g_context) return;
    ValidationLog* log = g_context->validation.get();
    const uint32_t before = log->count;
    destroyContext(*g_context);
    if (log->count != before) ADD_FAILURE() << (log->count - before) << " validation message(s) at context destruction";
    g_context.reset();
  }
};
[[maybe_unused]] ::testing::Environment* const g_environment =
    ::testing::AddGlobalTestEnvironment(new VulkanEnvironment);

}  // namespace

void installCommandCounter(Context& ctx) {
  if (ctx.vk.BeginCommandBuffer == countingBegin) return;
  g_real = ctx.vk;
  ctx.vk.BeginCommandBuffer = countingBegin;
  ctx.vk.CmdDraw = countingDraw;
  ctx.vk.CmdDrawIndexed = countingDrawIndexed;
  ctx.vk.CmdDrawIndirect = countingDrawIndirect;
  ctx.vk.CmdDrawIndexedIndirect = countingDrawIndexedIndirect;
  ctx.vk.CmdDrawIndexedIndirectCount = countingDrawIndexedIndirectCount;
  ctx.vk.CmdDrawIndirectCount = countingDrawIndirectCount;
  ctx.vk.CmdDrawMeshTasksEXT = countingMesh;
  ctx.vk.CmdDrawMeshTasksIndirectEXT = countingMeshIndirect;
  ctx.vk.CmdDrawMeshTasksIndirectCountEXT = countingMeshIndirectCount;
  ctx.vk.CmdDispatch = countingDispatch;
  ctx.vk.CmdDispatchIndirect = countingDispatchIndirect;
}

CommandCounts recordedCommands(VkCommandBuffer cmd) {
  std::lock_guard<std::mutex> lock(g_countMutex);
  auto it = g_counts.find(cmd);
  return it == g_counts.end() ? CommandCounts{} : it->second;
}

Context* context() {
  if (!g_tried) {
    g_tried = true;
    ContextOptions options;
    options.validation = true;
    auto created = createContext(options);
    if (created) {
      g_context = std::move(*created);
      installCommandCounter(*g_context);
      if (g_context->validation->count)
        ADD_FAILURE() << g_context->validation->count << " validation message(s) while creating the context: "
                      << g_context->validation->messages.front();
    } else {
      g_contextError = created.error();
    }
  }
  if (!g_context) ADD_FAILURE() << "no Vulkan context: " << g_contextError;
  return g_context.get();
}

CapturedFrame captureFrame(Context& ctx, FrameRing& ring, RenderTarget& target,
                           const std::function<void(Frame&)>& record, const ClearValues& clear) {
  CapturedFrame r;
  auto query = createPipelineStatsQuery(ctx);
  EXPECT_TRUE(query) << query.error();
  Frame& f = beginFrame(ctx, ring);
  if (query) resetPipelineStats(ctx, f.cmd, *query);
  beginRendering(ctx, f.cmd, target, clear);
  if (query) beginPipelineStats(ctx, f.cmd, *query);
  record(f);
  if (query) endPipelineStats(ctx, f.cmd, *query);
  endRendering(ctx, f.cmd, target);
  recordReadback(ctx, f.cmd, target);
  r.counts = recordedCommands(f.cmd);
  const CpuTimer timer;
  submitFrame(ctx, ring, f);
  waitFrames(ctx, ring);
  r.submitToFenceMs = timer.elapsedMs();
  r.rgba = readPixels(ctx, target);
  if (query) {
    r.stats = readPipelineStats(ctx, *query);
    destroyPipelineStatsQuery(ctx, *query);
  }
  return r;
}

std::string runCommand(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  char buf[4096];
  size_t n;
  while (pipe && (n = fread(buf, 1, sizeof buf, pipe.get())) > 0) out.append(buf, n);
  return out;
}

std::string outputDir() {
  const char* env = std::getenv("MESHTEXT_TEST_OUTPUT");
  std::string dir = env ? env : MESHTEXT_TEST_OUTPUT_DEFAULT;
  std::filesystem::create_directories(dir);
  return dir;
}

void VulkanTest::SetUp() {
  ctx = context();
  // A fatal failure, so the test body does not run without a device (a skip would not
  // stop it: gtest runs the body of a skipped test that also has a failure).
  if (!ctx) GTEST_FAIL() << "no Vulkan context";
  validationBefore_ = ctx->validation->count;
}

void VulkanTest::TearDown() {
  if (!ctx) return;
  ctx->vk.DeviceWaitIdle(ctx->device);
  const uint32_t now = ctx->validation->count;
  if (now != validationBefore_) {
    std::string all;
    for (const std::string& m : ctx->validation->messages) all += "\n  " + m;
    ADD_FAILURE() << (now - validationBefore_) << " validation message(s) during this test:" << all;
  }
}

}  // namespace meshtext::test
