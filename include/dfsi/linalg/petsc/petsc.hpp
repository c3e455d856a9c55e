#pragma once
// PETSc KSP backend (target dfsi::petsc, option DFSI_WITH_PETSC): CG with algebraic multigrid
// (GAMG) for the Poisson operator and BCGSL for the Helmholtz operators, as in the thesis,
// with Jacobi preconditioning (they are diagonally dominant); options can be overridden at run time through PETSC_OPTIONS
// (-ksp_type, -pc_type, …). PETSc sits behind a pimpl: this header includes neither petsc.h nor mpi.h.
#include <memory>

#include "dfsi/linalg/matrix_solver.hpp"

namespace dfsi::linalg {

class PetscKspFactor {
 public:
  explicit PetscKspFactor(double relative_tolerance = 1e-11);
  PetscKspFactor(PetscKspFactor&&) noexcept;
  PetscKspFactor& operator=(PetscKspFactor&&) noexcept;
  ~PetscKspFactor();

  // Called by MatrixSolver with the operator before analyze(): picks the Krylov method.
  template <int dim, class Real>
  void prepare(const GridOperator<dim, Real>& op) {
    poisson_ = op.diagonal == 0;
  }
  void analyze(const SparseMatrix<double>& a);
  void factorize(const SparseMatrix<double>& a);
  void solve(const Vector<double>& b, Vector<double>& x);
  int iterations() const { return iterations_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double tolerance_;
  bool poisson_ = true;
  int iterations_ = 0;
};

struct Petsc {
  template <int dim, class Real = double>
  using solver = MatrixSolver<dim, Real, PetscKspFactor>;
  static constexpr const char* name = "petsc";
};

}  // namespace dfsi::linalg
