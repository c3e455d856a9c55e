#pragma once
// CHOLMOD backend (target dfsi::cholmod): a supernodal Cholesky factor, analysed once per
// pattern and refactored only when the values change; the SPM pressure matrix never changes
// while particles move, so it is factored once per run.
#include <Eigen/CholmodSupport>

#include <memory>

#include "dfsi/linalg/matrix_solver.hpp"

namespace dfsi::linalg {

template <class Real>
class CholmodFactor {
 public:
  CholmodFactor() : llt_(std::make_unique<Llt>()) {}
  void analyze(const SparseMatrix<Real>& a) { llt_->analyzePattern(a); }
  void factorize(const SparseMatrix<Real>& a) {
    llt_->factorize(a);
    if (llt_->info() != Eigen::Success)
      fail(
          "cholmod: the factorization failed: the matrix is not positive definite (a "
          "singular Poisson problem, or a negative coefficient)");
  }
  void solve(const Vector<Real>& b, Vector<Real>& x) { x = llt_->solve(b); }
  int iterations() const { return 1; }

 private:
  using Llt = Eigen::CholmodSupernodalLLT<SparseMatrix<Real>, Eigen::Lower>;
  std::unique_ptr<Llt> llt_;  // held by pointer so that the backend can move
};

struct Cholmod {
  template <int dim, class Real = double>
  using solver = MatrixSolver<dim, Real, CholmodFactor<Real>>;
  static constexpr const char* name = "cholmod";
};

}  // namespace dfsi::linalg
