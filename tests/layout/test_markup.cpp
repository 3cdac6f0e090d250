// The markup parser (meshtext/rich_text.h, "Markup"): every tag, nesting, escapes, the family's
// faces and faux flags, and every kind of bad markup with its byte offset, drawn as literal text.
#include <gtest/gtest.h>

#include "meshtext/rich_text.h"

namespace meshtext {
namespace {

// The spans as "begin-end:what" for compact comparisons.
std::string describe(const MarkedUpText& m) {
  std::string s;
  for (const TextSpan& t : m.spans) {
    s += std::to_string(t.begin) + "-" + std::to_string(t.end) + ":";
    if (t.hasColor) {
      char b[32];
      std::snprintf(b, sizeof b, "c%02x%02x%02x%02x", int(std::lround(t.color[0] * 255)),
                    int(std::lround(t.color[1] * 255)), int(std::lround(t.color[2] * 255)),
                    int(std::lround(t.color[3] * 255)));
      s += b;
    }
    if (t.font.valid()) s += "f" + std::to_string(t.font.index);
    if (t.fauxBold) s += "B";
    if (t.fauxItalic) s += "I";
    if (t.size > 0) s += "s" + std::to_string(int(t.size));
    if (t.sizeScale != 1) s += "x" + std::to_string(int(std::lround(t.sizeScale * 100)));
    if (t.decorations & kUnderline) s += "u";
    if (t.decorations & kStrikethrough) s += "S";
    if (t.icon.valid()) s += "i" + std::to_string(t.icon.index);
    s += " ";
  }
  return s;
}

MarkupFonts family() {
  MarkupFonts f;
  f.regular = FontId{0};
  f.bold = FontId{1};
  f.italic = FontId{2};
  f.boldItalic = FontId{3};
  f.icons.push_back({"key", ArtId{5}, 1.2f});
  return f;
}

TEST(Markup, EveryTag) {
  const MarkupFonts f = family();
  struct Case {
    const char* markup;
    const char* text;
    const char* spans;
  };
  const Case cases[] = {
      {"a<color=#ff0000>red</color>b", "aredb", "1-4:cff0000fff0 "},
      {"<color=#11223344>x</color>", "x", "0-1:c11223344f0 "},
      {"<color=orange>x</color>", "x", "0-1:cffa500fff0 "},
      {"<b>bold</b>", "bold", "0-4:f1 "},
      {"<i>it</i>", "it", "0-2:f2 "},
      {"<b><i>bi</i></b>", "bi", "0-2:f3 "},
      {"<size=24>big</size>", "big", "0-3:f0s24 "},
      {"<size=150%>big</size>", "big", "0-3:f0x150 "},
      {"<u>under</u>", "under", "0-5:f0u "},
      {"<s>strike</s>", "strike", "0-6:f0S "},
      {"a<icon=key>b",
       "a\xEF\xBF\xBC"
       "b",
       "1-4:f0i5 "},
      {"&lt;b&gt; &amp; Tom & Jerry", "<b> & Tom & Jerry", ""},
  };
  for (const Case& c : cases) {
    const MarkedUpText m = parseMarkup(c.markup, f);
    EXPECT_EQ(m.utf8, c.text) << c.markup;
    EXPECT_EQ(describe(m), c.spans) << c.markup;
    EXPECT_TRUE(m.errors.empty()) << c.markup << ": " << (m.errors.empty() ? "" : m.errors[0].message);
  }
  EXPECT_NEAR(parseMarkup("<icon=key>", f).spans[0].iconEm, 1.2f, 0);
}

TEST(Markup, NestingMergesAndRestoresStyles) {
  const MarkupFonts f = family();
  const MarkedUpText m = parseMarkup("<size=20>A<color=red>B<size=50%>C</size><u>D</u></color>E</size>F", f);
  EXPECT_EQ(m.utf8, "ABCDEF");
  EXPECT_EQ(describe(m), "0-1:f0s20 1-2:cff0000fff0s20 2-3:cff0000fff0s20x50 3-4:cff0000fff0s20u 4-5:f0s20 ");
  EXPECT_TRUE(m.errors.empty());
  // An absolute size inside a percentage replaces it; a percentage of a percentage multiplies.
  EXPECT_EQ(describe(parseMarkup("<size=200%><size=25%>a</size><size=10>b</size></size>", f)), "0-1:f0x50 1-2:f0s10 ");
  // 200% of 50% is the enclosing size again: no span.
  EXPECT_EQ(describe(parseMarkup("<size=200%><size=50%>a</size></size>", f)), "");
  // Adjacent equal styles merge into one span.
  EXPECT_EQ(describe(parseMarkup("<b>a</b><b>b</b>", f)), "0-2:f1 ");
}

TEST(Markup, FamiliesWithoutFacesSetFauxFlags) {
  MarkupFonts f;
  f.regular = FontId{0};
  EXPECT_EQ(describe(parseMarkup("<b>x</b><i>y</i><b><i>z</i></b>", f)), "0-1:f0B 1-2:f0I 2-3:f0BI ");
  f.italic = FontId{2};
  EXPECT_EQ(describe(parseMarkup("<b><i>z</i></b>", f)), "0-1:f2B ");
  f.italic = FontId{};
  f.bold = FontId{1};
  EXPECT_EQ(describe(parseMarkup("<i><b>z</b></i>", f)), "0-1:f1I ");
  // No family at all: the component's font (not set) and the flags.
  EXPECT_EQ(describe(parseMarkup("<b>x</b>", MarkupFonts{})), "0-1:B ");
}

TEST(Markup, BadMarkupIsReportedAtItsByteAndDrawnAsText) {
  const MarkupFonts f = family();
  struct Case {
    const char* markup;
    const char* text;
    uint32_t byte;
    const char* word;
  };
  const Case cases[] = {
      {"ab<b>never closed", "ab<b>never closed", 2, "never closed"},
      {"x<blink>y</blink>", "x<blink>y</blink>", 1, "unknown tag"},
      {"x<color=#12345>y</color>", "x<color=#12345>y</color>", 1, "bad colour"},
      {"x<color=mauve>y</color>", "x<color=mauve>y</color>", 1, "bad colour"},
      {"<b>x<i>y</b></i>", "<b>xy</b>", 8, "does not close"},
      {"x</u>", "x</u>", 1, "closes no open tag"},
      {"<size=-3>x</size>", "<size=-3>x</size>", 0, "bad size"},
      {"<size=abc%>x</size>", "<size=abc%>x</size>", 0, "bad size"},
      {"<icon=lock>", "<icon=lock>", 0, "unknown icon"},
      {"<color>x</color>", "<color>x</color>", 0, "needs a value"},
      {"<b=1>x</b>", "<b=1>x</b>", 0, "takes no value"},
      {"a < b", "a < b", 2, "starts no tag"},
      {"fish &chips; ok", "fish &chips; ok", 5, "unknown escape"},
      {"<B>x</B>", "<B>x</B>", 0, "unknown tag"},
      {"<icon=key></icon>", "\xEF\xBF\xBC</icon>", 10, "no closing tag"},
  };
  for (const Case& c : cases) {
    const MarkedUpText m = parseMarkup(c.markup, f);
    EXPECT_EQ(m.utf8, c.text) << c.markup;
    ASSERT_FALSE(m.errors.empty()) << c.markup;
    bool found = false;
    for (const MarkupError& e : m.errors) found |= e.byte == c.byte && e.message.find(c.word) != std::string::npos;
    EXPECT_TRUE(found) << c.markup << ": first error at " << m.errors[0].byte << ": " << m.errors[0].message;
  }
  // The mismatched case: </b> is literal, <i> pairs with </i>, so <b> is never closed.
  const MarkedUpText m = parseMarkup("<b>x<i>y</b></i>", f);
  ASSERT_EQ(m.errors.size(), 2u);
  EXPECT_EQ(m.errors[0].byte, 0u);    // sorted by byte: "<b> is never closed" first
  EXPECT_EQ(describe(m), "4-9:f2 ");  // "y" and the literal "</b>" inside <i>
}

}  // namespace
}  // namespace meshtext
