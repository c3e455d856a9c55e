#pragma once
// Right-preconditioned BiCGSTAB (van der Vorst 1992) for the non-symmetric operators of the
// sharp-interface method: the grid's Helmholtz or Poisson operator with the rows of the nodes
// near a body replaced by their ghost extrapolation. The constant-coefficient solver of the
// grid (FFT by default) preconditions it, so only the replaced rows are left to iterate on.
#include <cmath>
#include <limits>

#include "dfsi/core/error.hpp"
#include "dfsi/linalg/matrix_solver.hpp"

namespace dfsi::linalg {

// Work vectors kept between solves, so that a time step allocates nothing.
template <class Real>
class Bicgstab {
 public:
  // Solves A x = b for n unknowns, x holding the initial guess; apply(in, out) is A,
  // precondition(in, out) an approximate inverse. Returns the number of iterations.
  template <class Apply, class Precondition>
  int solve(std::ptrdiff_t n, Apply&& apply, Precondition&& precondition, const Real* b, Real* x, Real tolerance = Real(1e-10),
            int max_iterations = 500) {
    for (auto* v : {&r_, &r0_, &p_, &v_, &s_, &t_, &ph_, &sh_}) v->resize(n);
    Eigen::Map<Vector<Real>> xv(x, n);
    const Eigen::Map<const Vector<Real>> bv(b, n);
    apply(x, t_.data());
    r_ = bv - t_;
    const Real norm_b = std::max(bv.norm(), std::numeric_limits<Real>::min());
    if (r_.norm() <= tolerance * norm_b) return 0;
    r0_ = r_;
    Real rho = 1, alpha = 1, omega = 1;
    v_.setZero();
    p_.setZero();
    for (int it = 1; it <= max_iterations; ++it) {
      const Real rho_new = r0_.dot(r_);
      if (rho_new == 0) break;
      p_ = r_ + (rho_new / rho) * (alpha / omega) * (p_ - omega * v_);
      rho = rho_new;
      precondition(p_.data(), ph_.data());
      apply(ph_.data(), v_.data());
      alpha = rho / r0_.dot(v_);
      s_ = r_ - alpha * v_;
      if (s_.norm() <= tolerance * norm_b) {
        xv += alpha * ph_;
        return it;
      }
      precondition(s_.data(), sh_.data());
      apply(sh_.data(), t_.data());
      omega = t_.dot(s_) / t_.squaredNorm();
      xv += alpha * ph_ + omega * sh_;
      r_ = s_ - omega * t_;
      if (r_.norm() <= tolerance * norm_b) return it;
      if (omega == 0) break;
    }
    fail("bicgstab: no convergence in {} iterations (relative residual {:.3e}, tolerance {:.1e})", max_iterations,
         double(r_.norm() / norm_b), double(tolerance));
  }

 private:
  Vector<Real> r_, r0_, p_, v_, s_, t_, ph_, sh_;
};

}  // namespace dfsi::linalg
