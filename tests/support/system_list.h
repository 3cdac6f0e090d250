// Text systems a test made, destroyed before the context goes (each needs its Vulkan objects
// released first). Header-only and free of the test support library, for tests that link only
// the validated context (test_baked).
#pragma once

#include <vector>

#include "meshtext/text_system.h"

namespace meshtext::test {

inline void destroySystems(const Context& ctx, std::vector<TextSystemPtr>& systems) {
  for (TextSystemPtr& s : systems)
    if (s) destroyTextSystem(ctx, *s);
  systems.clear();
}

}  // namespace meshtext::test
