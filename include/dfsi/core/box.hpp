#pragma once
// Index boxes and the loop over their cells. Internally every box has three axes; a 2D box has
// the single layer k = 0, so one loop nest serves both dimensions without a branch per cell.
#include <array>
#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

namespace dfsi {

template <int dim>
struct DimensionCheck {
  static_assert(dim == 2 || dim == 3, "dfsi components exist for dim = 2 and dim = 3 only");
};

template <int dim, class Real = double>
using Vec = Eigen::Matrix<Real, dim, 1>;

// Half-open box of cells [lo, hi) on each axis; axes >= dim are [0, 1).
template <int dim>
struct Box : DimensionCheck<dim> {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> hi{1, 1, 1};

  int size(int axis) const { return hi[axis] - lo[axis]; }
  std::ptrdiff_t count() const { return std::ptrdiff_t(size(0)) * size(1) * size(2); }
  // The position of cell (i, j, k) in the box's storage order (i fastest), and its inverse.
  std::ptrdiff_t index(int i, int j, int k) const {
    return (i - lo[0]) + std::ptrdiff_t(size(0)) * ((j - lo[1]) + std::ptrdiff_t(size(1)) * (k - lo[2]));
  }
  std::array<int, 3> cell(std::ptrdiff_t m) const {
    const std::ptrdiff_t layer = std::ptrdiff_t(size(0)) * size(1);
    return {lo[0] + int(m % size(0)), lo[1] + int((m / size(0)) % size(1)), lo[2] + int(m / layer)};
  }
  bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  // The box grown by one cell on the high side of `axis`: the faces normal to that axis.
  Box faces(int axis) const {
    Box b = *this;
    ++b.hi[axis];
    return b;
  }
  // The layer of cells at index `index` of `axis`.
  Box slab(int axis, int index) const {
    Box b = *this;
    b.lo[axis] = index;
    b.hi[axis] = index + 1;
    return b;
  }
};

// Calls f(i, j, k) for every cell of the box, i fastest (the storage order of fields).
template <int dim, class F>
inline void for_each_cell(const Box<dim>& box, F&& f) {
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j)
      for (int i = box.lo[0]; i < box.hi[0]; ++i) f(i, j, k);
}

}  // namespace dfsi
