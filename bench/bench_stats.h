#pragma once
// The percentiles the timed loops print (edit-loop, trace), which Google
// Benchmark's statistics do not give.
#include <algorithm>
#include <vector>

namespace bifa::bench {

// The value at quantile q (0..1) of `v`, nearest rank; 0 for no values.
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  return v[k];
}

}  // namespace bifa::bench
