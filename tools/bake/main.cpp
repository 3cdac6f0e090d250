// meshtext-bake: builds glyphs of a font ahead of time into a baked glyph file
// (meshtext/baked_glyphs.h), which loadBakedGlyphs loads without building, also in a build
// without the glyph builder (MESHTEXT_GLYPH_BUILDER=OFF).
//
//   meshtext-bake FONT -o FILE [--face N] [--instance I] [--text S]... [--codepoints A-B,...] [--all]
//   meshtext-bake --help    (kUsage: every option, its value and default)
//
// --text lays the string out as the text system does (HarfBuzz shaping, the font's instance),
// so the ligatures and contextual forms it would draw are baked.
// The build options are the text system's for the font (MeshOptions with
// curveToleranceUnits(unitsPerEm)), the ones loadBakedGlyphs accepts.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../cpu_time.h"
#include "meshtext/text.h"

using namespace meshtext;

namespace {

constexpr const char* kUsage =
    "usage: meshtext-bake FONT -o FILE [--face N] [--instance I] [--text S]... [--codepoints A-B,...] [--all]\n"
    "Builds glyphs of FONT and writes them to FILE, a baked glyph file (meshtext/baked_glyphs.h) that\n"
    "loadBakedGlyphs(system, font, FILE) loads for the same font file, face and instance. Glyph 0 (.notdef)\n"
    "is always baked. Prints one line: FILE: glyphs=G failed=F bytes=B build_ms=T load_ms=L ratio=R\n"
    "identity_ms=I: T the CPU time of building the glyphs and installing them into empty glyph tables\n"
    "(what the text system does on first use), L of reading the written file back and installing its glyphs\n"
    "into other empty tables (what loadBakedGlyphs does), R = T / L, I of hashing the font file for its\n"
    "identity, once per font and not in L (thread CPU time: the machines are shared).\n"
    "\n"
    "  -o FILE                the baked file to write (required)\n"
    "  --face N               the face of a collection (default 0)\n"
    "  --instance I           a variable font's named instance (\"Bold\") or axis values (\"wght=700,opsz=32\")\n"
    "                         (default: the default instance)\n"
    "  --text S               the glyphs of string S as the text system lays it out in FONT (HarfBuzz\n"
    "                         shaping: ligatures, contextual forms); may be given several times\n"
    "  --codepoints A-B,...   the glyphs of these code points through the character map, hexadecimal, each a\n"
    "                         single code point or a range (\"20-7E,A0-17F\")\n"
    "  --all                  every glyph of the font\n"
    "  -h, --help             print this help and exit\n"
    "Exit codes: 0 written (glyphs that could not be built are left out and named on stderr), 1 the font could\n"
    "not be loaded or FILE written, 2 bad arguments.\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "meshtext-bake: %s\n%s", why.c_str(), kUsage);
  return 2;
}

struct Args {
  std::string font, out, instance, codepoints;
  uint32_t face = 0;
  std::vector<std::string> texts;
  bool all = false;
};

// Parses "A-B,C" (hexadecimal) into code points; false on a malformed list.
bool parseCodepoints(const std::string& list, std::vector<char32_t>& out) {
  size_t pos = 0;
  while (pos < list.size()) {
    const size_t comma = std::min(list.find(',', pos), list.size());
    const std::string item = list.substr(pos, comma - pos);
    const size_t dash = item.find('-');
    char* end = nullptr;
    const unsigned long a = std::strtoul(item.c_str(), &end, 16);
    if (end == item.c_str() || (dash == std::string::npos ? *end != 0 : end != item.c_str() + dash)) return false;
    unsigned long b = a;
    if (dash != std::string::npos) {
      b = std::strtoul(item.c_str() + dash + 1, &end, 16);
      if (end == item.c_str() + dash + 1 || *end != 0) return false;
    }
    if (a > b || b > 0x10FFFF) return false;
    for (unsigned long c = a; c <= b; ++c) out.push_back(char32_t(c));
    pos = comma + 1;
  }
  return true;
}

// 0: parsed; else the exit code (the help printed, or a bad argument).
int parseArgs(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "-h" || arg == "--help") return std::fputs(kUsage, stdout), -1;
    if (arg == "--all") {
      a.all = true;
    } else if (arg == "-o" || arg == "--face" || arg == "--instance" || arg == "--text" || arg == "--codepoints") {
      if (!hasValue) return usage(arg + " needs a value");
      const std::string v = argv[++i];
      if (arg == "-o") a.out = v;
      if (arg == "--instance") a.instance = v;
      if (arg == "--text") a.texts.push_back(v);
      if (arg == "--codepoints") a.codepoints += (a.codepoints.empty() ? "" : ",") + v;
      if (arg == "--face") a.face = uint32_t(std::strtoul(v.c_str(), nullptr, 10));
    } else if (!arg.empty() && arg[0] == '-') {
      return usage("unknown option " + arg);
    } else if (a.font.empty()) {
      a.font = arg;
    } else {
      return usage("a second font " + arg + " (one font per file)");
    }
  }
  if (a.font.empty()) return usage("no font given");
  if (a.out.empty()) return usage("no output file given (-o FILE)");
  return 0;
}

// The glyphs of `utf8` as the text system lays it out in this font alone (layoutParagraphs:
// itemization, bidi, shaping with HarfBuzz; wrapping and alignment change no glyph).
Status textGlyphs(const Font& font, const Args& a, const std::string& utf8, std::vector<uint32_t>& ids) {
  Expected<ShapingFont> shaping = createShapingFont(fontBytes(font), a.face, a.font);
  if (!shaping) return Error{shaping.error()};
  Status instance = a.instance.empty() ? Status{Ok{}} : setShapingInstance(*shaping, a.instance, a.font);
  if (instance) {
    const LayoutFont chain[1] = {{&*shaping}};
    TextLayout layout;
    layoutParagraphs(chain, utf8, {}, layout);
    for (const GlyphPlacement& g : layout.glyphs) ids.push_back(g.glyphId);
  }
  destroyShapingFont(*shaping);
  return instance;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (const int rc = parseArgs(argc, argv, a)) return rc < 0 ? 0 : rc;
  std::vector<char32_t> codepoints;
  if (!parseCodepoints(a.codepoints, codepoints)) return usage("bad --codepoints list '" + a.codepoints + "'");
  Expected<Font> font = loadFont(a.font, FontOptions{a.face, a.instance});
  if (!font) return std::fprintf(stderr, "meshtext-bake: %s\n", font.error().c_str()), 1;
  std::vector<uint32_t> ids{0};
  for (uint32_t id = 0; a.all && id < font->glyphCount; ++id) ids.push_back(id);
  for (char32_t c : codepoints) ids.push_back(glyphForCodepoint(*font, c));
  for (const std::string& t : a.texts)
    if (Status s = textGlyphs(*font, a, t, ids); !s)
      return std::fprintf(stderr, "meshtext-bake: %s\n", s.error().c_str()), 1;
  MeshOptions options;
  options.tolerance = curveToleranceUnits(font->unitsPerEm);
  std::vector<GlyphBuildError> errors;
  const double t0 = cpuSeconds();
  const BakedGlyphs baked = bakeGlyphs(*font, options, ids, &errors);
  GlyphTables built;
  FontSlot builtSlot = addFont(built, *font);
  installBakedGlyphs(built, builtSlot, baked);
  const double buildSeconds = cpuSeconds() - t0;
  for (const GlyphBuildError& e : errors) std::fprintf(stderr, "meshtext-bake: %s\n", e.message.c_str());
  const std::vector<uint8_t> bytes = writeBakedGlyphs(baked);
  std::FILE* f = std::fopen(a.out.c_str(), "wb");
  const bool written = f && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (f && std::fclose(f) != 0) return std::fprintf(stderr, "meshtext-bake: %s: cannot write\n", a.out.c_str()), 1;
  if (!written) return std::fprintf(stderr, "meshtext-bake: %s: cannot write\n", a.out.c_str()), 1;
  // The font's identity is hashed once per face (a Font keeps it; bakeGlyphs made it): timed
  // on a face of its own.
  Expected<Font> fresh = reopenFont(*font);
  if (!fresh) return std::fprintf(stderr, "meshtext-bake: %s\n", fresh.error().c_str()), 1;
  const double t1 = cpuSeconds();
  fontIdentity(*fresh);
  const double identitySeconds = cpuSeconds() - t1;
  const double t2 = cpuSeconds();
  Expected<BakedGlyphs> back = readBakedGlyphs(bytes, a.out, &*font, &options);
  if (!back) return std::fprintf(stderr, "meshtext-bake: %s\n", back.error().c_str()), 1;
  GlyphTables tables;
  FontSlot slot = addFont(tables, *font);
  installBakedGlyphs(tables, slot, *back);
  const double loadSeconds = cpuSeconds() - t2;
  std::printf("%s: glyphs=%zu failed=%zu bytes=%zu build_ms=%.2f load_ms=%.3f ratio=%.1f identity_ms=%.2f\n",
              a.out.c_str(), baked.glyphs.size(), errors.size(), bytes.size(), 1e3 * buildSeconds, 1e3 * loadSeconds,
              buildSeconds / std::max(loadSeconds, 1e-9), 1e3 * identitySeconds);
  return 0;
}
