// Test support: one Vulkan context per test process with validation on, a fixture that
// fails any test during which a validation message arrived, and a command counter that
// wraps the engine's function table to count the draws and dispatches recorded into each
// command buffer (reset when the command buffer is begun, so "per frame").
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "meshtext/engine.h"

namespace meshtext::test {

// The process-wide context: validation on, command counter installed. Fails the calling
// test (and returns nullptr) when no device fits.
Context* context();

struct CommandCounts {
  uint32_t draws = 0;          // vkCmdDraw + vkCmdDrawIndexed
  uint32_t indirectDraws = 0;  // vkCmdDraw*Indirect*, vertex pipeline
  uint32_t meshDraws = 0;      // vkCmdDrawMeshTasks*EXT
  uint32_t dispatches = 0;     // vkCmdDispatch*
  uint32_t total() const { return draws + indirectDraws + meshDraws + dispatches; }
};
// Counts recorded into `cmd` since it was last begun.
CommandCounts recordedCommands(VkCommandBuffer cmd);
// Wraps the draw/dispatch entries of ctx.vk (idempotent). context() does this.
void installCommandCounter(Context& ctx);

// One frame into `target`: cleared, `record(frame)` inside rendering between the begin and
// end of a pipeline-statistics query, the resolved image read back after the frame's fence.
struct CapturedFrame {
  std::vector<uint8_t> rgba;  // RGBA8, top row first
  CommandCounts counts;       // recorded into the frame's command buffer
  PipelineStats stats;
  double submitToFenceMs = 0;  // CPU clock: the GPU's work on a CPU device such as lavapipe
};
CapturedFrame captureFrame(Context& ctx, FrameRing& ring, RenderTarget& target,
                           const std::function<void(Frame&)>& record, const ClearValues& clear = {});

// Runs a shell command and returns what it printed on stdout.
std::string runCommand(const std::string& command);

// Where tests write images (diffs on failure): $MESHTEXT_TEST_OUTPUT or build/test-output.
std::string outputDir();

class VulkanTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  Context* ctx = nullptr;

 private:
  uint32_t validationBefore_ = 0;
};

}  // namespace meshtext::test
