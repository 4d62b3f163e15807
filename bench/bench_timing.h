#pragma once
// Timing for the benchmarks: the median (and minimum) of several runs after a warm-up.
#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

namespace fc {

// Median and minimum seconds of `runs` calls of f after one warm-up call.
template <class F>
std::pair<double, double> time_runs(int runs, F&& f) {
  f();
  std::vector<double> secs;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    secs.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const double min = *std::min_element(secs.begin(), secs.end());
  std::sort(secs.begin(), secs.end());
  const std::size_t n = secs.size();
  return {n % 2 ? secs[n / 2] : 0.5 * (secs[n / 2 - 1] + secs[n / 2]), min};
}

}  // namespace fc
