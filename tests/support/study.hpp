#pragma once
// Helpers of the convergence studies: error norms, observed orders and the results CSV.
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"

namespace dfsi::test {

struct Norms {
  double l2 = 0, linf = 0;
};

// Discrete L2 (volume-weighted, normalised by the domain volume) and L∞ of f − exact over
// the cells; `shift` is subtracted from f first (a pressure defined up to a constant).
template <int dim, class F>
Norms error_norms(const grid::Grid<dim>& g, const grid::Field<dim>& f, F&& exact, double shift = 0) {
  Norms n;
  double volume = 0;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    const double e = f(i, j, k) - shift - exact(g.cell_centre(i, j, k));
    n.l2 += e * e * g.cell_volume();
    volume += g.cell_volume();
    n.linf = std::max(n.linf, std::abs(e));
  });
  n.l2 = std::sqrt(n.l2 / volume);
  return n;
}

inline Norms combine(const Norms& a, const Norms& b) { return {std::sqrt(a.l2 * a.l2 + b.l2 * b.l2), std::max(a.linf, b.linf)}; }

// Largest difference between the velocities of two solvers on the same grid.
template <class A, class B>
double max_velocity_difference(const A& a, const B& b) {
  double diff = 0;
  for (std::size_t c = 0; c < a.velocity().size(); ++c)
    for_each_cell(a.grid().box(),
                  [&](int i, int j, int k) { diff = std::max(diff, std::abs(a.velocity(c)(i, j, k) - b.velocity(c)(i, j, k))); });
  return diff;
}

// Observed order between successive refinements, by least squares over all of them.
inline double observed_order(const std::vector<double>& h, const std::vector<double>& e) {
  const std::size_t n = h.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = std::log(h[i]), y = std::log(e[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Order between the last two runs (the asymptotic one).
inline double last_order(const std::vector<double>& h, const std::vector<double>& e) {
  const std::size_t n = h.size();
  return std::log(e[n - 1] / e[n - 2]) / std::log(h[n - 1] / h[n - 2]);
}

}  // namespace dfsi::test
