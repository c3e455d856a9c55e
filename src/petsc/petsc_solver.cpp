// The compiled half of the PETSc backend: the only file that includes petsc.h.
#include "dfsi/linalg/petsc/petsc.hpp"

#include <petscksp.h>

#include <cstdlib>
#include <mutex>
#include <vector>

namespace dfsi::linalg {

namespace {

void check(PetscErrorCode code, const char* what) {
  if (code) fail("petsc: {} failed with error code {}", what, int(code));
}

// PETSc is initialised once for the process, on first use, and finalised at exit (unless the
// application initialised it itself).
void ensure_initialized() {
  static std::once_flag once;
  std::call_once(once, [] {
    PetscBool up = PETSC_FALSE;
    PetscInitialized(&up);
    if (up) return;
    check(PetscInitializeNoArguments(), "PetscInitialize");
    std::atexit([] { PetscFinalize(); });
  });
}

}  // namespace

struct PetscKspFactor::Impl {
  Mat matrix = nullptr;
  KSP ksp = nullptr;
  ::Vec b = nullptr, x = nullptr;  // PETSc's Vec, not dfsi::Vec
  std::vector<PetscInt> row_start, columns;
  PetscInt size = 0;

  ~Impl() {
    if (ksp) KSPDestroy(&ksp);
    if (matrix) MatDestroy(&matrix);
    if (b) VecDestroy(&b);
    if (x) VecDestroy(&x);
  }
};

PetscKspFactor::PetscKspFactor(double relative_tolerance) : tolerance_(relative_tolerance) {}
PetscKspFactor::PetscKspFactor(PetscKspFactor&&) noexcept = default;
PetscKspFactor& PetscKspFactor::operator=(PetscKspFactor&&) noexcept = default;
PetscKspFactor::~PetscKspFactor() = default;

void PetscKspFactor::analyze(const SparseMatrix<double>& a) {
  ensure_initialized();
  impl_ = std::make_unique<Impl>();
  impl_->size = PetscInt(a.rows());
  check(VecCreateSeq(PETSC_COMM_SELF, impl_->size, &impl_->b), "VecCreateSeq");
  check(VecDuplicate(impl_->b, &impl_->x), "VecDuplicate");
  check(KSPCreate(PETSC_COMM_SELF, &impl_->ksp), "KSPCreate");
  check(KSPSetType(impl_->ksp, poisson_ ? KSPCG : KSPBCGSL), "KSPSetType");
  PC pc;
  check(KSPGetPC(impl_->ksp, &pc), "KSPGetPC");
  // The Helmholtz operators of implicit viscosity are diagonally dominant: Jacobi suffices.
  check(PCSetType(pc, poisson_ ? PCGAMG : PCJACOBI), "PCSetType");
  check(KSPSetTolerances(impl_->ksp, tolerance_, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  check(KSPSetInitialGuessNonzero(impl_->ksp, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  check(KSPSetFromOptions(impl_->ksp), "KSPSetFromOptions");
}

void PetscKspFactor::factorize(const SparseMatrix<double>& a) {
  if (!impl_) analyze(a);
  // PETSc's AIJ is compressed rows: the transpose of Eigen's compressed columns.
  const Eigen::SparseMatrix<double, Eigen::RowMajor, int> rows = a;
  impl_->row_start.assign(rows.outerIndexPtr(), rows.outerIndexPtr() + rows.rows() + 1);
  impl_->columns.assign(rows.innerIndexPtr(), rows.innerIndexPtr() + rows.nonZeros());
  if (impl_->matrix) MatDestroy(&impl_->matrix);
  check(MatCreate(PETSC_COMM_SELF, &impl_->matrix), "MatCreate");
  check(MatSetSizes(impl_->matrix, impl_->size, impl_->size, impl_->size, impl_->size), "MatSetSizes");
  check(MatSetType(impl_->matrix, MATSEQAIJ), "MatSetType");
  check(MatSeqAIJSetPreallocationCSR(impl_->matrix, impl_->row_start.data(), impl_->columns.data(), rows.valuePtr()),
        "MatSeqAIJSetPreallocationCSR");
  check(KSPSetOperators(impl_->ksp, impl_->matrix, impl_->matrix), "KSPSetOperators");
  check(KSPSetUp(impl_->ksp), "KSPSetUp");
}

void PetscKspFactor::solve(const Vector<double>& b, Vector<double>& x) {
  PetscScalar* p;
  check(VecGetArray(impl_->b, &p), "VecGetArray");
  std::copy(b.data(), b.data() + b.size(), p);
  check(VecRestoreArray(impl_->b, &p), "VecRestoreArray");
  check(VecGetArray(impl_->x, &p), "VecGetArray");
  std::copy(x.data(), x.data() + x.size(), p);
  check(VecRestoreArray(impl_->x, &p), "VecRestoreArray");
  check(KSPSolve(impl_->ksp, impl_->b, impl_->x), "KSPSolve");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(impl_->ksp, &reason), "KSPGetConvergedReason");
  PetscInt its = 0;
  KSPGetIterationNumber(impl_->ksp, &its);
  iterations_ = int(its);
  if (reason < 0) fail("petsc: the Krylov solver diverged (reason {}) after {} iterations", int(reason), iterations_);
  const PetscScalar* q;
  check(VecGetArrayRead(impl_->x, &q), "VecGetArrayRead");
  std::copy(q, q + x.size(), x.data());
  check(VecRestoreArrayRead(impl_->x, &q), "VecRestoreArrayRead");
}

}  // namespace dfsi::linalg
