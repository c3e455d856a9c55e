#pragma once
// The neighbour search of the collision laws: the pairs of bodies whose bounding spheres come
// within a margin of each other, from a list of the bodies in each cell of a uniform grid as
// wide as the largest such sphere. Each body meets only the bodies of its cell and the cells
// around it, so the cost grows with the number of bodies, not with its square; the storage is
// kept from call to call.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "dfsi/core/box.hpp"

namespace dfsi::collision {

template <int dim, class Real = double>
class CellList {
 public:
  // The pairs (i, j), i < j, with |x_i − x_j| < r_i + r_j + margin, in `pairs` (replaced).
  void pairs(const std::vector<Vec<dim, Real>>& centres, const std::vector<Real>& radii, Real margin,
             std::vector<std::pair<int, int>>& pairs) {
    pairs.clear();
    const int n = int(centres.size());
    if (n < 2) return;
    Vec<dim, Real> lo = centres[0], hi = centres[0];
    Real largest = 0;
    for (int i = 0; i < n; ++i) {
      lo = lo.cwiseMin(centres[i]);
      hi = hi.cwiseMax(centres[i]);
      largest = std::max(largest, radii[std::size_t(i)]);
    }
    // cells at least as wide as the farthest reach, and no more cells than a few per body
    Real width = std::max(2 * largest + margin, Real(1e-300));
    long cells = 1;
    for (;;) {
      cells = 1;
      for (int d = 0; d < dim; ++d) cells *= counts_[d] = std::max(1, int(std::floor((hi[d] - lo[d]) / width)) + 1);
      if (cells <= 4L * n) break;
      width *= 2;
    }
    lower_ = lo;
    width_ = width;
    // counting sort of the bodies by cell
    start_.assign(std::size_t(cells + 1), 0);
    cell_of_.resize(std::size_t(n));
    for (int i = 0; i < n; ++i) ++start_[std::size_t((cell_of_[std::size_t(i)] = cell(centres[std::size_t(i)])) + 1)];
    for (long c = 0; c < cells; ++c) start_[std::size_t(c + 1)] += start_[std::size_t(c)];
    sorted_.resize(std::size_t(n));
    fill_ = start_;
    for (int i = 0; i < n; ++i) sorted_[std::size_t(fill_[std::size_t(cell_of_[std::size_t(i)])]++)] = i;
    for (int i = 0; i < n; ++i) {
      const std::array<int, 3> c = coordinates(centres[std::size_t(i)]);
      std::array<int, 3> lo_c{0, 0, 0}, hi_c{0, 0, 0};
      for (int d = 0; d < dim; ++d) lo_c[d] = std::max(0, c[d] - 1), hi_c[d] = std::min(counts_[d] - 1, c[d] + 1);
      for (int k = lo_c[2]; k <= hi_c[2]; ++k)
        for (int j = lo_c[1]; j <= hi_c[1]; ++j)
          for (int m = lo_c[0]; m <= hi_c[0]; ++m) {
            const long id = m + long(counts_[0]) * (j + long(counts_[1]) * k);
            for (long s = start_[std::size_t(id)]; s < start_[std::size_t(id + 1)]; ++s) {
              const int other = sorted_[std::size_t(s)];
              if (other <= i) continue;
              const Real reach = radii[std::size_t(i)] + radii[std::size_t(other)] + margin;
              if ((centres[std::size_t(i)] - centres[std::size_t(other)]).squaredNorm() < reach * reach)
                pairs.emplace_back(i, other);
            }
          }
    }
  }

 private:
  std::array<int, 3> coordinates(const Vec<dim, Real>& x) const {
    std::array<int, 3> c{0, 0, 0};
    for (int d = 0; d < dim; ++d) c[d] = std::min(counts_[d] - 1, int((x[d] - lower_[d]) / width_));
    return c;
  }
  long cell(const Vec<dim, Real>& x) const {
    const std::array<int, 3> c = coordinates(x);
    return c[0] + long(counts_[0]) * (c[1] + long(counts_[1]) * c[2]);
  }

  std::array<int, 3> counts_{1, 1, 1};
  Vec<dim, Real> lower_ = Vec<dim, Real>::Zero();
  Real width_ = 1;
  std::vector<long> start_, fill_, cell_of_;
  std::vector<int> sorted_;
};

}  // namespace dfsi::collision
