#pragma once
// FFT backend (DESIGN decision 4): diagonalises diagonal·I − laplacian·L_h exactly with FFTW
// real-to-real transforms, one kind per axis: R2HC for periodic, DCT-II for Neumann–Neumann,
// DST-II for Dirichlet–Dirichlet, DCT-IV/DST-IV for the mixed pairs. A new diagonal or
// laplacian coefficient (a new Δt) costs nothing: only the divisor changes.
#include <fftw3.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "dfsi/core/error.hpp"
#include "dfsi/io/files.hpp"
#include "dfsi/linalg/grid_operator.hpp"

namespace dfsi::linalg {

// FFTW's planner is not thread-safe (only fftw_execute is): every plan made or destroyed, and
// the wisdom read or written, holds this lock.
inline std::mutex& fftw_planner() {
  static std::mutex m;
  return m;
}

template <int dim, class Real = double>
class FftSolver {
  static_assert(std::is_same<Real, double>::value, "the FFT backend is built on double FFTW");

 public:
  FftSolver() = default;
  FftSolver(const FftSolver&) = delete;
  FftSolver& operator=(const FftSolver&) = delete;
  FftSolver(FftSolver&& o) noexcept { *this = std::move(o); }
  FftSolver& operator=(FftSolver&& o) noexcept {
    if (this != &o) {
      destroy();
      op_ = o.op_;
      eigen_ = std::move(o.eigen_);
      norm_ = o.norm_;
      std::swap(buffer_, o.buffer_);
      std::swap(forward_, o.forward_);
      std::swap(backward_, o.backward_);
    }
    return *this;
  }
  ~FftSolver() { destroy(); }

  void setup(const GridOperator<dim, Real>& op, unsigned flags = FFTW_MEASURE) {
    op.validate();
    destroy();
    op_ = op;
    const std::ptrdiff_t n = op.size();
    buffer_ = static_cast<Real*>(fftw_malloc(sizeof(Real) * n));
    // FFTW is row-major (last index fastest); our fields are x fastest: reverse the axes.
    int size[dim];
    fftw_r2r_kind forward[dim], backward[dim];
    norm_ = 1;
    for (int d = 0; d < dim; ++d) {
      const int axis = dim - 1 - d;
      size[d] = op.cells[axis];
      axis_kinds(axis, forward[d], backward[d]);
      eigen_[axis] = eigenvalues(axis);
      norm_ *= op.side_of(axis, 0) == Side::Periodic ? op.cells[axis] : 2 * op.cells[axis];
    }
    {
      const std::lock_guard<std::mutex> lock(fftw_planner());
      forward_ = fftw_plan_r2r(dim, size, buffer_, buffer_, forward, flags);
      backward_ = fftw_plan_r2r(dim, size, buffer_, buffer_, backward, flags);
    }
    if (!forward_ || !backward_) fail("fft: FFTW could not plan a transform of this size");
  }

  void set_coefficients(Real diagonal, Real laplacian) {
    op_.diagonal = diagonal;
    op_.laplacian = laplacian;
    op_.validate();
  }
  const GridOperator<dim, Real>& op() const { return op_; }

  // Solves A x = rhs; both are contiguous arrays over the cells, x fastest. rhs may alias x.
  void solve(const Real* rhs, Real* x) {
    const std::ptrdiff_t n = op_.size();
    std::copy(rhs, rhs + n, buffer_);
    fftw_execute(forward_);
    divide_by_eigenvalues();
    fftw_execute(backward_);
    std::copy(buffer_, buffer_ + n, x);
  }
  int iterations() const { return 1; }

 private:
  void axis_kinds(int axis, fftw_r2r_kind& forward, fftw_r2r_kind& backward) const {
    const Side lo = op_.side_of(axis, 0), hi = op_.side_of(axis, 1);
    if (lo == Side::Periodic) {
      forward = FFTW_R2HC;
      backward = FFTW_HC2R;
    } else if (lo == Side::Neumann && hi == Side::Neumann) {
      forward = FFTW_REDFT10;
      backward = FFTW_REDFT01;
    } else if (lo == Side::Dirichlet && hi == Side::Dirichlet) {
      forward = FFTW_RODFT10;
      backward = FFTW_RODFT01;
    } else if (lo == Side::Neumann) {
      forward = backward = FFTW_REDFT11;
    } else {
      forward = backward = FFTW_RODFT11;
    }
  }

  // Eigenvalues of −L_h along one axis, in the order of the transform's output.
  std::vector<Real> eigenvalues(int axis) const {
    const int n = op_.cells[axis];
    const Real h = op_.spacing[axis], pi = Real(M_PI);
    const Side lo = op_.side_of(axis, 0), hi = op_.side_of(axis, 1);
    std::vector<Real> mu(n);
    for (int m = 0; m < n; ++m) {
      Real theta;  // half the discrete wave number
      if (lo == Side::Periodic) theta = pi * (m <= n / 2 ? m : n - m) / n;
      else if (lo == Side::Neumann && hi == Side::Neumann) theta = pi * m / (2 * n);
      else if (lo == Side::Dirichlet && hi == Side::Dirichlet) theta = pi * (m + 1) / (2 * n);
      else theta = pi * (2 * m + 1) / (4 * n);
      const Real s = std::sin(theta);
      mu[m] = 4 * s * s / (h * h);
    }
    return mu;
  }

  void divide_by_eigenvalues() {
    const Real a = op_.diagonal, b = op_.laplacian, scale = Real(1) / norm_;
    const bool singular = op_.singular();
    const int nx = op_.cells[0], ny = op_.cells[1], nz = dim == 3 ? op_.cells[dim - 1] : 1;
    const Real* mx = eigen_[0].data();
    Real* v = buffer_;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const Real myz = eigen_[1][j] + (dim == 3 ? eigen_[dim - 1][k] : Real(0));
        for (int i = 0; i < nx; ++i) *v++ *= scale / (a + b * (mx[i] + myz));
      }
    if (singular) buffer_[0] = 0;  // the constant mode: zero-mean solution
  }

  void destroy() {
    const std::lock_guard<std::mutex> lock(fftw_planner());
    if (forward_) fftw_destroy_plan(forward_);
    if (backward_) fftw_destroy_plan(backward_);
    if (buffer_) fftw_free(buffer_);
    forward_ = backward_ = nullptr;
    buffer_ = nullptr;
  }

  GridOperator<dim, Real> op_;
  std::array<std::vector<Real>, dim> eigen_;
  Real norm_ = 1;
  Real* buffer_ = nullptr;
  fftw_plan forward_ = nullptr, backward_ = nullptr;
};

// FFTW's wisdom, the plans this process has measured, to a file (atomically; its folder made)
// and back. The
// backend plans with FFTW_MEASURE, which times candidate plans, so two processes may choose
// different ones and their results differ at round-off; a run restarted from a checkpoint that
// first imports the wisdom of the run before plans the same transforms and repeats its steps to
// the last bit.
inline void export_fft_wisdom(const std::filesystem::path& path) {
  std::unique_lock<std::mutex> lock(fftw_planner());
  char* text = fftw_export_wisdom_to_string();
  lock.unlock();
  if (!text) fail("fft: FFTW could not export its wisdom");
  const std::string wisdom(text);
  fftw_free(text);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  io::write_atomically(path, [&](std::ostream& out) { out << wisdom; });
}
inline void import_fft_wisdom(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) fail("fft: cannot read FFTW wisdom from {}", path.string());
  std::ostringstream text;
  text << in.rdbuf();
  const std::lock_guard<std::mutex> lock(fftw_planner());
  if (!fftw_import_wisdom_from_string(text.str().c_str())) fail("fft: {} is not FFTW wisdom", path.string());
}

// The wisdom a program shares between its runs on this machine, so that two runs of one case
// take the same plans and write the same bytes: $DFSI_FFT_WISDOM (empty or "none": no
// sharing), else $XDG_CACHE_HOME/dfsi/fftw_wisdom, else ~/.cache/dfsi/fftw_wisdom. FFTW_MEASURE's
// plans solve 8–35% faster than FFTW_ESTIMATE's, which would be deterministic without it
// (build/benchmarks/fft_planning, docs/performance.md).
inline std::filesystem::path shared_fft_wisdom() {
  if (const char* own = std::getenv("DFSI_FFT_WISDOM"))
    return std::string(own).empty() || std::string(own) == "none" ? std::filesystem::path() : std::filesystem::path(own);
  const char* cache = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (cache && *cache) return std::filesystem::path(cache) / "dfsi" / "fftw_wisdom";
  if (home && *home) return std::filesystem::path(home) / ".cache" / "dfsi" / "fftw_wisdom";
  return {};
}

struct Fft {
  template <int dim, class Real = double>
  using solver = FftSolver<dim, Real>;
  static constexpr const char* name = "fft";
};

}  // namespace dfsi::linalg
