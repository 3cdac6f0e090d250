// Limits (ctest label `limits`, part of the default run): 10 million characters in one
// frame, 100,000 world labels, 10,000 distinct CJK glyphs, one glyph of more than 5,000
// triangles. Each renders on a small canvas; the GPU's pipeline statistics must match what
// the CPU computes from the glyph tables (nothing dropped), and each test prints one line
// with its time, the host RSS peak and the GPU bytes it held:
//
//   [limit] NAME: T s, host RSS peak R MiB, GPU B MiB (tables, per-frame upload, target),
//           task invocations got/expected, mesh invocations got/expected
//
// ctest runs every test in a process of its own, so the RSS peak is that limit's.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/coverage.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const float kBlack[4] = {0, 0, 0, 1};

double hostPeakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

VkDeviceSize uploadBytes(const FrameRing& ring) {
  VkDeviceSize n = 0;
  for (const Frame& f : ring.frames)
    for (const Buffer& b : f.upload.blocks) n += b.size;
  return n;
}

VkDeviceSize targetBytes(const RenderTarget& t) {
  return t.color.bytes + t.resolve.bytes + t.depth.bytes + t.readback.size;
}

// Task invocations of one recordText of `characters`, by the launch contract of
// TextDrawInfo: the fewest rows within maxTaskWorkGroupCount[0], then the narrowest width.
uint64_t expectedTaskInvocations(const Context& ctx, uint64_t characters) {
  const uint64_t groups = (characters + MT_TASK_WORKGROUP_SIZE - 1) / MT_TASK_WORKGROUP_SIZE;
  const uint64_t rows = (groups + ctx.limits.maxTaskWorkGroupCount[0] - 1) / ctx.limits.maxTaskWorkGroupCount[0];
  return rows == 0 ? 0 : (groups + rows - 1) / rows * rows * MT_TASK_WORKGROUP_SIZE;
}

// The draw's grid within maxTaskWorkGroupCount, and what any task workgroup can emit (all
// its characters' glyphlets, nothing culled) within maxMeshWorkGroupCount: the task shader
// emits min(total, 65535) x ceil(total / that) mesh workgroups.
void expectLaunchWithinLimits(const Context& ctx, const GlyphTables& tables,
                              std::span<const gpu::GpuCharacter> characters, uint32_t gridX, uint32_t gridY) {
  const DeviceLimits& L = ctx.limits;
  EXPECT_LE(gridX, L.maxTaskWorkGroupCount[0]);
  EXPECT_LE(gridY, L.maxTaskWorkGroupCount[1]);
  EXPECT_LE(uint64_t(gridX) * gridY, L.maxTaskWorkGroupTotalCount);
  uint64_t most = 0;
  for (size_t first = 0; first < characters.size(); first += MT_TASK_WORKGROUP_SIZE) {
    const size_t n = std::min<size_t>(MT_TASK_WORKGROUP_SIZE, characters.size() - first);
    most = std::max(most, expectedGlyphlets(tables, characters.subspan(first, n)));
  }
  const uint64_t x = std::min<uint64_t>(most, 65535), y = x ? (most + x - 1) / x : 0;
  EXPECT_LE(x, L.maxMeshWorkGroupCount[0]);
  EXPECT_LE(y, L.maxMeshWorkGroupCount[1]);
  EXPECT_LE(x * y, L.maxMeshWorkGroupTotalCount);
}

void reportLimit(const char* name, const CpuTimer& timer, VkDeviceSize tables, VkDeviceSize upload, VkDeviceSize target,
                 const PipelineStats& got, uint64_t task, uint64_t mesh, uint64_t primitives) {
  const double mib = 1.0 / (1024.0 * 1024.0);
  std::printf("[limit] %s: %.1f s, host RSS peak %.0f MiB, GPU %.1f MiB (tables %.1f, per-frame upload %.1f, "
              "target %.1f), task invocations %llu/%llu, mesh invocations %llu/%llu, primitives %llu/%llu\n",
              name, timer.elapsedMs() / 1000.0, hostPeakRssMiB(), double(tables + upload + target) * mib,
              double(tables) * mib, double(upload) * mib, double(target) * mib, (unsigned long long)got.taskInvocations,
              (unsigned long long)task, (unsigned long long)got.meshInvocations, (unsigned long long)mesh,
              (unsigned long long)got.clippingPrimitives, (unsigned long long)primitives);
}

// Glyph tables on the CPU and their GPU copy, destroyed with the test (also when it fails).
struct Tables {
  Context& ctx;
  GlyphTables cpu;
  GpuGlyphTables gpu;
  explicit Tables(Context& c) : ctx(c) {}
  ~Tables() { destroyGpuGlyphTables(ctx, gpu); }
  void sync() { syncGlyphTables(ctx, gpu, cpu); }
};

// A canvas, a frame ring and the mesh text pipeline on it.
struct Canvas {
  Context& ctx;
  RenderTarget target;
  FrameRing ring;
  TextPipeline pipeline;
  Canvas(Context& c, uint32_t size, VkSampleCountFlagBits samples) : ctx(c) {
    auto t = createRenderTarget(ctx, RenderTargetDesc{size, size, samples});
    EXPECT_TRUE(t) << t.error();
    target = *t;
    ring = createFrameRing(ctx, 1);
    auto p = createTextPipeline(ctx, pipelineDesc());
    EXPECT_TRUE(p) << p.error();
    pipeline = *p;
  }
  ~Canvas() {
    destroyTextPipeline(ctx, pipeline);
    destroyFrameRing(ctx, ring);
    destroyRenderTarget(ctx, target);
  }
  TextPipelineDesc pipelineDesc() const {
    TextPipelineDesc d;
    d.colorFormat = target.desc.colorFormat;
    d.depthFormat = target.desc.depthFormat;
    d.samples = target.desc.samples;
    d.antiAliasing = AntiAliasing::SampleShading;  // the triangle path's counts, at 1 sample too
    d.renderer = Renderer::Mesh;                   // the task and mesh shaders' counts
    return d;
  }
  CapturedFrame draw(const GpuGlyphTables& gpu, std::span<const gpu::GpuCharacter> chars,
                     std::span<const gpu::GpuRun> runs, TextDrawInfo* info = nullptr) {
    return captureFrame(ctx, ring, target, [&](Frame& f) {
      const TextDrawInfo i = recordText(ctx, f, pipeline, gpu, chars, runs, target.desc.width, target.desc.height);
      if (info) *info = i;
    });
  }
};

// A font's glyphs built on first use into `tables` (FontSlot + buildGlyphs, the text
// system's path); every glyph must build.
FontSlot buildFontGlyphs(GlyphTables& tables, const Font& font, std::span<const uint32_t> ids) {
  FontSlot slot = addFont(tables, font);
  std::vector<GlyphBuildError> errors;
  buildGlyphs(tables, slot, ids, &errors);
  EXPECT_TRUE(errors.empty()) << errors.size() << " glyphs failed, first: " << errors.front().message;
  for (uint32_t id : ids) EXPECT_EQ(slot.state[id], 1) << "glyph " << id << " not built";
  return slot;
}

gpu::GpuGlyphEntry glyphEntry(const GlyphTables& tables, uint32_t globalIndex) { return tables.entries[globalIndex]; }

// Where hudRun(x, y, sizePx) places a character's glyph, for the exact coverage reference.
PlacedOutline placeHud(const Outline& o, double x, double y, double sizePx, double unitsPerEm, gpu::vec2 pen) {
  return {&o, sizePx / unitsPerEm, x + sizePx * pen.x, y - sizePx * pen.y};
}

// Every sample (one per pixel, at its centre) against the exact point-in-outline test of the
// original outlines, as test_text_quality.cpp checks real fonts: a sample may disagree only
// within 1/64 px of an outline (vertices snap to the rasterizer's sub-pixel grid, 1/256 px
// on lavapipe, so a sample that close may fall either way), and at most 1% of them do.
void expectSamplesMatchOutlines(const CapturedFrame& frame, const std::vector<PlacedOutline>& placed,
                                const RenderTarget& target, const std::string& name) {
  ASSERT_EQ(target.desc.samples, VK_SAMPLE_COUNT_1_BIT);
  const uint32_t w = target.desc.width, h = target.desc.height;
  const auto ref = exactCoverage(w, h, VK_SAMPLE_COUNT_1_BIT, placed);
  const auto got = redChannel(frame.rgba);
  std::vector<PixelBounds> bounds;
  for (const PlacedOutline& p : placed) bounds.push_back(pixelBounds(p));
  uint32_t ink = 0, disagree = 0, far = 0;
  double worst = 0;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const size_t i = size_t(y) * w + x;
      ink += ref[i] == 0;
      if ((got[i] < 128) == (ref[i] < 128)) continue;
      disagree++;
      const double px = x + 0.5, py = y + 0.5;
      double d = 1e300;
      for (size_t k = 0; k < placed.size(); ++k)
        if (px > bounds[k].x0 - 1 && px < bounds[k].x1 + 1 && py > bounds[k].y0 - 1 && py < bounds[k].y1 + 1)
          d = std::min(d, distanceToOutline(placed[k], px, py));
      worst = std::max(worst, d);
      far += d > 1.0 / 64;
    }
  std::printf("[%s] %u samples, %u inside, %u disagree (%.3f%%), %u beyond 1/64 px (worst %.4f px)\n", name.c_str(),
              w * h, ink, disagree, 100.0 * disagree / (w * h), far, worst);
  EXPECT_GT(ink, w * h / 100);
  EXPECT_EQ(far, 0u);
  EXPECT_LE(disagree, w * h / 100);
  if (far || disagree > w * h / 100) compareCoverage(got, ref, w, h, VK_SAMPLE_COUNT_1_BIT, name, true);
}

uint32_t inkPixels(const std::vector<uint8_t>& rgba) {
  uint32_t n = 0;
  for (size_t i = 0; i < rgba.size(); i += 4) n += rgba[i] < 128;
  return n;
}

using Limits = VulkanTest;

// 10 million characters in one frame: a document far larger than the view. One character
// in 1,666 is in view (6,000, spread over the whole index range, so every row of the 2D task
// grid must launch its share); the others lie at least 100 em outside one of the four sides.
// The task shader sees all 10 million, the mesh shader exactly the glyphlets in view, and the
// image is the image of the 6,000 drawn alone.
TEST_F(Limits, TenMillionCharactersInOneFrame) {
  const CpuTimer timer;
  Tables tables(*ctx);
  std::vector<uint32_t> ids;
  auto font = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(font) << font.error();
  for (char c = 'a'; c <= 'z'; ++c) ids.push_back(glyphForCodepoint(*font, char32_t(c)));
  const FontSlot slot = buildFontGlyphs(tables.cpu, *font, ids);
  tables.sync();
  Canvas canvas(*ctx, 256, VK_SAMPLE_COUNT_1_BIT);

  constexpr uint32_t kCharacters = 10'000'000, kInView = 6'000, kStride = kCharacters / kInView;
  const gpu::GpuRun run = hudRun(8, 12, 4, 256, 256, kBlack, 0.5f);  // 4 px/em, 60 lines of 100
  std::vector<gpu::GpuCharacter> chars(kCharacters), inView;
  inView.reserve(kInView);
  const gpu::vec2 outside[4] = {{-1000, 0}, {1000, 0}, {0, 1000}, {0, -1000}};  // em
  for (uint32_t i = 0; i < kCharacters; ++i) {
    const uint32_t glyph = slot.base + ids[i % ids.size()];
    if (i % kStride == 0 && i / kStride < kInView) {
      const uint32_t k = i / kStride;
      chars[i] = {{(k % 100) * 0.6f, -float(k / 100)}, glyph, 0};
      inView.push_back(chars[i]);
    } else {
      chars[i] = {outside[i % 4], glyph, 0};
    }
  }
  ASSERT_EQ(inView.size(), size_t(kInView));

  TextDrawInfo info;
  const CapturedFrame all = canvas.draw(tables.gpu, chars, {&run, 1}, &info);
  const uint64_t task = expectedTaskInvocations(*ctx, kCharacters);
  // The task shader packs one-glyphlet characters per task workgroup: the culled ones in
  // between change how, so the count is taken over the whole frame with what is drawn.
  const std::vector<uint8_t> drawn = expectedDrawn(tables.cpu, chars, {&run, 1}, 256, 256);
  ASSERT_EQ(uint64_t(std::count(drawn.begin(), drawn.end(), 1)), uint64_t(kInView));
  const uint64_t mesh = expectedMeshWorkgroups(tables.cpu, chars, true, drawn) * MT_MESH_WORKGROUP_SIZE;
  const uint64_t primitives = expectedTriangles(tables.cpu, inView);
  reportLimit("10M characters in one frame", timer, tables.gpu.bytes(), uploadBytes(canvas.ring),
              targetBytes(canvas.target), all.stats, task, mesh, primitives);
  std::printf("10M frame: grid %u x %u, submit to fence %.0f ms\n", info.taskGroupsX, info.taskGroupsY,
              all.submitToFenceMs);
  EXPECT_EQ(all.counts.meshDraws, 1u);
  EXPECT_EQ(all.counts.total(), 1u);
  EXPECT_EQ(all.stats.taskInvocations, task);
  EXPECT_EQ(task, uint64_t(kCharacters)) << "10M = 312,500 workgroups of 32 = 62,500 x 5, no padding";
  EXPECT_EQ(all.stats.meshInvocations, mesh);
  EXPECT_EQ(all.stats.clippingPrimitives, primitives);
  expectLaunchWithinLimits(*ctx, tables.cpu, chars, info.taskGroupsX, info.taskGroupsY);

  const CapturedFrame alone = canvas.draw(tables.gpu, inView, {&run, 1});
  EXPECT_EQ(alone.stats.meshInvocations, expectedMeshWorkgroups(tables.cpu, inView) * MT_MESH_WORKGROUP_SIZE);
  EXPECT_EQ(alone.stats.clippingPrimitives, primitives);
  EXPECT_GT(inkPixels(all.rgba), 5000u);
  EXPECT_TRUE(all.rgba == alone.rgba) << "the characters out of view change nothing in view";
}

// 100,000 world labels (distinct strings "0" to "99999", each laid out and shaped once): one
// in ten in view, spread over a 100 x 100 grid at 20 to 80 m; four in ten in front of the
// camera but six view widths to the side (runs the task shader culls); half behind the camera
// (skipped on the CPU, no run at all). One draw; every character of every run reaches the
// task shader and every glyphlet in view the mesh shader.
TEST_F(Limits, HundredThousandLabels) {
  const CpuTimer timer;
  constexpr uint32_t kLabels = 100'000, kSize = 256;
  auto target = createRenderTarget(*ctx, RenderTargetDesc{kSize, kSize, VK_SAMPLE_COUNT_1_BIT});
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  TextPipelineDesc pd;
  pd.samples = VK_SAMPLE_COUNT_1_BIT;
  pd.antiAliasing = AntiAliasing::SampleShading;  // the triangle path's counts
  pd.renderer = Renderer::Mesh;                   // of the task and mesh shaders
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto sans = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(sans) << sans.error();

  TextView view;  // the camera at the origin looking down -Z
  view.width = view.height = kSize;
  view.projection = perspectiveVulkan(0.9f, 1.0f, 0.1f, 1000.0f);
  const float f = view.projection[0][0];
  Registry registry;
  uint32_t runs = 0;
  uint64_t characters = 0, inViewDigits[10] = {};
  for (uint32_t i = 0; i < kLabels; ++i) {
    const Entity e = createEntity(registry);
    Label3D& l = add<Label3D>(registry, e);
    l.utf8 = std::to_string(i);
    l.font = *sans;
    l.size = 4;                                // px per em
    l.color[0] = l.color[1] = l.color[2] = 0;  // black on the white canvas
    const float depth = 20.0f + float(i % 61);
    glm::vec3 p;
    if (i % 10 == 0) {  // in view: NDC within +-0.6, labels are at most 13 px wide
      const uint32_t k = i / 10;
      p = {(-0.6f + 1.2f * float(k % 100) / 99.0f) * depth / f, (-0.6f + 1.2f * float(k / 100) / 99.0f) * depth / f,
           -depth};
      for (char c : l.utf8) inViewDigits[c - '0']++;
    } else if (i % 2 == 0) {  // in front, six view widths to one side
      p = {(i % 4 == 0 ? 6.0f : -6.0f) * depth / f, 0.0f, -depth};
    } else {  // behind the camera
      p = {0.0f, 0.0f, depth};
    }
    add<Transform>(registry, e).translation = p;
    if (i % 2 == 0) {
      runs++;
      characters += l.utf8.size();
    }
  }
  updateTransforms(registry);

  CpuTimer prepare;
  prepareText(*ctx, **sys, registry, view);
  const double firstPrepareMs = prepare.elapsedMs();
  prepare = CpuTimer{};
  prepareText(*ctx, **sys, registry, view);
  const double cachedPrepareMs = prepare.elapsedMs();
  const TextStats& st = textStats(**sys);
  EXPECT_EQ(st.components, kLabels);
  EXPECT_EQ(st.runs, runs);
  EXPECT_EQ(st.characters, characters);
  EXPECT_EQ(st.shapedThisFrame, 0u) << "the second frame is all cached";

  FrameRing ring = createFrameRing(*ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  const CapturedFrame frame =
      captureFrame(*ctx, ring, *target, [&](Frame& fr) { recordTextSystem(*ctx, fr, **sys, view); });
  const FontSlot& slot = fontSlot(**sys, *sans);
  uint64_t glyphlets = 0, primitives = 0;
  for (int d = 0; d < 10; ++d) {
    const uint32_t glyph = slot.base + glyphForCodepoint(slot.font, char32_t('0' + d));
    glyphlets += inViewDigits[d] * glyphEntry(glyphTables(**sys), glyph).glyphletCount;
    const gpu::GpuCharacter one{{0, 0}, glyph, 0};
    primitives += inViewDigits[d] * expectedTriangles(glyphTables(**sys), {&one, 1});
  }
  const uint64_t task = expectedTaskInvocations(*ctx, characters);
  // What the task shader draws, by its culling repeated on the CPU, agrees with the labels
  // placed in view; the mesh workgroups are its packs of those.
  const TextSystem& ts = **sys;
  const std::vector<uint8_t> drawn = expectedDrawn(glyphTables(ts), frameCharacters(ts), frameRuns(ts), kSize, kSize);
  uint64_t drawnGlyphlets = 0;
  for (size_t i = 0; i < drawn.size(); ++i)
    if (drawn[i]) drawnGlyphlets += glyphEntry(glyphTables(ts), frameCharacters(ts)[i].glyph).glyphletCount;
  EXPECT_EQ(drawnGlyphlets, glyphlets);
  const uint64_t mesh = expectedMeshWorkgroups(glyphTables(ts), frameCharacters(ts), true, drawn) *
                        MT_MESH_WORKGROUP_SIZE;
  reportLimit("100,000 labels", timer, gpuGlyphTables(**sys).bytes(), uploadBytes(ring), targetBytes(*target),
              frame.stats, task, mesh, primitives);
  std::printf("100k labels: runs %u, characters %u, prepareText %.0f ms (first frame, shaping) / %.0f ms (cached), "
              "submit to fence %.0f ms\n",
              st.runs, st.characters, firstPrepareMs, cachedPrepareMs, frame.submitToFenceMs);
  EXPECT_EQ(frame.counts.meshDraws, 1u);
  EXPECT_EQ(frame.counts.total(), 1u);
  EXPECT_EQ(frame.stats.taskInvocations, task);
  EXPECT_EQ(frame.stats.meshInvocations, mesh);
  EXPECT_EQ(frame.stats.clippingPrimitives, primitives);
  EXPECT_GT(inkPixels(frame.rgba), 3000u);
}

// 10,000 distinct CJK ideographs of Noto Sans CJK (U+4E00 on, face 0), built on first use
// into one set of tables and drawn in one frame, a 100 x 100 grid at 2.5 px/em: every
// glyphlet of the tables is launched exactly once, and every sample agrees with the exact
// point-in-outline test of the original (cubic) outlines.
TEST_F(Limits, TenThousandCjkGlyphs) {
  const CpuTimer timer;
  auto font = loadFont(fonts::kNotoSansCjk);
  ASSERT_TRUE(font) << font.error();
  std::vector<uint32_t> ids;
  std::set<uint32_t> seen;
  for (char32_t cp = 0x4E00; ids.size() < 10'000 && cp <= 0x9FFF; ++cp) {
    const uint32_t g = glyphForCodepoint(*font, cp);
    if (g != 0 && seen.insert(g).second) ids.push_back(g);
  }
  ASSERT_EQ(ids.size(), 10'000u);
  Tables tables(*ctx);
  const CpuTimer build;
  const FontSlot slot = buildFontGlyphs(tables.cpu, *font, ids);
  const double buildMs = build.elapsedMs();
  tables.sync();

  Canvas canvas(*ctx, 256, VK_SAMPLE_COUNT_1_BIT);
  const double x0 = 3.0137, y0 = 5.2261, size = 2.4983;  // off the grid of font units
  const gpu::GpuRun run = hudRun(float(x0), float(y0), float(size), 256, 256, kBlack, 0.5f);
  std::vector<gpu::GpuCharacter> chars;
  for (uint32_t k = 0; k < ids.size(); ++k) chars.push_back({{float(k % 100), -float(k / 100)}, slot.base + ids[k], 0});
  TextDrawInfo info;
  const CapturedFrame frame = canvas.draw(tables.gpu, chars, {&run, 1}, &info);

  const uint64_t tableGlyphlets = tables.cpu.glyphlets.size();
  const uint64_t mesh = expectedMeshWorkgroups(tables.cpu, chars) * MT_MESH_WORKGROUP_SIZE;
  const uint64_t task = expectedTaskInvocations(*ctx, chars.size());
  const uint64_t primitives = expectedTriangles(tables.cpu, chars);
  reportLimit("10,000 CJK glyphs", timer, tables.gpu.bytes(), uploadBytes(canvas.ring), targetBytes(canvas.target),
              frame.stats, task, mesh, primitives);
  std::printf("10k CJK: glyphlets %llu, vertices %zu, triangles %zu, build %.0f ms (%.0f us a glyph), submit to "
              "fence %.0f ms\n",
              (unsigned long long)tableGlyphlets, tables.cpu.vertices.size(), tables.cpu.triangles.size(), buildMs,
              buildMs * 1000.0 / double(ids.size()), frame.submitToFenceMs);
  EXPECT_EQ(expectedGlyphlets(tables.cpu, chars), tableGlyphlets)
      << "each glyph drawn once: every glyphlet of the tables";
  EXPECT_EQ(frame.counts.total(), 1u);
  EXPECT_EQ(frame.stats.taskInvocations, task);
  EXPECT_EQ(frame.stats.meshInvocations, mesh);
  EXPECT_EQ(frame.stats.clippingPrimitives, primitives);
  EXPECT_EQ(primitives, tables.cpu.triangles.size()) << "every triangle of the tables";
  expectLaunchWithinLimits(*ctx, tables.cpu, chars, info.taskGroupsX, info.taskGroupsY);

  std::vector<GlyphOutline> outlines;
  outlines.reserve(ids.size());
  std::vector<PlacedOutline> placed;
  for (uint32_t k = 0; k < ids.size(); ++k) {
    auto o = loadGlyphOutline(*font, ids[k]);
    ASSERT_TRUE(o) << o.error();
    outlines.push_back(std::move(*o));
    placed.push_back(placeHud(outlines.back().outline, x0, y0, size, font->unitsPerEm, chars[k].pen));
  }
  expectSamplesMatchOutlines(frame, placed, canvas.target, "limits_cjk");
}

// A ring of `teeth` teeth around a round hole, 1000 font units across (docs/DESIGN.md §1 types):
//
//        C                 per tooth, counter-clockwise: line A-B up the flank, a convex
//    B .---. D             quadratic B-C-D over the top (C outside the fill), line D-E down,
//     /     \              a concave quadratic E-F-A' through the valley (F inside the fill);
//    A       E ~F~ A'      the hole: `teeth` concave quadratics, clockwise.
Outline gearOutline(int teeth) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double cx = 500, cy = 500, hole = 250, valley = 440, top = 480, bulge = 3, dip = 3;
  auto at = [&](double angle, double r) { return Vec2{cx + r * std::cos(angle), cy + r * std::sin(angle)}; };
  auto line = [](Vec2 a, Vec2 b) { return Segment{Segment::Line, {a, b}}; };
  auto quad = [](Vec2 a, Vec2 c, Vec2 b) { return Segment{Segment::Quadratic, {a, c, b}}; };
  Outline o;
  Contour outer, inner;
  const double step = 2 * kPi / teeth;
  for (int i = 0; i < teeth; ++i) {
    const double t = i * step;
    const Vec2 a = at(t, valley), b = at(t + 0.15 * step, top), d = at(t + 0.65 * step, top);
    const Vec2 e = at(t + 0.8 * step, valley), next = at(t + step, valley);
    outer.segments.push_back(line(a, b));
    outer.segments.push_back(quad(b, at(t + 0.4 * step, top + bulge), d));
    outer.segments.push_back(line(d, e));
    outer.segments.push_back(quad(e, at(t + 0.9 * step, valley - dip), next));
    // The hole, clockwise: arc from angle -t to -(t + step), control on the tangents' meeting point.
    inner.segments.push_back(quad(at(-t, hole), at(-t - step / 2, hole / std::cos(step / 2)), at(-t - step, hole)));
  }
  o.contours = {outer, inner};
  return o;
}

// One glyph of more than 5,000 triangles, over many glyphlets: built, drawn once at 240 px/em
// and every sample compared with the exact point-in-outline test of its outline, then 64 times in one frame (two task
// workgroups each launching 32 copies' glyphlets).
TEST_F(Limits, GlyphOfFiveThousandTriangles) {
  const CpuTimer timer;
  const Outline outline = gearOutline(600);
  MeshOptions options;
  options.tolerance = curveToleranceUnits(1000);
  const CpuTimer build;
  auto mesh = buildGlyphMesh(outline, options);
  ASSERT_TRUE(mesh) << mesh.error();
  const GlyphletMesh glyph = buildGlyphlets(*mesh);
  const double buildMs = build.elapsedMs();
  EXPECT_GE(mesh->triangles.size(), 5000u);
  EXPECT_GE(glyph.glyphlets.size(), 40u);
  EXPECT_NEAR(meshArea(*mesh), outlineArea(outline), 1e-6 * outlineArea(outline));
  Tables tables(*ctx);
  const uint32_t base = appendFont(tables.cpu, {&glyph, 1}, 1, 1000);
  tables.sync();

  Canvas canvas(*ctx, 256, VK_SAMPLE_COUNT_1_BIT);
  const double x0 = 7.9173, y0 = 248.1357, size = 240.0913;
  const gpu::GpuRun run = hudRun(float(x0), float(y0), float(size), 256, 256, kBlack, 0.5f);
  const gpu::GpuCharacter one{{0, 0}, base, 0};
  TextDrawInfo info;
  const CapturedFrame frame = canvas.draw(tables.gpu, {&one, 1}, {&run, 1}, &info);
  const uint64_t meshOne = uint64_t(glyph.glyphlets.size()) * MT_MESH_WORKGROUP_SIZE;
  EXPECT_EQ(frame.counts.total(), 1u);
  EXPECT_EQ(frame.stats.taskInvocations, uint64_t(MT_TASK_WORKGROUP_SIZE));
  EXPECT_EQ(frame.stats.meshInvocations, meshOne);
  EXPECT_EQ(frame.stats.clippingPrimitives, mesh->triangles.size());
  expectSamplesMatchOutlines(frame, {placeHud(outline, x0, y0, size, 1000, one.pen)}, canvas.target, "limits_gear");

  const gpu::GpuRun small = hudRun(0, 256, 30, 256, 256, kBlack, 0.5f);  // 8 x 8 copies, 32 px apart
  std::vector<gpu::GpuCharacter> copies;
  for (uint32_t k = 0; k < 64; ++k) copies.push_back({{float(k % 8) * 32 / 30.0f, float(k / 8) * 32 / 30.0f}, base, 0});
  const CapturedFrame many = canvas.draw(tables.gpu, copies, {&small, 1}, &info);
  const uint64_t meshMany = 64 * meshOne;
  reportLimit("glyph of 5,000+ triangles", timer, tables.gpu.bytes(), uploadBytes(canvas.ring),
              targetBytes(canvas.target), many.stats, 2 * MT_TASK_WORKGROUP_SIZE, meshMany,
              64 * mesh->triangles.size());
  std::printf("gear glyph: %zu triangles, %zu vertices, %zu glyphlets, built in %.0f ms\n", mesh->triangles.size(),
              glyph.vertices.size(), glyph.glyphlets.size(), buildMs);
  EXPECT_EQ(many.stats.taskInvocations, 2u * MT_TASK_WORKGROUP_SIZE);
  EXPECT_EQ(many.stats.meshInvocations, meshMany);
  EXPECT_EQ(many.stats.clippingPrimitives, 64 * mesh->triangles.size());
  expectLaunchWithinLimits(*ctx, tables.cpu, copies, info.taskGroupsX, info.taskGroupsY);
}

}  // namespace
}  // namespace meshtext::test
