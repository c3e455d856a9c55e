#pragma once
// A published curve y(x) read from a table (its first two columns), linearly interpolated; NaN
// outside its range, so that comparisons skip what the reference does not cover.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "dfsi/io/csv.hpp"

namespace dfsi::io {

class ReferenceCurve {
 public:
  explicit ReferenceCurve(const std::filesystem::path& path) {
    for (const auto& row : read_table(path))
      if (row.size() >= 2) points_.emplace_back(row[0], row[1]);
    std::sort(points_.begin(), points_.end());
    if (points_.size() < 2) fail("reference curve {}: fewer than two points", path.string());
  }

  double operator()(double x) const {
    if (x < points_.front().first || x > points_.back().first) return NAN;
    auto upper = std::lower_bound(points_.begin(), points_.end(), x, [](const auto& p, double v) { return p.first < v; });
    if (upper == points_.begin()) return upper->second;
    const auto lower = upper - 1;
    const double a = (x - lower->first) / (upper->first - lower->first);
    return (1 - a) * lower->second + a * upper->second;
  }

  double front() const { return points_.front().first; }
  double back() const { return points_.back().first; }

 private:
  std::vector<std::pair<double, double>> points_;
};

}  // namespace dfsi::io
