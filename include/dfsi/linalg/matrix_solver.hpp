#pragma once
// Sparse-matrix backends behind one grid interface: the operator is assembled once, its
// pattern analysed once, and the numeric factor (or preconditioner) recomputed only when the
// coefficients change. A Factor provides analyze(A), factorize(A), solve(b, x), iterations().
#include <Eigen/SparseCore>

#include <type_traits>
#include <utility>
#include <vector>

#include "dfsi/linalg/grid_operator.hpp"

namespace dfsi::linalg {

template <class Real>
using SparseMatrix = Eigen::SparseMatrix<Real, Eigen::ColMajor, int>;
template <class Real>
using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

// The matrix of diagonal·I − laplacian·L_h. For a singular operator the first unknown is
// pinned (its row and column replaced by the diagonal), which keeps the matrix symmetric
// positive definite; solve() then removes the mean. pin_null_space = false gives the operator
// itself.
template <int dim, class Real>
SparseMatrix<Real> assemble(const GridOperator<dim, Real>& op, bool pin_null_space = true) {
  const std::ptrdiff_t n = op.size();
  const bool pin = pin_null_space && op.singular();
  std::array<std::ptrdiff_t, 3> stride{1, op.cells[0], dim == 3 ? std::ptrdiff_t(op.cells[0]) * op.cells[1] : 0};
  std::vector<Eigen::Triplet<Real, int>> entries;
  entries.reserve(n * (2 * dim + 1));
  int idx[3] = {0, 0, 0};
  for (std::ptrdiff_t row = 0; row < n; ++row) {
    idx[0] = int(row % op.cells[0]);
    idx[1] = int((row / op.cells[0]) % op.cells[1]);
    if (dim == 3) idx[2] = int(row / (std::ptrdiff_t(op.cells[0]) * op.cells[1]));
    Real diag = op.diagonal;
    for (int d = 0; d < dim; ++d) {
      const Real w = op.laplacian / (op.spacing[d] * op.spacing[d]);
      for (int s = 0; s < 2; ++s) {
        const bool at_boundary = s == 0 ? idx[d] == 0 : idx[d] == op.cells[d] - 1;
        if (!at_boundary || op.side_of(d, s) == Side::Periodic) {
          std::ptrdiff_t col = row + (s == 0 ? -stride[d] : stride[d]);
          if (at_boundary) col += (s == 0 ? 1 : -1) * std::ptrdiff_t(op.cells[d]) * stride[d];
          diag += w;
          if (!(pin && (row == 0 || col == 0))) entries.emplace_back(int(row), int(col), -w);
        } else if (op.side_of(d, s) == Side::Dirichlet) {
          diag += 2 * w;  // ghost = −u0
        }
      }
    }
    entries.emplace_back(int(row), int(row), diag);
  }
  SparseMatrix<Real> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

namespace detail {
// A Factor may want to see the operator before analysis (PETSc picks its Krylov method).
template <class Factor, class Op, class = void>
struct has_prepare : std::false_type {};
template <class Factor, class Op>
struct has_prepare<Factor, Op, std::void_t<decltype(std::declval<Factor&>().prepare(std::declval<const Op&>()))>>
    : std::true_type {};
}  // namespace detail

template <int dim, class Real, class Factor>
class MatrixSolver {
 public:
  void setup(const GridOperator<dim, Real>& op) {
    op.validate();
    op_ = op;
    if constexpr (detail::has_prepare<Factor, GridOperator<dim, Real>>::value) factor_.prepare(op_);
    matrix_ = assemble(op_);
    factor_.analyze(matrix_);
    factor_.factorize(matrix_);
    rhs_.resize(op.size());
    x_.setZero(op.size());
  }

  // Refactors only when a coefficient really changed.
  void set_coefficients(Real diagonal, Real laplacian) {
    if (diagonal == op_.diagonal && laplacian == op_.laplacian) return;
    op_.diagonal = diagonal;
    op_.laplacian = laplacian;
    op_.validate();
    matrix_ = assemble(op_);
    factor_.factorize(matrix_);
  }
  const GridOperator<dim, Real>& op() const { return op_; }
  const SparseMatrix<Real>& matrix() const { return matrix_; }

  // x holds the initial guess of an iterative factor on entry.
  void solve(const Real* rhs, Real* x) {
    const std::ptrdiff_t n = op_.size();
    rhs_ = Eigen::Map<const Vector<Real>>(rhs, n);
    x_ = Eigen::Map<Vector<Real>>(x, n);
    const bool singular = op_.singular();
    if (singular) {
      rhs_.array() -= rhs_.mean();
      rhs_[0] = 0;
    }
    factor_.solve(rhs_, x_);
    if (singular) x_.array() -= x_.mean();
    Eigen::Map<Vector<Real>>(x, n) = x_;
  }
  int iterations() const { return factor_.iterations(); }
  Factor& factor() { return factor_; }

 private:
  GridOperator<dim, Real> op_;
  SparseMatrix<Real> matrix_;
  Factor factor_;
  Vector<Real> rhs_, x_;
};

}  // namespace dfsi::linalg
