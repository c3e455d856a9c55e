#pragma once
// What the benchmarks share: a steady clock, seconds between two of its points, and medians
// (the machine is shared and noisy: every figure is a median of repetitions).
#include <algorithm>
#include <chrono>
#include <vector>

namespace dfsi::bench {

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace dfsi::bench
