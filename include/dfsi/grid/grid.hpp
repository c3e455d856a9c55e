#pragma once
// Uniform Cartesian grid of cells in 2D or 3D: the cell-centred storage of DESIGN decision 1.
#include <algorithm>
#include <array>
#include <cmath>

#include "dfsi/core/box.hpp"
#include "dfsi/core/error.hpp"

namespace dfsi::grid {

template <int dim, class Real = double>
class Grid : DimensionCheck<dim> {
 public:
  using Point = Vec<dim, Real>;

  Grid(const std::array<int, dim>& cells, const Point& lower, const Point& upper) : lower_(lower), upper_(upper) {
    static const char* axis_name = "xyz";
    for (int d = 0; d < dim; ++d) {
      if (cells[d] <= 0) fail("grid: the number of cells along {} must be positive, got {}", axis_name[d], cells[d]);
      if (!std::isfinite(lower[d]) || !std::isfinite(upper[d]))
        fail("grid: the bounds along {} must be finite numbers, got [{}, {}]", axis_name[d], lower[d], upper[d]);
      if (!(upper[d] > lower[d]))
        fail("grid: the upper bound along {} ({}) must exceed the lower bound ({})", axis_name[d], upper[d], lower[d]);
      box_.hi[d] = cells[d];
      spacing_[d] = (upper[d] - lower[d]) / cells[d];
    }
  }

  int cells(int axis) const { return box_.hi[axis]; }
  std::ptrdiff_t cell_count() const { return box_.count(); }
  Real spacing(int axis) const { return spacing_[axis]; }
  Real lower(int axis) const { return lower_[axis]; }
  Real upper(int axis) const { return upper_[axis]; }
  const Box<dim>& box() const { return box_; }
  Real cell_volume() const {
    Real v = 1;
    for (int d = 0; d < dim; ++d) v *= spacing_[d];
    return v;
  }
  Real min_spacing() const {
    Real h = spacing_[0];
    for (int d = 1; d < dim; ++d) h = std::min(h, spacing_[d]);
    return h;
  }

  Point cell_centre(int i, int j, int k = 0) const {
    const int idx[3] = {i, j, k};
    Point x;
    for (int d = 0; d < dim; ++d) x[d] = lower_[d] + (idx[d] + Real(0.5)) * spacing_[d];
    return x;
  }
  // Centre of the face normal to `axis` at the low side of cell (i, j, k).
  Point face_centre(int axis, int i, int j, int k = 0) const {
    Point x = cell_centre(i, j, k);
    x[axis] -= Real(0.5) * spacing_[axis];
    return x;
  }

 private:
  Box<dim> box_;
  Point lower_, upper_;
  std::array<Real, dim> spacing_{};
};

// Cells whose centres lie within the world-frame box (a body's bounding box, widened by a band;
// DESIGN decision 5): centre ± (half + band), clipped to the grid.
template <int dim, class Real>
Box<dim> cells_near(const Grid<dim, Real>& g, const Vec<dim, Real>& centre, const Vec<dim, Real>& half, Real band) {
  Box<dim> b;
  for (int d = 0; d < dim; ++d) {
    const Real lo = centre[d] - half[d] - band, hi = centre[d] + half[d] + band;
    b.lo[d] = std::max(0, int(std::floor((lo - g.lower(d)) / g.spacing(d) - Real(0.5))));
    b.hi[d] = std::min(g.cells(d), int(std::ceil((hi - g.lower(d)) / g.spacing(d) - Real(0.5))) + 1);
    if (b.hi[d] < b.lo[d]) b.hi[d] = b.lo[d];
  }
  return b;
}

}  // namespace dfsi::grid
