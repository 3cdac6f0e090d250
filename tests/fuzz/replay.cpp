// The fuzz targets in the ordinary test suite (any compiler, no libFuzzer): every committed
// regression input of a target (tests/fuzz/regressions/<target>/, one file per bug the
// fuzzers found, named after it) goes through the target's LLVMFuzzerTestOneInput, whose
// checks abort on a bug. MESHTEXT_REPLAY_EXTRA (a folder) replays more, e.g. a corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

std::vector<std::filesystem::path> inputs(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::filesystem::path& dir) {
  for (const auto& file : inputs(dir)) {
    SCOPED_TRACE(file.string());
    std::ifstream f(file, std::ios::binary);
    const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(f), {}};
    EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0);
  }
}

TEST(FuzzReplay, RegressionInputs) {
  ASSERT_FALSE(inputs(MESHTEXT_REPLAY_DIR).empty()) << "no inputs in " << MESHTEXT_REPLAY_DIR;
  replay(MESHTEXT_REPLAY_DIR);
  if (const char* extra = std::getenv("MESHTEXT_REPLAY_EXTRA")) replay(extra);
}

}  // namespace
