#pragma once
// The columns of the FFT backend's inverse (linalg/fft.hpp) without a solve each. On a uniform
// grid, A = a I − b L_h commutes with shifts once each face's condition is replaced by the mirror
// image it stands for (Neumann: even about the face, Dirichlet: odd, periodic: a copy), so
//   A⁻¹ e_r = Σ_images sign · G(· − r_image),
// G the Green's function of the periodic extension (period 2n along an axis, 4n for a mixed
// Neumann–Dirichlet pair, n for a periodic axis). G is even, so half a period per axis holds it,
// tabulated once per operator by one DCT-I (one solve's cost). A column then costs 2^dim table
// reads per node it is read at: the capacitance matrix of a moving sharp interface
// (sim/ghost_fluid.hpp) needs no solve for a row new to it and keeps no columns. A singular
// operator gives the zero-mean columns, as the FFT solver does.
#include <fftw3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "dfsi/core/box.hpp"
#include "dfsi/linalg/fft.hpp"
#include "dfsi/linalg/grid_operator.hpp"

namespace dfsi::linalg {

template <int dim, class Real = double>
class GreenColumns {
  static_assert(std::is_same<Real, double>::value, "the Green's function is tabulated with double FFTW");

 public:
  // Whether op's columns can be tabulated: each period must be even (a periodic axis of odd
  // length is not).
  static bool available(const GridOperator<dim, Real>& op) {
    for (int d = 0; d < dim; ++d)
      if (op.side_of(d, 0) == Side::Periodic && op.cells[d] % 2 != 0) return false;
    return true;
  }

  explicit GreenColumns(const GridOperator<dim, Real>& op) : op_(op) {
    op.validate();
    for (int d = 0; d < dim; ++d) cells_.hi[std::size_t(d)] = op.cells[std::size_t(d)];
    if (!available(op)) fail("green: a periodic axis of odd length has no even period to tabulate");
    std::ptrdiff_t count = 1;
    Real norm = 1;
    for (int d = 0; d < dim; ++d) {
      const Side lo = op.side_of(d, 0), hi = op.side_of(d, 1);
      const int n = op.cells[d];
      period_[d] = lo == Side::Periodic ? n : lo == hi ? 2 * n : 4 * n;
      extent_[d] = period_[d] / 2 + 1;
      count *= extent_[d];
      norm *= Real(period_[d]);
    }
    // The periodic extension's eigenvalues at the wave numbers 0 … P/2 of each axis, into the
    // table; the DCT-I sums them over the whole period (their evenness doubles the inner ones).
    table_.resize(std::size_t(count));
    std::array<std::vector<Real>, dim> mu;
    for (int d = 0; d < dim; ++d) {
      const Real h = op.spacing[d];
      for (int k = 0; k < extent_[d]; ++k) {
        const Real s = std::sin(Real(M_PI) * k / period_[d]);
        mu[d].push_back(4 * s * s / (h * h));
      }
    }
    const int nz = dim == 3 ? extent_[dim - 1] : 1;
    Real* t = table_.data();
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < extent_[1]; ++j)
        for (int i = 0; i < extent_[0]; ++i) {
          const Real lambda = mu[0][i] + mu[1][j] + (dim == 3 ? mu[dim - 1][k] : Real(0));
          *t++ = Real(1) / (norm * (op.diagonal + op.laplacian * lambda));
        }
    if (op.singular()) table_[0] = 0;  // the constant mode: zero-mean columns
    int size[dim];
    fftw_r2r_kind kind[dim];
    for (int d = 0; d < dim; ++d) {
      size[d] = extent_[dim - 1 - d];  // FFTW is row-major: the axes reversed
      kind[d] = FFTW_REDFT00;
    }
    fftw_plan plan = nullptr;
    {
      const std::lock_guard<std::mutex> lock(fftw_planner());
      plan = fftw_plan_r2r(dim, size, table_.data(), table_.data(), kind, FFTW_ESTIMATE);
    }
    if (!plan) fail("green: FFTW could not plan a DCT-I of this size");
    fftw_execute(plan);
    const std::lock_guard<std::mutex> lock(fftw_planner());
    fftw_destroy_plan(plan);
  }

  const GridOperator<dim, Real>& op() const { return op_; }

  // A⁻¹ e_r at the cells `support` (solver order, x fastest) into out.
  void gather(std::ptrdiff_t r, const std::vector<std::ptrdiff_t>& support, Real* out) const {
    Images images[3];
    const auto source = cells_.cell(r);
    for (int d = 0; d < dim; ++d) images[d] = mirror(d, source[d]);
    if (dim == 2) images[2] = Images{};
    const std::ptrdiff_t row = extent_[0], layer = std::ptrdiff_t(extent_[0]) * extent_[1];
    for (std::size_t s = 0; s < support.size(); ++s) {
      const auto q = cells_.cell(support[s]);
      // the table's offsets of the distances to each image, per axis
      std::ptrdiff_t at[3][4];
      for (int d = 0; d < dim; ++d)
        for (int m = 0; m < images[d].count; ++m) at[d][m] = fold(d, q[d] - images[d].position[m]);
      if (dim == 2) at[2][0] = 0;
      Real value = 0;
      for (int c = 0; c < images[2].count; ++c)
        for (int b = 0; b < images[1].count; ++b) {
          const Real* line = table_.data() + at[2][c] * layer + at[1][b] * row;
          const Real sign = images[2].sign[c] * images[1].sign[b];
          for (int a = 0; a < images[0].count; ++a) value += sign * images[0].sign[a] * line[at[0][a]];
        }
      out[s] = value;
    }
  }

 private:
  struct Images {
    int count = 1;
    int position[4] = {0, 0, 0, 0};
    Real sign[4] = {1, 1, 1, 1};
  };

  // The sources standing for a unit source at cell i along axis d: itself, its mirror in the low
  // face (cell −1 − i), and for a mixed pair its mirror in the high face (2n − 1 − i) and the
  // shift by 2n that the two reflections make.
  Images mirror(int d, int i) const {
    const Side lo = op_.side_of(d, 0), hi = op_.side_of(d, 1);
    Images m;
    m.position[0] = i;
    if (lo == Side::Periodic) return m;
    const Real s_lo = lo == Side::Neumann ? 1 : -1, s_hi = hi == Side::Neumann ? 1 : -1;
    const int n = op_.cells[d];
    m.count = 2;
    m.position[1] = -1 - i;
    m.sign[1] = s_lo;
    if (lo == hi) return m;
    m.count = 4;
    m.position[2] = 2 * n - 1 - i;
    m.sign[2] = s_hi;
    m.position[3] = i + 2 * n;
    m.sign[3] = s_lo * s_hi;
    return m;
  }
  // The table's index of a distance along axis d: G is periodic and even.
  std::ptrdiff_t fold(int d, int distance) const {
    const int p = period_[d];
    int r = distance % p;
    if (r < 0) r += p;
    return std::min(r, p - r);
  }

  GridOperator<dim, Real> op_;
  Box<dim> cells_;  // the operator's, from 0: a cell index's (i, j, k)
  std::array<int, dim> period_{}, extent_{};
  std::vector<Real> table_;  // G on [0, P/2] per axis, x fastest
};

}  // namespace dfsi::linalg
