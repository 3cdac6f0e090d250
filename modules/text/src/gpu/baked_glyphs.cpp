// Baked glyph files (meshtext/baked_glyphs.h has the format): written from built glyphs, read
// back with every count, range, index and checksum checked before anything is used, so that a
// truncated, corrupted or foreign file is an Error naming the byte where it went wrong.
#include "meshtext/baked_glyphs.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

namespace meshtext {

namespace {

constexpr char kMagic[8] = {'M', 'T', 'G', 'L', 'Y', 'P', 'H', 'S'};
constexpr size_t kHeaderBytes = 32, kSectionEntryBytes = 24, kFontFixedBytes = 56;
enum Section { kFont, kGlyf, kVert, kTris, kGlts, kBndy };
constexpr char kTags[kBakedSections][5] = {"FONT", "GLYF", "VERT", "TRIS", "GLTS", "BNDY"};
constexpr uint64_t kRecordBytes[kBakedSections] = {1, 36, 8, 4, 16, 24};

// ---- Little-endian bytes ----------------------------------------------------------------------

void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}
void put64(std::vector<uint8_t>& out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(uint8_t(v >> (8 * i)));
}
void putFloat(std::vector<uint8_t>& out, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  put32(out, v);
}
void putDouble(std::vector<uint8_t>& out, double d) {
  uint64_t v;
  std::memcpy(&v, &d, 8);
  put64(out, v);
}
uint32_t get32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint64_t get64(const uint8_t* p) { return uint64_t(get32(p)) | uint64_t(get32(p + 4)) << 32; }
float getFloat(const uint8_t* p) {
  const uint32_t v = get32(p);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}
double getDouble(const uint8_t* p) {
  const uint64_t v = get64(p);
  double d;
  std::memcpy(&d, &v, 8);
  return d;
}

// ---- Writing ------------------------------------------------------------------------------------

std::vector<uint8_t> fontSection(const BakedGlyphs& b) {
  std::vector<uint8_t> s;
  const FontIdentity& f = b.font;
  put32(s, b.unitsPerEm), put32(s, b.glyphCount), put32(s, f.faceIndex), put32(s, uint32_t(f.coordinates.size()));
  put64(s, f.fileSize), put64(s, f.fileHash);
  putDouble(s, b.options.tolerance);
  put32(s, uint32_t(b.options.maxSplitRounds)), put32(s, uint32_t(f.family.size())), put32(s, uint32_t(f.style.size()));
  put32(s, 0);
  for (int32_t c : f.coordinates) put32(s, uint32_t(c));
  s.insert(s.end(), f.family.begin(), f.family.end());
  s.insert(s.end(), f.style.begin(), f.style.end());
  return s;
}

// The five glyph sections, each glyph's data appended after the ones before.
void glyphSections(const BakedGlyphs& b, std::vector<uint8_t> (&s)[kBakedSections]) {
  uint32_t first[4] = {0, 0, 0, 0};  // vertices, triangles, glyphlets, curves
  for (const BakedGlyph& g : b.glyphs) {
    const GlyphletMesh& m = g.mesh;
    const uint32_t counts[4] = {uint32_t(m.vertices.size()), uint32_t(m.triangles.size()), uint32_t(m.glyphlets.size()),
                                uint32_t(m.boundary.size())};
    put32(s[kGlyf], g.id);
    for (int k = 0; k < 4; ++k) put32(s[kGlyf], first[k]), put32(s[kGlyf], counts[k]), first[k] += counts[k];
    for (const gpu::vec2& v : m.vertices) putFloat(s[kVert], v.x), putFloat(s[kVert], v.y);
    for (uint32_t t : m.triangles) put32(s[kTris], t);
    for (const gpu::GpuGlyphlet& gl : m.glyphlets)
      put32(s[kGlts], gl.vertexBase), put32(s[kGlts], gl.triangleBase), put32(s[kGlts], gl.vertexCount),
          put32(s[kGlts], gl.triangleCount);
    for (const BoundaryCurve& c : m.boundary)
      for (gpu::vec2 p : {c.a, c.c, c.b}) putFloat(s[kBndy], p.x), putFloat(s[kBndy], p.y);
  }
}

size_t aligned8(size_t n) { return (n + 7) & ~size_t(7); }

}  // namespace

std::vector<uint8_t> writeBakedGlyphs(const BakedGlyphs& baked) {
  std::vector<uint8_t> s[kBakedSections];
  s[kFont] = fontSection(baked);
  glyphSections(baked, s);
  std::vector<uint8_t> table;
  size_t offset = aligned8(kHeaderBytes + kBakedSections * kSectionEntryBytes);
  size_t offsets[kBakedSections];
  for (int i = 0; i < int(kBakedSections); ++i) {
    table.insert(table.end(), kTags[i], kTags[i] + 4);
    put32(table, uint32_t(s[i].size() / kRecordBytes[i]));
    put64(table, offset);
    put64(table, fnv1a64(s[i]));
    offsets[i] = offset;
    offset = aligned8(offset + s[i].size());
  }
  std::vector<uint8_t> out(kMagic, kMagic + 8);
  put32(out, kBakedVersion), put32(out, kBakedSections), put64(out, offset), put64(out, fnv1a64(table));
  out.insert(out.end(), table.begin(), table.end());
  for (int i = 0; i < int(kBakedSections); ++i) {
    out.resize(offsets[i], 0);
    out.insert(out.end(), s[i].begin(), s[i].end());
  }
  out.resize(offset, 0);
  return out;
}

// ---- Reading --------------------------------------------------------------------------------------

namespace {

struct SectionView {
  const uint8_t* data = nullptr;
  uint64_t offset = 0, count = 0;  // file offset of the first record; records
};

struct Reader {
  std::span<const uint8_t> bytes;
  const std::string& name;
  SectionView sections[kBakedSections];
  Error fail(uint64_t at, const std::string& what) const {
    return Error{name + ": byte " + std::to_string(at) + ": " + what};
  }
};

std::optional<Error> readHeader(Reader& r) {
  const std::span<const uint8_t> b = r.bytes;
  const size_t tableEnd = kHeaderBytes + kBakedSections * kSectionEntryBytes;
  if (b.size() < kHeaderBytes) return r.fail(b.size(), "truncated: the header needs 32 bytes");
  if (std::memcmp(b.data(), kMagic, 8) != 0) return r.fail(0, "not a meshtext baked glyph file (no MTGLYPHS magic)");
  const uint32_t version = get32(&b[8]);
  if (version != kBakedVersion)
    return r.fail(8, "version " + std::to_string(version) + ", this meshtext reads version " +
                         std::to_string(kBakedVersion));
  if (get32(&b[12]) != kBakedSections)
    return r.fail(12, std::to_string(get32(&b[12])) + " sections, version 1 has " + std::to_string(kBakedSections));
  if (get64(&b[16]) != b.size())
    return r.fail(16, "the header gives a file of " + std::to_string(get64(&b[16])) + " bytes, the file has " +
                          std::to_string(b.size()) + " (truncated or extended)");
  if (b.size() < tableEnd) return r.fail(b.size(), "truncated inside the section table");
  if (fnv1a64(b.subspan(kHeaderBytes, tableEnd - kHeaderBytes)) != get64(&b[24]))
    return r.fail(kHeaderBytes, "the section table's checksum does not match (corrupted)");
  return std::nullopt;
}

// Bytes [from, to) must be 0 (the padding before a section, or after the last one).
std::optional<Error> zeroPadding(const Reader& r, uint64_t from, uint64_t to) {
  for (uint64_t k = from; k < to && k < r.bytes.size(); ++k)
    if (r.bytes[k] != 0) return r.fail(k, "padding byte is " + std::to_string(r.bytes[k]) + ", not 0");
  return std::nullopt;
}

std::optional<Error> readSection(Reader& r, int i, uint64_t& end) {
  const uint64_t at = kHeaderBytes + uint64_t(i) * kSectionEntryBytes;
  const uint8_t* e = &r.bytes[at];
  if (std::memcmp(e, kTags[i], 4) != 0)
    return r.fail(at, std::string("section ") + std::to_string(i) + " is not " + kTags[i]);
  const uint64_t count = get32(e + 4), offset = get64(e + 8), size = count * kRecordBytes[i];
  // Sections follow one another, each at the next multiple of 8: every byte of the file is
  // the header's, the table's, a section's or zero padding, so any change to it is seen.
  if (offset != aligned8(end) || offset > r.bytes.size() || size > r.bytes.size() - offset)
    return r.fail(at + 8, std::string("section ") + kTags[i] + " at " + std::to_string(offset) + ", " +
                              std::to_string(size) + " bytes, is not where the previous section ends (" +
                              std::to_string(aligned8(end)) + ") or passes the file's end");
  if (std::optional<Error> pad = zeroPadding(r, end, offset)) return pad;
  if (fnv1a64(r.bytes.subspan(offset, size)) != get64(e + 16))
    return r.fail(offset, std::string("section ") + kTags[i] + "'s checksum does not match (corrupted)");
  r.sections[i] = {r.bytes.data() + offset, offset, count};
  end = offset + size;
  return std::nullopt;
}

std::optional<Error> readFont(const Reader& r, BakedGlyphs& out) {
  const SectionView& s = r.sections[kFont];
  if (s.count < kFontFixedBytes) return r.fail(s.offset, "the FONT section is shorter than 56 bytes");
  const uint8_t* p = s.data;
  out.unitsPerEm = get32(p), out.glyphCount = get32(p + 4);
  FontIdentity& f = out.font;
  f.faceIndex = get32(p + 8);
  const uint64_t axes = get32(p + 12);
  f.fileSize = get64(p + 16), f.fileHash = get64(p + 24);
  out.options.tolerance = getDouble(p + 32);
  out.options.maxSplitRounds = int(get32(p + 40));
  const uint64_t familyBytes = get32(p + 44), styleBytes = get32(p + 48);
  if (kFontFixedBytes + 4 * axes + familyBytes + styleBytes != s.count)
    return r.fail(s.offset + 12, "the FONT section's axis count and name lengths do not add up to its size");
  for (uint64_t a = 0; a < axes; ++a) f.coordinates.push_back(int32_t(get32(p + kFontFixedBytes + 4 * a)));
  const char* names = reinterpret_cast<const char*>(p + kFontFixedBytes + 4 * axes);
  f.family.assign(names, familyBytes);
  f.style.assign(names + familyBytes, styleBytes);
  if (out.unitsPerEm == 0) return r.fail(s.offset, "unitsPerEm is 0");
  return std::nullopt;
}

// One glyph's triangles and glyphlets: every glyphlet inside the glyph's ranges and within the
// GPU's limits, every triangle word's corners inside its glyphlet.
std::optional<Error> checkGlyphlets(const Reader& r, const GlyphletMesh& m, uint64_t at) {
  for (size_t k = 0; k < m.glyphlets.size(); ++k) {
    const gpu::GpuGlyphlet& g = m.glyphlets[k];
    const std::string which = "glyphlet " + std::to_string(k) + " of the glyph at GLYF byte " + std::to_string(at);
    if (g.vertexCount == 0 || g.vertexCount > MT_GLYPHLET_MAX_VERTICES || g.triangleCount == 0 ||
        g.triangleCount > MT_GLYPHLET_MAX_TRIANGLES)
      return r.fail(at, which + ": " + std::to_string(g.vertexCount) + " vertices, " + std::to_string(g.triangleCount) +
                            " triangles (1-64, 1-124)");
    if (uint64_t(g.vertexBase) + g.vertexCount > m.vertices.size() ||
        uint64_t(g.triangleBase) + g.triangleCount > m.triangles.size())
      return r.fail(at, which + " reaches past the glyph's vertices or triangles");
    for (uint32_t t = g.triangleBase; t < g.triangleBase + g.triangleCount; ++t) {
      const uint32_t w = m.triangles[t];
      const uint32_t a = w & 0xFF, c = (w >> 8) & 0xFF, b = (w >> 16) & 0xFF, type = (w >> 24) & 3, paint = w >> 26;
      if (a >= g.vertexCount || b >= g.vertexCount || c >= g.vertexCount || type > 2 || paint != 0)
        return r.fail(r.sections[kTris].offset + 4 * (uint64_t(&m.triangles[t] - m.triangles.data())),
                      which + ": triangle word " + std::to_string(t) + " names a vertex outside it or a bad type");
    }
  }
  return std::nullopt;
}

// Coordinates a glyph can have: finite and within 2^24 font units (band arithmetic stays finite).
bool finite(float x, float y) { return std::abs(x) <= 16777216.0f && std::abs(y) <= 16777216.0f; }

// Glyph `k` of the GLYF section: its ranges inside the data sections, its data copied out.
std::optional<Error> readGlyph(const Reader& r, uint64_t k, BakedGlyph& g) {
  const uint64_t at = r.sections[kGlyf].offset + 36 * k;
  const uint8_t* p = r.sections[kGlyf].data + 36 * k;
  g.id = get32(p);
  const int data[4] = {kVert, kTris, kGlts, kBndy};
  for (int d = 0; d < 4; ++d) {
    const uint64_t first = get32(p + 4 + 8 * d), count = get32(p + 8 + 8 * d);
    if (first + count > r.sections[data[d]].count)
      return r.fail(at + 4 + 8 * d, "glyph " + std::to_string(g.id) + ": its " + kTags[data[d]] + " range " +
                                        std::to_string(first) + " + " + std::to_string(count) +
                                        " passes the section's " + std::to_string(r.sections[data[d]].count) +
                                        " records");
  }
  GlyphletMesh& m = g.mesh;
  const uint8_t* v = r.sections[kVert].data + 8 * uint64_t(get32(p + 4));
  for (uint32_t i = 0; i < get32(p + 8); ++i) m.vertices.push_back({getFloat(v + 8 * i), getFloat(v + 8 * i + 4)});
  const uint8_t* t = r.sections[kTris].data + 4 * uint64_t(get32(p + 12));
  for (uint32_t i = 0; i < get32(p + 16); ++i) m.triangles.push_back(get32(t + 4 * i));
  const uint8_t* l = r.sections[kGlts].data + 16 * uint64_t(get32(p + 20));
  for (uint32_t i = 0; i < get32(p + 24); ++i)
    m.glyphlets.push_back({get32(l + 16 * i), get32(l + 16 * i + 4), get32(l + 16 * i + 8), get32(l + 16 * i + 12)});
  const uint8_t* c = r.sections[kBndy].data + 24 * uint64_t(get32(p + 28));
  for (uint32_t i = 0; i < get32(p + 32); ++i) {
    const uint8_t* q = c + 24 * i;
    m.boundary.push_back(
        {{getFloat(q), getFloat(q + 4)}, {getFloat(q + 8), getFloat(q + 12)}, {getFloat(q + 16), getFloat(q + 20)}});
  }
  for (const gpu::vec2& x : m.vertices)
    if (!finite(x.x, x.y))
      return r.fail(at, "glyph " + std::to_string(g.id) + ": a vertex is not finite or past 2^24 units");
  for (const BoundaryCurve& b : m.boundary)
    if (!finite(b.a.x, b.a.y) || !finite(b.c.x, b.c.y) || !finite(b.b.x, b.b.y))
      return r.fail(at, "glyph " + std::to_string(g.id) + ": a boundary curve is not finite or past 2^24 units");
  return checkGlyphlets(r, m, at);
}

std::optional<Error> readGlyphs(const Reader& r, BakedGlyphs& out) {
  const uint64_t n = r.sections[kGlyf].count;
  for (uint64_t k = 0; k < n; ++k) {
    BakedGlyph g;
    if (std::optional<Error> e = readGlyph(r, k, g)) return e;
    const uint64_t at = r.sections[kGlyf].offset + 36 * k;
    if (g.id >= out.glyphCount)
      return r.fail(at, "glyph id " + std::to_string(g.id) + " is past the font's " + std::to_string(out.glyphCount));
    if (!out.glyphs.empty() && g.id <= out.glyphs.back().id)
      return r.fail(at, "glyph id " + std::to_string(g.id) + " after " + std::to_string(out.glyphs.back().id) +
                            " (ids must increase)");
    out.glyphs.push_back(std::move(g));
  }
  return std::nullopt;
}

std::string identityText(const FontIdentity& f, uint32_t upem) {
  std::string coords;
  for (int32_t c : f.coordinates) coords += (coords.empty() ? "" : ",") + std::to_string(c / 65536.0);
  return "'" + f.family + " " + f.style + "' (" + std::to_string(f.fileSize) + " bytes, face " +
         std::to_string(f.faceIndex) + ", " + std::to_string(upem) + " units per em" +
         (coords.empty() ? "" : ", coordinates " + coords) + ")";
}

std::optional<Error> matchFont(const Reader& r, const BakedGlyphs& b, const Font& font, const MeshOptions* options) {
  const FontIdentity f = fontIdentity(font);
  const FontIdentity& g = b.font;
  if (f.family != g.family || f.style != g.style || f.fileSize != g.fileSize || f.fileHash != g.fileHash ||
      f.faceIndex != g.faceIndex || f.coordinates != g.coordinates || font.unitsPerEm != b.unitsPerEm ||
      font.glyphCount != b.glyphCount)
    return r.fail(r.sections[kFont].offset, "baked for the font " + identityText(g, b.unitsPerEm) + ", not for " +
                                                font.name + ", " + identityText(f, font.unitsPerEm));
  if (options && (options->tolerance != b.options.tolerance || options->maxSplitRounds != b.options.maxSplitRounds))
    return r.fail(r.sections[kFont].offset + 32, "built with tolerance " + std::to_string(b.options.tolerance) +
                                                     " units, the font's glyphs use " +
                                                     std::to_string(options->tolerance));
  return std::nullopt;
}

}  // namespace

Expected<BakedGlyphs> readBakedGlyphs(std::span<const uint8_t> bytes, const std::string& name, const Font* font,
                                      const MeshOptions* options) {
  Reader r{bytes, name, {}};
  if (std::optional<Error> e = readHeader(r)) return *e;
  uint64_t end = kHeaderBytes + kBakedSections * kSectionEntryBytes;
  for (int i = 0; i < int(kBakedSections); ++i)
    if (std::optional<Error> e = readSection(r, i, end)) return *e;
  if (aligned8(end) != bytes.size())
    return r.fail(end,
                  "the last section ends at " + std::to_string(end) + ", the file at " + std::to_string(bytes.size()));
  if (std::optional<Error> e = zeroPadding(r, end, bytes.size())) return *e;
  BakedGlyphs out;
  if (std::optional<Error> e = readFont(r, out)) return *e;
  if (font)
    if (std::optional<Error> e = matchFont(r, out, *font, options)) return *e;
  if (std::optional<Error> e = readGlyphs(r, out)) return *e;
  return out;
}

BakedGlyphs bakeGlyphs(const Font& font, const MeshOptions& options, std::span<const uint32_t> glyphIds,
                       std::vector<GlyphBuildError>* errors) {
  BakedGlyphs b;
  b.font = fontIdentity(font);
  b.unitsPerEm = font.unitsPerEm, b.glyphCount = font.glyphCount;
  b.options = options;
  std::vector<uint32_t> ids(glyphIds.begin(), glyphIds.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (uint32_t id : ids) {
    if (id >= font.glyphCount) continue;
    Expected<GlyphletMesh> mesh = buildSlotGlyph(font, options, 0, id);
    if (mesh) b.glyphs.push_back({id, std::move(*mesh)});
    else if (errors) errors->push_back({id, mesh.error()});
  }
  return b;
}

uint32_t installBakedGlyphs(GlyphTables& tables, FontSlot& slot, const BakedGlyphs& baked) {
  uint32_t installed = 0;
  for (const BakedGlyph& g : baked.glyphs)
    if (g.id < slot.state.size()) installed += installGlyph(tables, slot, g.id, g.mesh, nullptr);
  return installed;
}

}  // namespace meshtext
