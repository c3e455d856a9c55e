#pragma once
// Preconditioned conjugate gradients for diagonal·I + χ(x) − laplacian·L_h, the Helmholtz
// operator of SPM with one projection ((5-4): the forcing φ/Δt adds to the diagonal where the
// particles are). The constant-coefficient solver (the FFT one by default) preconditions it:
// the spectrum of the preconditioned operator lies in [1, 1 + max χ / diagonal], about
// [1, 1.7] for χ = φ/Δt, so a few iterations suffice (DESIGN decision 4).
#include <cmath>
#include <limits>

#include "dfsi/core/box.hpp"
#include "dfsi/linalg/grid_operator.hpp"
#include "dfsi/linalg/matrix_solver.hpp"

namespace dfsi::linalg {

// The sizes, strides and face weights laplacian / h_d² of op's stencil.
template <int dim, class Real>
struct Stencil {
  std::array<int, 3> n{1, 1, 1};
  std::array<std::ptrdiff_t, 3> stride{1, 1, 1};
  std::array<Real, 3> weight{};
  explicit Stencil(const GridOperator<dim, Real>& op) {
    for (int d = 0; d < dim; ++d) {
      n[d] = op.cells[d];
      weight[d] = op.laplacian / (op.spacing[d] * op.spacing[d]);
    }
    stride = {1, n[0], std::ptrdiff_t(n[0]) * n[1]};
  }
};

// The entries of row m of (diagonal + extra_m) I − laplacian L_h at the cell idx, with the
// conditions of op: f(column, coefficient) for the diagonal and then each face's neighbour.
template <int dim, class Real, class F>
void for_each_entry(const GridOperator<dim, Real>& op, const Stencil<dim, Real>& st, Real extra, std::ptrdiff_t m,
                    const int (&idx)[3], F&& f) {
  Real diagonal = op.diagonal + extra;
  for (int d = 0; d < dim; ++d)
    for (int s = 0; s < 2; ++s) {
      const bool at_boundary = s == 0 ? idx[d] == 0 : idx[d] == st.n[d] - 1;
      const Side side = op.side_of(d, s);
      if (!at_boundary || side == Side::Periodic) {
        std::ptrdiff_t nb = m + (s == 0 ? -st.stride[d] : st.stride[d]);
        if (at_boundary) nb += (s == 0 ? 1 : -1) * std::ptrdiff_t(st.n[d]) * st.stride[d];
        diagonal += st.weight[d];
        f(nb, -st.weight[d]);
      } else if (side == Side::Dirichlet) {
        diagonal += 2 * st.weight[d];  // ghost = −x
      }
    }
  f(m, diagonal);
}

// Row m of (diagonal + extra_m) x − laplacian L_h x at the cell idx.
template <int dim, class Real>
Real apply_at(const GridOperator<dim, Real>& op, const Stencil<dim, Real>& st, Real extra, const Real* x, std::ptrdiff_t m,
              const int (&idx)[3]) {
  Real sum = 0;
  for_each_entry(op, st, extra, m, idx, [&](std::ptrdiff_t column, Real coefficient) { sum += coefficient * x[column]; });
  return sum;
}

// y = (diagonal + extra) x − laplacian L_h x on contiguous arrays, with the conditions of op
// (the same operator assemble() builds).
template <int dim, class Real>
void apply(const GridOperator<dim, Real>& op, const Real* extra, const Real* x, Real* y) {
  const Stencil<dim, Real> st(op);
  std::ptrdiff_t m = 0;
  for (int k = 0; k < st.n[2]; ++k)
    for (int j = 0; j < st.n[1]; ++j)
      for (int i = 0; i < st.n[0]; ++i, ++m) {
        const int idx[3] = {i, j, k};
        y[m] = apply_at(op, st, extra ? extra[m] : Real(0), x, m, idx);
      }
}

// The entries of row m of the operator alone (no extra diagonal), as for_each_entry().
template <int dim, class Real, class F>
void for_each_row_entry(const GridOperator<dim, Real>& op, const Stencil<dim, Real>& st, std::ptrdiff_t m, F&& f) {
  Box<dim> cells;
  cells.hi = st.n;
  const auto c = cells.cell(m);
  const int idx[3] = {c[0], c[1], c[2]};
  for_each_entry(op, st, Real(0), m, idx, f);
}

// Work vectors kept between solves, so that a time step allocates nothing.
template <class Real>
class Pcg {
 public:
  // Solves (op + diag(extra)) x = b, x holding the initial guess; precondition(r, z) applies the
  // constant-coefficient inverse. Returns the number of iterations.
  template <int dim, class Precondition>
  int solve(const GridOperator<dim, Real>& op, const Real* extra, const Real* b, Real* x, Precondition&& precondition,
            Real tolerance = Real(1e-10), int max_iterations = 200) {
    const std::ptrdiff_t n = op.size();
    r_.resize(n);
    z_.resize(n);
    p_.resize(n);
    q_.resize(n);
    Eigen::Map<Vector<Real>> xv(x, n);
    const Eigen::Map<const Vector<Real>> bv(b, n);
    apply(op, extra, x, q_.data());
    r_ = bv - q_;
    const Real norm_b = std::max(bv.norm(), std::numeric_limits<Real>::min());
    if (r_.norm() <= tolerance * norm_b) return 0;
    precondition(r_.data(), z_.data());
    p_ = z_;
    Real rz = r_.dot(z_);
    for (int it = 1; it <= max_iterations; ++it) {
      apply(op, extra, p_.data(), q_.data());
      const Real alpha = rz / p_.dot(q_);
      xv += alpha * p_;
      r_ -= alpha * q_;
      if (r_.norm() <= tolerance * norm_b) return it;
      precondition(r_.data(), z_.data());
      const Real rz_new = r_.dot(z_);
      p_ = z_ + (rz_new / rz) * p_;
      rz = rz_new;
    }
    fail("pcg: no convergence in {} iterations (relative residual {:.3e}, tolerance {:.1e})", max_iterations,
         double(r_.norm() / norm_b), double(tolerance));
  }

 private:
  Vector<Real> r_, z_, p_, q_;
};

}  // namespace dfsi::linalg
