#pragma once
// Exact solves of an operator that differs from an easily inverted one B in a few rows, by the
// capacitance matrix (Sherman–Morrison–Woodbury; Buzbee, Dorr, George & Golub 1971):
//   A = B + Σ_j e_{r_j} v_jᵀ (+ c 1 1ᵀ),
//   A⁻¹ b = x₀ − B⁻¹ U C⁻¹ Vᵀ x₀,   x₀ = B⁻¹ b,   C = I + Vᵀ B⁻¹ U,
// U the unit vectors of the replaced rows (and the constant vector), V their differences from B.
// Setting up costs one solve with B per replaced row; each solve then costs two, where an
// iterative solver preconditioned with B needs two a iteration. The sharp-interface method
// uses it while its rows are held (fixed bodies): B is the grid's FFT solver, the rows are the
// ghost, hybrid and fresh nodes' (sim/ghost_fluid.hpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "dfsi/core/error.hpp"

namespace dfsi::linalg {

template <class Real>
class Capacitance {
 public:
  using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

  // rows: the r_j; v_dot(j, w) returns v_jᵀ w; constant: the coefficient c of the term c 1 1ᵀ
  // (0 for none); solve_b(in, out) applies B⁻¹ to n values.
  template <class VDot, class SolveB>
  void build(std::ptrdiff_t n, const std::vector<std::ptrdiff_t>& rows, VDot&& v_dot, Real constant, SolveB&& solve_b) {
    n_ = n;
    rows_ = rows;
    constant_ = constant;
    const int k = int(rows.size()), m = k + (constant != 0 ? 1 : 0);
    Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> C = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>::Identity(m, m);
    unit_.assign(std::size_t(n), Real(0));
    column_.assign(std::size_t(n), Real(0));
    for (int i = 0; i < m; ++i) {
      if (i < k) {
        unit_[std::size_t(rows[std::size_t(i)])] = 1;
      } else {
        std::fill(unit_.begin(), unit_.end(), Real(1));
      }
      solve_b(unit_.data(), column_.data());  // B⁻¹ u_i
      if (i < k) unit_[std::size_t(rows[std::size_t(i)])] = 0;
      for (int j = 0; j < k; ++j) C(j, i) += v_dot(j, column_.data());
      if (m > k) C(k, i) += constant * sum(column_.data());
    }
    lu_.compute(C);
    for (int i = 0; i < m; ++i)
      if (!(std::abs(lu_.matrixLU()(i, i)) > 0)) fail("capacitance: the matrix of {} replaced rows is singular", k);
    t_.resize(m);
    y_.resize(m);
  }

  // x = A⁻¹ b (x and b may not alias), with the v_dot and solve_b of build().
  template <class VDot, class SolveB>
  void solve(const Real* b, Real* x, VDot&& v_dot, SolveB&& solve_b) {
    const int k = int(rows_.size()), m = int(t_.size());
    solve_b(b, x);
    for (int j = 0; j < k; ++j) t_[j] = v_dot(j, x);
    if (m > k) t_[k] = constant_ * sum(x);
    y_ = lu_.solve(t_);  // into the sized y_: no allocation
    std::fill(unit_.begin(), unit_.end(), m > k ? y_[k] : Real(0));
    for (int j = 0; j < k; ++j) unit_[std::size_t(rows_[std::size_t(j)])] += y_[j];
    solve_b(unit_.data(), column_.data());
    for (std::ptrdiff_t q = 0; q < n_; ++q) x[q] -= column_[std::size_t(q)];
  }

 private:
  Real sum(const Real* v) const {
    Real s = 0;
    for (std::ptrdiff_t q = 0; q < n_; ++q) s += v[q];
    return s;
  }

  std::ptrdiff_t n_ = 0;
  std::vector<std::ptrdiff_t> rows_;
  Real constant_ = 0;
  Eigen::PartialPivLU<Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>> lu_;
  std::vector<Real> unit_, column_;  // work vectors: a solve allocates nothing
  Vector t_, y_;
};

}  // namespace dfsi::linalg
