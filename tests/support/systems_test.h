// A Vulkan test that makes text systems of DejaVu Sans (createTestTextSystem) and destroys
// them before the context goes.
#pragma once

#include <vector>

#include "support/system_list.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {

class TextSystemsTest : public VulkanTest {
 protected:
  void TearDown() override {
    destroySystems(*ctx, systems);
    VulkanTest::TearDown();
  }
  // Null (and a test failure) when it cannot be made; `font` is its DejaVu Sans.
  TextSystem* makeSystem(const TextPipelineDesc& desc = {}) {
    systems.push_back(createTestTextSystem(*ctx, font, desc));
    return systems.back().get();
  }
  std::vector<TextSystemPtr> systems;
  FontId font;
};

}  // namespace meshtext::test
