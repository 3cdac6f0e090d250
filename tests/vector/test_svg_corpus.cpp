// Real editor exports against librsvg: a fixed sample of the scalable icons of Debian's
// adwaita-icon-theme (installed with GTK; the test is skipped without it), each fitted to a
// 64 x 64 canvas (4x the icons' 16 px) through MSAA and analytic anti-aliasing and compared
// with rsvg-convert of the same file at the same place (svg_compare.h: mean edge error and
// flat pixels). A file drawn without warnings must be within the tolerances of the SVG
// goldens (the edge error 0.02 analytic, 0.04 through 4x MSAA); a file with warnings (a feature not supported) is counted and its warnings are
// printed, its error reported but not held to them. MESHTEXT_SVG_CORPUS=all runs every SVG
// of the theme instead of the sample (not in CI: hundreds of files).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "meshtext/vector.h"
#include "support/svg_compare.h"

namespace meshtext::test {
namespace {

const std::string kThemeDir = "/usr/share/icons/Adwaita/scalable/";
constexpr uint32_t kCorpusCanvas = 64;

// Every 22nd file of the theme's sorted list (adwaita-icon-theme 43): paths, groups, classes,
// style attributes and group opacity.
const char* const kSample[] = {"actions/action-unavailable-symbolic.svg",
                               "actions/document-revert-symbolic-rtl.svg",
                               "actions/find-location-symbolic.svg",
                               "actions/format-text-underline-symbolic.svg",
                               "actions/list-add-symbolic.svg",
                               "actions/media-seek-backward-symbolic-rtl.svg",
                               "actions/star-new-symbolic.svg",
                               "actions/view-list-bullet-symbolic-rtl.svg",
                               "actions/view-sort-descending-symbolic-rtl.svg",
                               "categories/emoji-symbols-symbolic.svg",
                               "devices/colorimeter-colorhug-symbolic.svg",
                               "devices/media-optical-cd-symbolic.svg",
                               "devices/uninterruptible-power-supply-symbolic.svg",
                               "emotes/face-embarrassed-symbolic.svg",
                               "legacy/accessories-text-editor-symbolic.svg",
                               "legacy/preferences-desktop-apps-symbolic.svg",
                               "legacy/system-users-symbolic.svg",
                               "mimetypes/x-office-presentation-symbolic.svg",
                               "status/appointment-soon-symbolic.svg",
                               "status/battery-level-10-symbolic.svg",
                               "status/bluetooth-disabled-symbolic.svg",
                               "status/folder-drag-accept-symbolic.svg",
                               "status/microphone-sensitivity-medium-symbolic.svg",
                               "status/network-cellular-offline-rtl-symbolic.svg",
                               "status/network-receive-symbolic-rtl.svg",
                               "status/network-wireless-signal-excellent-symbolic.svg",
                               "status/power-profile-power-saver-symbolic-rtl.svg",
                               "status/thunderbolt-acquiring-symbolic.svg",
                               "status/weather-showers-scattered-symbolic.svg",
                               "ui/selection-end-symbolic-rtl.svg"};

std::vector<std::string> corpusFiles() {
  std::vector<std::string> files;
  const char* all = std::getenv("MESHTEXT_SVG_CORPUS");
  if (all && std::string(all) == "all") {
    for (const auto& e : std::filesystem::recursive_directory_iterator(kThemeDir))
      if (e.is_regular_file() && e.path().extension() == ".svg")
        files.push_back(e.path().string().substr(kThemeDir.size()));
    std::sort(files.begin(), files.end());
  } else {
    files.assign(std::begin(kSample), std::end(kSample));
  }
  return files;
}

struct Tally {
  uint32_t files = 0, withWarnings = 0, overTolerance = 0;
  double sum = 0, worst = 0;
  std::string worstFile;
};

class SvgCorpus : public VulkanTest {
 protected:
  // One file through `sys`: its error against rsvg-convert, or a failure.
  void compareFile(TextSystem& sys, const std::string& file, AntiAliasing aa, Tally& tally) {
    const char* mode = antiAliasingName(aa);
    const std::string path = kThemeDir + file;
    std::vector<std::string> warnings;
    auto art = addSystemSvg(sys, path, &warnings);
    ASSERT_TRUE(art) << art.error();
    auto drawing = loadSvg(path);
    ASSERT_TRUE(drawing) << drawing.error();
    const ArtSlot& slot = systemArt(sys, *art);
    const ArtPlacement p = fitViewBox(slot, kCorpusCanvas, kCorpusCanvas);
    Registry registry;
    VectorArt& va = add<VectorArt>(registry, createEntity(registry));
    va.art = *art;
    va.scale = p.scale;
    va.positionPx[0] = float(p.x + p.scale * slot.viewBox[0]);
    va.positionPx[1] = float(p.y + p.scale * slot.viewBox[1]);
    const Rendered got = renderFrame(*ctx, sys, registry, kCorpusCanvas, kCorpusCanvas);
    auto ref = rsvgReference(path, p.scale * slot.viewBox[2] / drawing->width, va.positionPx[0], va.positionPx[1],
                             kCorpusCanvas, kCorpusCanvas);
    ASSERT_TRUE(ref) << ref.error();
    const EdgeError e = compareImages(got.image, *ref);
    std::printf("svg_corpus file=%s mode=%s mae=%.4f edge_pixels=%u flat_off=%.3f%% warnings=%zu\n", file.c_str(), mode,
                e.mean, e.edgePixels, 100 * e.flatBad, warnings.size());
    for (const std::string& w : warnings) std::printf("  warning: %s\n", w.c_str());
    const bool ok = e.mean <= svgTolerance(aa) && e.flatBad <= kSvgFlatTolerance;
    tally.files++;
    tally.sum += e.mean;
    if (e.mean > tally.worst) tally.worst = e.mean, tally.worstFile = file;
    if (!warnings.empty()) {
      tally.withWarnings++;
      return;
    }
    tally.overTolerance += !ok;
    EXPECT_TRUE(ok) << file << " (" << mode << "): mean edge error " << e.mean << ", flat pixels off " << e.flatBad;
    if (!ok || std::getenv("MESHTEXT_SVG_IMAGES")) {
      std::string name = file;
      std::replace(name.begin(), name.end(), '/', '_');
      writeDiff(outputDir() + "/svg_corpus_" + name + "_" + mode, got.image, *ref);
    }
  }
};

TEST_F(SvgCorpus, AdwaitaIconsMatchRsvgConvert) {
  if (!std::filesystem::is_directory(kThemeDir)) GTEST_SKIP() << "adwaita-icon-theme not installed: " << kThemeDir;
  const std::vector<std::string> files = corpusFiles();
  for (AntiAliasing aa : {AntiAliasing::SampleShading, AntiAliasing::Analytic}) {
    const char* mode = antiAliasingName(aa);
    auto sys = createSvgTextSystem(*ctx, aa);
    ASSERT_TRUE(sys) << sys.error();
    Tally tally;
    uint32_t missing = 0;
    for (const std::string& file : files) {
      if (!std::filesystem::exists(kThemeDir + file)) {
        std::printf("svg_corpus file=%s missing\n", file.c_str());
        ++missing;
        continue;
      }
      compareFile(**sys, file, aa, tally);
    }
    std::printf("svg_corpus_summary mode=%s files=%u missing=%u with_warnings=%u over_tolerance=%u mean_mae=%.4f "
                "worst_mae=%.4f (%s)\n",
                mode, tally.files, missing, tally.withWarnings, tally.overTolerance,
                tally.files ? tally.sum / tally.files : 0.0, tally.worst, tally.worstFile.c_str());
    EXPECT_GT(tally.files, 0u) << "no file of the sample found under " << kThemeDir;
  }
}

}  // namespace
}  // namespace meshtext::test
