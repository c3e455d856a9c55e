#pragma once
// Eigen's Krylov solvers as a backend: conjugate gradients with an incomplete Cholesky
// preconditioner for the symmetric operators, BiCGSTAB with ILUT for general ones.
#include <Eigen/IterativeLinearSolvers>

#include <memory>

#include "dfsi/linalg/matrix_solver.hpp"

namespace dfsi::linalg {

template <class Real, class Krylov>
class EigenKrylovFactor {
 public:
  explicit EigenKrylovFactor(Real tolerance = Real(1e-10), int max_iterations = 5000) : solver_(std::make_unique<Krylov>()) {
    solver_->setTolerance(tolerance);
    solver_->setMaxIterations(max_iterations);
  }
  void set_tolerance(Real tolerance) { solver_->setTolerance(tolerance); }
  // The pattern is analysed with the values in factorize(): Eigen 3.4's analyzePattern() reads
  // the preconditioner's status before anything set it (UBSan reports it for ILUT).
  void analyze(const SparseMatrix<Real>&) {}
  void factorize(const SparseMatrix<Real>& a) {
    solver_->compute(a);
    if (solver_->info() != Eigen::Success)
      fail(
          "eigen iterative: the preconditioner could not be built (the matrix is not "
          "positive definite?)");
  }
  void solve(const Vector<Real>& b, Vector<Real>& x) {
    x = solver_->solveWithGuess(b, x);
    iterations_ = int(solver_->iterations());
    if (solver_->info() != Eigen::Success)
      fail("eigen iterative: no convergence in {} iterations (residual {:.3e}, tolerance {:.1e})", iterations_,
           double(solver_->error()), double(solver_->tolerance()));
  }
  int iterations() const { return iterations_; }

 private:
  std::unique_ptr<Krylov> solver_;  // Eigen's solvers cannot move; the backend must
  int iterations_ = 0;
};

template <class Real>
using ConjugateGradientFactor =
    EigenKrylovFactor<Real,
                      Eigen::ConjugateGradient<SparseMatrix<Real>, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<Real>>>;
template <class Real>
using BicgstabFactor = EigenKrylovFactor<Real, Eigen::BiCGSTAB<SparseMatrix<Real>, Eigen::IncompleteLUT<Real>>>;

struct EigenIterative {
  template <int dim, class Real = double>
  using solver = MatrixSolver<dim, Real, ConjugateGradientFactor<Real>>;
  static constexpr const char* name = "eigen-cg";
};

struct EigenBicgstab {
  template <int dim, class Real = double>
  using solver = MatrixSolver<dim, Real, BicgstabFactor<Real>>;
  static constexpr const char* name = "eigen-bicgstab";
};

}  // namespace dfsi::linalg
