// Frame-capture performance tests (label perf; docs/PERFORMANCE.md). No timed assertions:
// timings are written as JSON beside the captured images, for people and charts.
//  - A fixed scene rendered through each path, (a) mesh, (b) the 3-draws-per-character
//    baseline, (c) one indirect draw, (d) the FreeType coverage atlas, (e) the text pipeline's
//    indirect renderer (Renderer::Indirect: culling pass, one indirect draw); each frame captured
//    to PNG in outputDir() and checked against its golden: for (a)-(c) the exact per-sample
//    coverage of the original outlines (never an earlier output of the renderer), for (d)
//    FreeType's own coverage at the same positions. The recorded commands are counted: (a)
//    one mesh draw, (c) one indirect draw, (d) one draw, (e) one indirect draw after the
//    culling pass's dispatches.
//  - meshtext-bench --quick: its JSON has every path and N with sane values and the draw
//    counts above.
//  - meshtext-bench --colr: plain and colour rows for every effect, the colour font's layers
//    launched on top of the plain glyphs; bad values exit 2.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "support/coverage.h"
#include "support/fonts.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const char* kText = "Frame capture: AVAWAY office 0123";
constexpr double kSizePx = 28;
constexpr uint32_t kFrames = 4;  // per path: enough for a median, cheap on lavapipe

// The text's GPU time of a frame: the draw's region, and (e)'s culling pass.
double textGpuMs(const std::vector<GpuRegionTime>& times) {
  double ms = 0;
  for (const GpuRegionTime& t : times) ms += t.ms;
  return ms;
}

struct Capture {
  std::vector<uint8_t> red;  // last frame, 255 = background
  std::vector<double> gpuMs, cpuMs;
  CommandCounts counts;  // of the last frame
};

// Renders kFrames frames of the scene through `path` ('a'..'e'; (a)-(c) and (e) in
// anti-aliasing mode `aa`), 2 frames in flight.
Capture renderPath(TextScene& s, char path, AntiAliasing aa = AntiAliasing::SampleShading) {
  Context& ctx = *s.ctx;
  Capture cap;
  RenderTargetDesc desc{s.width, s.height, VK_SAMPLE_COUNT_4_BIT};
  auto target = createRenderTarget(ctx, desc);
  EXPECT_TRUE(target) << target.error();
  if (!target) return cap;
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(ctx, *target); });
  TextPipelineDesc pd;
  pd.colorFormat = desc.colorFormat;
  pd.depthFormat = desc.depthFormat;
  pd.samples = desc.samples;
  pd.antiAliasing = aa;
  pd.renderer = path == 'e' ? Renderer::Indirect : Renderer::Mesh;

  TextPipeline mesh;
  VertexBaseline baseline;
  IndirectRenderer indirect;
  GlyphAtlas atlas;
  IndirectTables indirectTables;
  if (path == 'a' || path == 'e') {
    auto p = createTextPipeline(ctx, pd);
    EXPECT_TRUE(p) << p.error();
    if (p) mesh = *p;
  } else if (path == 'b') {
    auto p = createVertexBaseline(ctx, pd, s.baseline);
    EXPECT_TRUE(p) << p.error();
    if (p) baseline = *p;
  } else if (path == 'c') {
    indirectTables.glyphs.resize(s.slot.base + s.font.glyphCount);
    for (uint32_t id : s.text.glyphIds) {
      auto m = buildGlyphMesh(s.outlines[id].outline, s.slot.options);
      EXPECT_TRUE(m) << m.error();
      if (!m) continue;
      const Status st = setIndirectGlyph(indirectTables, s.slot.base + id, *m, 1.0f / float(s.font.unitsPerEm));
      EXPECT_TRUE(st) << st.error();
    }
    auto p = createIndirectRenderer(ctx, pd, indirectTables);
    EXPECT_TRUE(p) << p.error();
    if (p) indirect = *p;
  } else {
    const float sizes[] = {float(kSizePx)};
    auto p = createGlyphAtlas(ctx, pd, s.font, s.slot.base, s.text.glyphIds, sizes);
    EXPECT_TRUE(p) << p.error();
    if (p) atlas = std::move(*p);
  }
  // Whichever of the four was made; destroying the default-constructed others does nothing.
  auto rendererGuard = atScopeExit([&] {
    destroyTextPipeline(ctx, mesh);
    destroyVertexBaseline(ctx, baseline);
    destroyIndirectRenderer(ctx, indirect);
    destroyGlyphAtlas(ctx, atlas);
  });
  const uint32_t runSlots[] = {0};

  FrameRing ring = createFrameRing(ctx, 2);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(ctx, ring); });
  for (uint32_t i = 0; i < kFrames; ++i) {
    Frame& f = beginFrame(ctx, ring);
    if (!f.lastGpuTimes.empty()) cap.gpuMs.push_back(textGpuMs(f.lastGpuTimes));
    const CpuTimer cpu;
    // (e): the culling pass before the rendering pass (its GPU time added to the draw's).
    TextFrameData frame;
    if (path == 'e') {
      const uint32_t cull = beginGpuRegion(ctx, f, "cull");
      frame = prepareTextFrame(ctx, f.cmd, FrameUpload{&f.upload}, mesh, s.gpu, s.text.characters, s.runs, s.width,
                               s.height);
      endGpuRegion(ctx, f, cull);
    }
    beginRendering(ctx, f.cmd, *target, ClearValues{});
    const uint32_t region = beginGpuRegion(ctx, f, "text");
    switch (path) {
      case 'a': recordText(ctx, f, mesh, s.gpu, s.text.characters, s.runs, s.width, s.height); break;
      case 'b': recordVertexBaseline(ctx, f.cmd, baseline, s.text.characters, s.runs); break;
      case 'e': recordTextFrame(ctx, f.cmd, mesh, s.gpu, frame, s.width, s.height); break;
      case 'c':
        recordIndirect(ctx, f.cmd, indirect, buildIndirectFrame(ctx, f, indirect, s.text.characters, s.runs));
        break;
      default: recordAtlas(ctx, f.cmd, atlas, buildAtlasFrame(ctx, f, atlas, s.text.characters, s.runs, runSlots));
    }
    endGpuRegion(ctx, f, region);
    endRendering(ctx, f.cmd, *target);
    if (i + 1 == kFrames) {
      recordReadback(ctx, f.cmd, *target);
      cap.counts = recordedCommands(f.cmd);
    }
    cap.cpuMs.push_back(cpu.elapsedMs());
    submitFrame(ctx, ring, f);
  }
  waitFrames(ctx, ring);
  for (const Frame& f : ring.frames)
    if (!f.lastGpuTimes.empty()) cap.gpuMs.push_back(textGpuMs(f.lastGpuTimes));
  cap.red = redChannel(readPixels(ctx, *target));
  return cap;
}

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct AtlasCheck {
  double meanEdgeError = 0;
  bool pass = false;
};

// FreeType's exact-area coverage, drawn through bilinear sampling at the characters'
// fractional pixel positions, which blurs edges by up to a texel: the mean error over edge
// pixels is held to what a perfect 4x MSAA renderer is from FreeType (docs/DESIGN.md §1: ~7%;
// measured here 7.2%, the atlas 5.0% on lavapipe), no pixel is off by more than half, and
// the total ink (which bilinear resampling keeps) stays within 1%.
AtlasCheck checkAtlas(const std::vector<uint8_t>& got, const std::vector<uint8_t>& freetype, double perfect) {
  const auto [err, n] = meanEdgeError(got, freetype);
  int worst = 0;
  double ink = 0, inkRef = 0;
  for (size_t i = 0; i < freetype.size(); ++i) {
    worst = std::max(worst, std::abs(int(got[i]) - int(freetype[i])));
    ink += 255 - got[i];
    inkRef += 255 - freetype[i];
  }
  std::printf("[capture d] vs FreeType: %.2f%% mean over %u edge px, worst %d/255, ink %.4f of FreeType's "
              "(perfect 4x MSAA: %.2f%%)\n",
              100 * err, n, worst, ink / inkRef, 100 * perfect);
  AtlasCheck c;
  c.meanEdgeError = err;
  c.pass = err <= std::max(0.05, perfect) && worst <= 128 && std::abs(ink / inkRef - 1) <= 0.01;
  return c;
}

class PerfCapture : public VulkanTest {};

TEST_F(PerfCapture, EveryPathMatchesItsGolden) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, kText));
  auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
  placeHud(s, kSizePx);
  const auto exact = exactSceneCoverage(s, VK_SAMPLE_COUNT_4_BIT);
  const auto near = sceneSamplesNearOutline(s, VK_SAMPLE_COUNT_4_BIT, exact);
  const auto freetype = freetypeCoverage(s);
  const auto [perfectVsFreetype, edges] = meanEdgeError(exact, freetype);
  nlohmann::json timings{{"scene", kText},     {"size_px", kSizePx}, {"width", s.width},
                         {"height", s.height}, {"msaa", 4},          {"device", ctx->properties.deviceName},
                         {"frames", kFrames}};
  // (a)-(c) and (e) in both anti-aliasing modes (meshtext-bench runs them in the same one),
  // "A"-"C" and "E" with gl_SampleMask; (d) once.
  for (char run : std::string("abcdeABCE")) {
    const char path = char(std::tolower(run));
    const bool mask = run != path;
    SCOPED_TRACE(std::string("path ") + path + (mask ? " sample mask" : ""));
    const Capture cap = renderPath(s, path, mask ? AntiAliasing::SampleMask : AntiAliasing::SampleShading);
    ASSERT_EQ(cap.red.size(), size_t(s.width) * s.height);
    const std::string key = std::string(1, path) + (mask ? "_mask" : "");
    const std::string name = "perf_capture_" + key;
    writeGray(outputDir() + "/" + name + ".png", cap.red, s.width, s.height);
    timings[key] = {{"gpu_ms_median", median(cap.gpuMs)},
                    {"cpu_ms_median", median(cap.cpuMs)},
                    {"gpu_ms", cap.gpuMs},
                    {"draws", cap.counts.draws},
                    {"indirect_draws", cap.counts.indirectDraws},
                    {"mesh_draws", cap.counts.meshDraws}};
    if (path != 'd') {
      // The exact per-sample coverage: samples on the outline itself may fall either way:
      // 99.9% of all samples agree, every disagreement within 1/64 px of the outline
      // (as tests/test_text_quality.cpp).
      const CoverageDiff d =
          compareCoverage(cap.red, exact, s.width, s.height, VK_SAMPLE_COUNT_4_BIT, name, false, &near);
      std::printf("[capture %s] %u of %u edge px one sample off, %u worse, %u not on the outline\n", key.c_str(),
                  d.oneSample, d.edgePixels, d.worse, d.unexplained);
      const bool pass = samplesExact(d, s.width, s.height, VK_SAMPLE_COUNT_4_BIT);
      if (!pass) compareCoverage(cap.red, exact, s.width, s.height, VK_SAMPLE_COUNT_4_BIT, name, true);
      EXPECT_TRUE(pass) << "images in " << outputDir();
    } else {
      const AtlasCheck c = checkAtlas(cap.red, freetype, perfectVsFreetype);
      timings["d"]["freetype_mean_edge_error"] = c.meanEdgeError;
      if (!c.pass) writeGray(outputDir() + "/" + name + "_freetype.png", freetype, s.width, s.height);
      EXPECT_TRUE(c.pass) << "images in " << outputDir();
    }
    switch (path) {
      case 'a':
        EXPECT_EQ(cap.counts.meshDraws, 1u);
        EXPECT_EQ(cap.counts.total(), 1u);
        break;
      case 'b': EXPECT_GE(cap.counts.draws, uint32_t(s.text.characters.size())); break;
      case 'c':
        EXPECT_EQ(cap.counts.indirectDraws, 1u);
        EXPECT_EQ(cap.counts.total(), 1u);
        break;
      case 'e':
        EXPECT_EQ(cap.counts.indirectDraws, 1u);
        EXPECT_EQ(cap.counts.dispatches, ctx->features.drawIndirectCount ? 3u : 1u);
        EXPECT_EQ(cap.counts.total(), 1u + cap.counts.dispatches);
        break;
      default: EXPECT_EQ(cap.counts.draws, 1u); EXPECT_EQ(cap.counts.total(), 1u);
    }
  }
  std::ofstream(outputDir() + "/perf_capture.json") << timings.dump(2) << "\n";
}

// Paths (c) and (e) give the same image as path (a), as tests/test_text_quality.cpp's
// VertexBaselineGivesTheSameImage checks for (b): Latin with kerning and ligatures, accents,
// CFF digits, CJK glyphs of several glyphlets (the indirect renderer's glyphlet search).
TEST_F(PerfCapture, IndirectGivesTheSameImageAsMesh) {
  struct Case {
    const char* font;
    const char* text;
  };
  const Case cases[] = {
      {fonts::kDejaVuSans, "AVAWAY Ta office fi"},
      {fonts::kDejaVuSerif, "\xC3\x87\x61 \xC3\xA9t\xC3\xA9 d\xC3\xA9j\xC3\xA0"},
      {fonts::kSourceSans3, "0123456789"},
      {fonts::kNotoSansCjk, "\xE9\xAC\xB1\xE9\xA9\xAB\xE8\xAE\x80\xE6\xBC\xA2"},
  };
  for (const Case& c : cases) {
    TextScene s;
    ASSERT_TRUE(loadTextScene(*ctx, s, c.font, c.text));
    auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
    placeHud(s, 40);
    const Capture mesh = renderPath(s, 'a');
    for (char path : {'c', 'e'}) {
      const Capture indirect = renderPath(s, path);
      ASSERT_EQ(mesh.red.size(), indirect.red.size());
      uint32_t differ = 0;
      for (size_t i = 0; i < mesh.red.size(); ++i) differ += std::abs(int(mesh.red[i]) - int(indirect.red[i])) > 1;
      std::printf("[indirect %c %s] %u of %zu pixels differ from the mesh path\n", path, c.font, differ,
                  mesh.red.size());
      EXPECT_LE(differ, mesh.red.size() / 1000) << path << " " << c.font;
    }
  }
}

// meshtext-bench --quick end to end: every path at every N, values that make sense, and the
// draw counts of the one-draw paths.
TEST(PerfBench, QuickRunReportsEveryPathAndN) {
  const std::string json = outputDir() + "/bench_quick.json";
  const std::string chart = outputDir() + "/bench_quick.png";
  std::remove(json.c_str());
  // $MESHTEXT_BENCH overrides the build's path (the device pack has bin/meshtext-bench).
  const char* bench = std::getenv("MESHTEXT_BENCH");
  const std::string cmd = std::string(bench ? bench : MESHTEXT_BENCH_EXE) + " --quick --validation --json " + json +
                          " --chart " + chart + " > " + outputDir() + "/bench_quick.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (output in bench_quick.txt)";
  std::ifstream in(json);
  ASSERT_TRUE(in) << json;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("validation_messages").get<int>(), 0);
  EXPECT_GT(j.at("atlas").at("texture_bytes").get<double>(), 0);
  for (const char* path : {"a", "b", "c", "d", "e"})
    for (uint64_t n : {1000u, 10000u}) {
      SCOPED_TRACE(std::string(path) + " " + std::to_string(n));
      const nlohmann::json* r = nullptr;
      for (const auto& x : j.at("results"))
        if (x.at("path") == path && x.at("n").get<uint64_t>() == n) r = &x;
      ASSERT_NE(r, nullptr);
      ASSERT_FALSE(r->at("skipped").get<bool>());
      const double gpu = r->at("gpu_ms").at("median"), cpu = r->at("cpu_ms").at("median");
      EXPECT_GT(gpu, 0);
      EXPECT_LT(gpu, 60000);
      EXPECT_GT(cpu, 0);
      EXPECT_LE(r->at("gpu_ms").at("min").get<double>(), gpu);
      EXPECT_GE(r->at("gpu_ms").at("max").get<double>(), gpu);
      EXPECT_DOUBLE_EQ(r->at("frame_ms").get<double>(), std::max(gpu, cpu));
      EXPECT_GT(r->at("glyph_bytes").get<double>(), 0);
      EXPECT_EQ(r->at("frames_measured").get<uint32_t>(), 10u);  // --quick: exactly --frames
      EXPECT_GE(r->at("build_ns_per_char").get<double>(), 0);
      const uint32_t draws = r->at("draws_per_frame");
      if (*path == 'b') {
        EXPECT_GT(draws, n);  // up to 3 per character, none for spaces
      } else {
        EXPECT_EQ(draws, 1u);
      }
      if (*path == 'a') {
        EXPECT_DOUBLE_EQ(r->at("frame_ratio_to_a").get<double>(), 1.0);
        EXPECT_EQ(r->at("name"), "mesh");
      }
      if (*path == 'e') {  // the automatic choice, named by the renderer it took
        Context* c = context();
        ASSERT_TRUE(c);
        EXPECT_EQ(r->at("name"), std::string("text-") + rendererName(defaultRenderer(*c)));
      }
    }
}

// --darken on: path (a) draws the darkened glyphs of the page's size (their tables come on top of
// the plain ones), off: the plain ones.
TEST(PerfBench, DarkenDrawsDarkenedGlyphs) {
  const char* bench = std::getenv("MESHTEXT_BENCH");
  double bytes[2] = {};
  for (int on = 0; on < 2; ++on) {
    const std::string json = outputDir() + "/bench_darken_" + std::to_string(on) + ".json";
    std::remove(json.c_str());
    const std::string cmd = std::string(bench ? bench : MESHTEXT_BENCH_EXE) +
                            " --paths a --scene page --width 320 --height 120 --sizes 12 --frames 2 --min-ms 0 "
                            "--warmup 1 --validation --darken " +
                            (on ? "on" : "off") + " --json " + json + " > " + outputDir() + "/bench_darken.txt 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (output in bench_darken.txt)";
    std::ifstream in(json);
    ASSERT_TRUE(in) << json;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("darken").get<bool>(), on == 1);
    EXPECT_EQ(j.at("validation_messages").get<int>(), 0);
    ASSERT_EQ(j.at("results").size(), 1u);
    bytes[on] = j.at("results")[0].at("glyph_bytes").get<double>();
  }
  std::printf("[darken] glyph bytes off %.0f, on %.0f\n", bytes[0], bytes[1]);
  EXPECT_GT(bytes[1], bytes[0] * 1.5);  // the darkened copy of every corpus glyph
}

// --min-ms: measured frames go on past --frames until they span the time asked for.
TEST(PerfBench, MinimumTimeMeasuresMoreFrames) {
  const std::string json = outputDir() + "/bench_min_ms.json";
  std::remove(json.c_str());
  const char* bench = std::getenv("MESHTEXT_BENCH");
  const std::string cmd = std::string(bench ? bench : MESHTEXT_BENCH_EXE) +
                          " --paths d --n 1000 --warmup 5 --frames 2 --min-ms 300 --validation --json " + json + " > " +
                          outputDir() + "/bench_min_ms.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (output in bench_min_ms.txt)";
  std::ifstream in(json);
  ASSERT_TRUE(in) << json;
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("results").size(), 1u);
  const nlohmann::json& r = j.at("results")[0];
  const uint32_t frames = r.at("frames_measured");
  const double span = r.at("measured_ms"), wall = r.at("wall_frame_ms").at("median");
  std::printf("[min-ms] %u frames measured in %.1f ms, %.3f ms apart\n", frames, span, wall);
  EXPECT_GE(span, 300.0);
  EXPECT_GE(frames, 2u);
  EXPECT_LE(frames, 5000u);
  // It measures the --frames 2, then stops at the first frame that takes the span past
  // 300 ms: past two frames, the span without its slowest frame is short of it. (Frames of
  // 1,000 characters are a few ms here, so it measures many; a machine loaded by other work
  // may take 150 ms a frame and measure only the two.)
  if (frames > 2) {
    EXPECT_LT(span - r.at("wall_frame_ms").at("max").get<double>(), 300.0);
  }
  EXPECT_LE(frames - 1, span / r.at("wall_frame_ms").at("min").get<double>() + 1);
}

// --colr at 200 characters on a small canvas in both anti-aliasing families: per effect a plain
// row and a colour row, the colour glyphs' layers launched on top of the glyphs (each colour glyph
// adds a disc and a dot of at least one glyphlet each), the ratio the two rows' GPU times.
TEST(PerfBench, ColrRunsColourAndPlainRows) {
  const char* bench = std::getenv("MESHTEXT_BENCH");
  const std::string exe = bench ? bench : MESHTEXT_BENCH_EXE;
  for (const char* mode : {"--msaa 4", "--msaa 1 --aa analytic"}) {
    SCOPED_TRACE(mode);
    const std::string json = outputDir() + "/bench_colr.json", txt = outputDir() + "/bench_colr.txt";
    std::remove(json.c_str());
    const std::string cmd = exe + " --colr --effects none,outline --n 200 --width 320 --height 180 --frames 2 " +
                            "--warmup 2 --validation " + mode + " --json " + json + " > " + txt + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (output in bench_colr.txt)";
    std::ifstream in(json);
    ASSERT_TRUE(in) << json;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("validation_messages").get<int>(), 0);
    const nlohmann::json& rows = j.at("results");
    ASSERT_EQ(rows.size(), 4u);  // (none, outline) x (plain, colr), plain first
    for (size_t i = 0; i < rows.size(); i += 2) {
      const nlohmann::json &plain = rows[i], &colr = rows[i + 1];
      SCOPED_TRACE(plain.at("effect").get<std::string>());
      EXPECT_EQ(plain.at("font"), "plain");
      EXPECT_EQ(colr.at("font"), "colr");
      EXPECT_EQ(plain.at("effect"), colr.at("effect"));
      EXPECT_EQ(plain.at("n").get<uint64_t>(), 200u);
      EXPECT_EQ(plain.at("color_glyphs").get<uint32_t>(), 0u);
      const uint64_t colourGlyphs = colr.at("color_glyphs");
      EXPECT_GT(colourGlyphs, 100u);  // 200 characters of the line, about one in six a space
      EXPECT_LT(colourGlyphs, 200u);
      EXPECT_GE(colr.at("glyphlets").get<uint64_t>(), plain.at("glyphlets").get<uint64_t>() + 2 * colourGlyphs);
      EXPECT_GT(colr.at("runs").get<uint32_t>(), plain.at("runs").get<uint32_t>());
      EXPECT_GT(colr.at("color_layer_runs").get<uint32_t>(), 0u);
      for (const nlohmann::json* r : {&plain, &colr}) {
        const double median = r->at("gpu_ms").at("median");
        EXPECT_GT(median, 0);
        EXPECT_LE(r->at("gpu_ms").at("p10").get<double>(), median);
        EXPECT_GE(r->at("gpu_ms").at("p90").get<double>(), median);
        EXPECT_GE(r->at("cpu_ms").get<double>(), 0);
      }
      EXPECT_DOUBLE_EQ(plain.at("gpu_ratio_to_plain").get<double>(), 1.0);
      EXPECT_NEAR(colr.at("gpu_ratio_to_plain").get<double>(),
                  colr.at("gpu_ms").at("median").get<double>() / plain.at("gpu_ms").at("median").get<double>(), 1e-9);
    }
    // The table: a row per font and effect.
    std::ifstream table(txt);
    const std::string out((std::istreambuf_iterator<char>(table)), std::istreambuf_iterator<char>());
    for (const char* row : {"\nplain  none ", "\ncolr   none ", "\nplain  outline ", "\ncolr   outline "})
      EXPECT_NE(out.find(row), std::string::npos) << row << " in\n" << out;
  }
  // Bad values: exit 2 with the problem named.
  for (const char* bad : {"--colr --effects glow", "--colr --gradients 10", "--colr --msaa 3"}) {
    const std::string cmd = exe + " " + bad + " > /dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << bad << ": status " << status;
  }
}

}  // namespace
}  // namespace meshtext::test
