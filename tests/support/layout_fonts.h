// Fonts loaded for layout tests: a fallback chain (meshtext/layout.h LayoutFont) over fonts
// that live as long as this object.
#pragma once

#include <gtest/gtest.h>

#include <deque>
#include <initializer_list>
#include <vector>

#include "meshtext/text.h"

namespace meshtext::test {

struct LayoutFonts {
  std::vector<Font> fonts;
  std::deque<ShapingFont> shaping;  // a deque: chains point at its elements, which must not move
  LayoutFonts() = default;
  LayoutFonts(const LayoutFonts&) = delete;
  LayoutFonts& operator=(const LayoutFonts&) = delete;
  ~LayoutFonts() {
    for (auto& s : shaping) destroyShapingFont(s);
  }
  // The chain of `paths` in order; a font that fails to load fails the test and ends the chain.
  std::vector<LayoutFont> chain(std::initializer_list<const char*> paths) {
    std::vector<LayoutFont> c;
    for (const char* p : paths) {
      auto f = loadFont(p);
      EXPECT_TRUE(f) << f.error();
      if (!f) return c;
      fonts.push_back(*f);
      auto s = createShapingFont(fontBytes(fonts.back()), 0, p);
      EXPECT_TRUE(s) << s.error();
      if (!s) return c;
      shaping.push_back(*s);
      c.push_back({&shaping.back()});
    }
    return c;
  }
};

}  // namespace meshtext::test
