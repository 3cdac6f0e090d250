// A corpus of real icons against librsvg: the fixed sample of Debian's breeze-icon-theme listed
// in tests/data/breeze-sample.txt (298 files: every 17th of the theme's sorted files; its
// header says how it was made), gradients, <style> classes and currentColor among them. Each
// icon is drawn at its own size (1x) and at 8x on a canvas of that size, with analytic
// anti-aliasing (the exact area, as cairo's), and compared with rsvg-convert at the same place
// (svg_compare.h). A file passes when at both sizes its edge pixels are within the analytic
// tolerance (kSvgAnalyticTolerance, mean absolute error 0.02) and at most 0.5% of all its
// pixels are off by more than 0.1. The test prints every file's numbers, the pass rate and
// the worst files, and requires at least 95% to pass; the README lists the files that do not
// and why. Skipped where the theme is not installed (scripts/setup.sh installs it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "meshtext/vector.h"
#include "support/svg_compare.h"

namespace meshtext::test {
namespace {

const std::string kBreezeDir = "/usr/share/icons/breeze/";
const std::string kSampleList = std::string(MESHTEXT_SOURCE_DIR) + "/tests/data/breeze-sample.txt";
constexpr double kRequiredPassRate = 0.95, kBadPixels = 0.005;

// MESHTEXT_BREEZE_SAMPLE=FILE compares the icons FILE lists instead (the same format), for
// looking beyond the fixed sample.
std::string sampleList() {
  const char* other = std::getenv("MESHTEXT_BREEZE_SAMPLE");
  return other && *other ? other : kSampleList;
}

std::vector<std::string> sampleFiles() {
  std::vector<std::string> files;
  std::ifstream in(sampleList());
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') files.push_back(line);
  return files;
}

struct FileResult {
  std::string file;
  double worstEdge = 0, worstBad = 0;  // over both sizes
  size_t warnings = 0;
  bool pass = true;
};

class SvgBreeze : public VulkanTest {
 protected:
  // One icon at 1x and 8x; false where it could not be drawn or compared at all.
  bool compareIcon(TextSystem& sys, const std::string& file, FileResult& out) {
    const std::string path = kBreezeDir + file;
    std::vector<std::string> warnings;
    Expected<ArtId> art = addSystemSvg(sys, path, &warnings);
    EXPECT_TRUE(art) << art.error();
    if (!art) return false;
    out.warnings = warnings.size();
    const ArtSlot& slot = systemArt(sys, *art);
    const double w = slot.viewBox[2], h = slot.viewBox[3];
    for (uint32_t zoom : {1u, 8u}) {
      // The canvas is the icon's box in px at this size (the viewBox fitted into it).
      auto d = loadSvg(path);
      if (!d) return false;
      const uint32_t cw = std::max(1u, uint32_t(std::lround(d->width * zoom)));
      const uint32_t ch = std::max(1u, uint32_t(std::lround(d->height * zoom)));
      auto r = compareWithRsvg(*ctx, sys, *art, path, std::min(cw, 512u), std::min(ch, 512u));
      EXPECT_TRUE(r) << file << ": " << (r ? "" : r.error());
      if (!r) return false;
      std::printf(
          "breeze file=%s zoom=%ux canvas=%ux%u box=%gx%g edge_mae=%.4f all_mae=%.4f off_0.1=%.3f%% warnings=%zu\n",
          file.c_str(), zoom, cw, ch, w, h, r->edge.mean, r->all.mean, 100 * r->all.bad, warnings.size());
      out.worstEdge = std::max(out.worstEdge, r->edge.mean);
      out.worstBad = std::max(out.worstBad, r->all.bad);
      const bool ok = r->edge.mean <= kSvgAnalyticTolerance && r->all.bad <= kBadPixels;
      out.pass &= ok;
      if (!ok || std::getenv("MESHTEXT_SVG_IMAGES")) {
        std::string name = file;
        std::replace(name.begin(), name.end(), '/', '_');
        writeDiff(outputDir() + "/breeze_" + name + "_" + std::to_string(zoom) + "x", r->got.image, r->reference);
      }
    }
    for (const std::string& warning : warnings) std::printf("  warning: %s\n", warning.c_str());
    return true;
  }
};

TEST_F(SvgBreeze, SampleMatchesRsvgConvertAt1xAnd8x) {
  if (!std::filesystem::is_directory(kBreezeDir)) GTEST_SKIP() << "breeze-icon-theme not installed: " << kBreezeDir;
  const std::vector<std::string> files = sampleFiles();
  if (sampleList() == kSampleList) {
    ASSERT_GE(files.size(), 250u) << kSampleList;
  }
  ASSERT_FALSE(files.empty()) << sampleList() << ": no icons listed";
  std::vector<FileResult> results;
  uint32_t missing = 0;
  for (const std::string& file : files) {
    if (!std::filesystem::exists(kBreezeDir + file)) {
      std::printf("breeze file=%s missing\n", file.c_str());
      ++missing;
      continue;
    }
    // A system per icon keeps every icon's tables small and its failures its own.
    auto sys = createSvgTextSystem(*ctx, AntiAliasing::Analytic);
    ASSERT_TRUE(sys) << sys.error();
    FileResult r{file};
    if (!compareIcon(**sys, file, r)) r.pass = false;
    results.push_back(r);
  }
  const size_t passed =
      size_t(std::count_if(results.begin(), results.end(), [](const FileResult& r) { return r.pass; }));
  const double rate = results.empty() ? 0 : double(passed) / double(results.size());
  std::sort(results.begin(), results.end(), [](const FileResult& a, const FileResult& b) {
    return a.worstBad + a.worstEdge > b.worstBad + b.worstEdge;
  });
  std::printf("breeze_summary files=%zu missing=%u passed=%zu pass_rate=%.1f%%\n", results.size(), missing, passed,
              100 * rate);
  for (size_t i = 0; i < std::min<size_t>(10, results.size()); ++i)
    std::printf("breeze_worst file=%s edge_mae=%.4f off_0.1=%.3f%% warnings=%zu %s\n", results[i].file.c_str(),
                results[i].worstEdge, 100 * results[i].worstBad, results[i].warnings,
                results[i].pass ? "pass" : "FAIL");
  EXPECT_EQ(missing, 0u) << "the sample names files the installed theme lacks";
  EXPECT_GE(rate, kRequiredPassRate) << passed << " of " << results.size() << " icons within the tolerances";
}

}  // namespace
}  // namespace meshtext::test
