// meshtext-bench's summary of a series of timings (ms): the median (the mean of the two middle
// values for an even count), the 10th and 90th percentiles (the value at the nearest rank of
// q (n - 1)), the least and the most. Used by every table of the benchmark.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshtext {

struct Stats {
  double median = 0, p10 = 0, p90 = 0, min = 0, max = 0;
};

// All 0 for an empty series.
inline Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[size_t(std::lround(q * double(v.size() - 1)))]; };
  s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  s.p10 = at(0.1), s.p90 = at(0.9), s.min = v.front(), s.max = v.back();
  return s;
}

}  // namespace meshtext
