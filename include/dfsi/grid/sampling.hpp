#pragma once
// A cell-centred field read at any point: multilinear interpolation between the 2^dim cell
// centres around it (bilinear in 2D, trilinear in 3D), the point clamped to the centres' hull so
// that a probe on or past a wall reads the nearest cells.
#include <algorithm>
#include <array>

#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"

namespace dfsi::grid {

template <int dim, class Real>
Real sample(const Field<dim, Real>& f, const Grid<dim, Real>& g, const Vec<dim, Real>& x) {
  std::array<int, 3> i0{0, 0, 0};
  std::array<Real, 3> a{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    if (g.cells(d) < 2) fail("sample: the grid needs two cells on axis {} to interpolate, it has {}", d, g.cells(d));
    const Real s = std::clamp((x[d] - g.lower(d)) / g.spacing(d) - Real(0.5), Real(0), Real(g.cells(d) - 1));
    i0[std::size_t(d)] = std::min(int(s), g.cells(d) - 2);
    a[std::size_t(d)] = s - Real(i0[std::size_t(d)]);
  }
  Real v = 0;
  for (int c = 0; c < (1 << dim); ++c) {
    Real w = 1;
    std::array<int, 3> i = i0;
    for (int d = 0; d < dim; ++d) {
      const bool upper = (c >> d) & 1;
      w *= upper ? a[std::size_t(d)] : 1 - a[std::size_t(d)];
      i[std::size_t(d)] += upper;
    }
    v += w * f(i[0], i[1], i[2]);
  }
  return v;
}

namespace detail {
template <class T>
struct NotDeduced {
  using type = T;
};
}  // namespace detail

// Every component of a vector field at x (dim from the grid: std::array's size is no int).
template <int dim, class Real>
Vec<dim, Real> sample(const typename detail::NotDeduced<VectorField<dim, Real>>::type& u, const Grid<dim, Real>& g,
                      const Vec<dim, Real>& x) {
  Vec<dim, Real> v;
  for (int d = 0; d < dim; ++d) v[d] = sample(u[d], g, x);
  return v;
}

}  // namespace dfsi::grid
