#pragma once
// Fluid–structure coupling of a time step: explicit (one pass), or sub-iterations with
// constant or Aitken relaxation of the structure's velocities (4-25)/(4-26), converged when
// the changes of fluid velocity, pressure, particle velocity and angular velocity between
// sub-iterations are all below ε Δt² (4-27).
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <Eigen/QR>

#include "dfsi/core/error.hpp"

namespace dfsi::coupling {

// QuasiNewton: interface quasi-Newton with an inverse Jacobian from least squares (IQN-ILS,
// Degroote et al. 2009) on the particles' velocities, from the secants of the step's
// sub-iterations; one relaxed first pass as with Aitken.
enum class Method { Explicit, Constant, Aitken, QuasiNewton };

// The names scenes and command lines use: explicit, constant, aitken, quasi-newton.
inline const char* name(Method m) {
  switch (m) {
    case Method::Explicit: return "explicit";
    case Method::Constant: return "constant";
    case Method::Aitken: return "aitken";
    case Method::QuasiNewton: return "quasi-newton";
  }
  return "?";
}
inline Method parse_method(const std::string& text) {
  for (Method m : {Method::Explicit, Method::Constant, Method::Aitken, Method::QuasiNewton})
    if (text == name(m)) return m;
  fail("coupling: the method is explicit, constant, aitken or quasi-newton, not '{}'", text);
}

struct Options {
  Method method = Method::Aitken;
  double relaxation = 0.5;  // the constant factor, and Aitken's first one
  double epsilon = 0.01;    // (4-27): converged when every change < ε Δt̂² (in units of U, ρU²)
  int max_subiterations = 100;
  // (4-27) is written for nondimensional variables: Δt̂ = Δt U / L, velocity changes in units
  // of U, pressure changes in units of ρ U². Give the scales of a dimensional problem here.
  double velocity_scale = 1, length_scale = 1, density_scale = 1;
  // true: (4-27) for the fluid's velocity and pressure too. The default converges on the
  // particles' velocities alone: each pass starts from pⁿ (coupling::CoupledStep), so the fluid
  // iterate is a function of them and settles with them.
  bool converge_fluid = false;

  double nondimensional_step(double dt) const { return dt * velocity_scale / length_scale; }
  // (4-27), floored at 1e-10 U: on a far shorter step than the run's others the tolerance would
  // fall to the round-off of the body solve and could not be met.
  double velocity_tolerance(double dt) const {
    const double s = nondimensional_step(dt);
    return std::max(epsilon * s * s, 1e-10) * velocity_scale;
  }
  double pressure_tolerance(double dt) const { return velocity_tolerance(dt) * density_scale * velocity_scale; }
};

// The relaxed iterate x_{k+1} = x_k + ω_k (x̃_{k+1} − x_k); with λ = 1 − ω this is (4-25), and
// the Aitken update ω_k = −ω_{k−1} r_k·(r_{k+1} − r_k) / |r_{k+1} − r_k|² is (4-26).
class Relaxation {
 public:
  explicit Relaxation(const Options& o) : options_(o) {}

  void reset() {
    first_ = true;
    omega_ = options_.relaxation;
    columns_ = 0;
  }
  // A new step with (possibly) new options; the storage of the last step is kept.
  void reset(const Options& o) {
    options_ = o;
    reset();
  }

  Eigen::VectorXd relax(const Eigen::VectorXd& previous, const Eigen::VectorXd& unrelaxed) {
    const Eigen::VectorXd r = unrelaxed - previous;
    if (options_.method == Method::Explicit) return unrelaxed;
    if (options_.method == Method::QuasiNewton) return quasi_newton(r, unrelaxed);
    if (options_.method == Method::Aitken && !first_) {
      const Eigen::VectorXd dr = r - residual_;
      const double dr2 = dr.squaredNorm();
      if (dr2 > 0) omega_ = -omega_ * residual_.dot(dr) / dr2;
      omega_ = std::max(-2.0, std::min(2.0, omega_));  // keep a wild first estimate bounded
    }
    first_ = false;
    residual_ = r;
    return previous + omega_ * r;
  }
  double factor() const { return omega_; }

 private:
  // x_{k+1} = x̃_k + W c with V c ≈ −r_k in least squares, V and W the differences of the
  // residuals and of the unrelaxed iterates; at most as many secants as unknowns, the newest.
  Eigen::VectorXd quasi_newton(const Eigen::VectorXd& r, const Eigen::VectorXd& unrelaxed) {
    if (first_) {
      first_ = false;
      residual_ = r;
      unrelaxed_ = unrelaxed;
      return unrelaxed - (1 - omega_) * r;  // = previous + ω r
    }
    const Eigen::Index n = r.size();
    if (V_.rows() != n) {
      V_.resize(n, n);
      W_.resize(n, n);
    }
    columns_ = std::min<Eigen::Index>(columns_ + 1, n);
    for (Eigen::Index j = columns_ - 1; j > 0; --j) {  // the newest secant first, the oldest dropped
      V_.col(j) = V_.col(j - 1);
      W_.col(j) = W_.col(j - 1);
    }
    V_.col(0) = r - residual_;
    W_.col(0) = unrelaxed - unrelaxed_;
    residual_ = r;
    unrelaxed_ = unrelaxed;
    const Eigen::VectorXd c = V_.leftCols(columns_).colPivHouseholderQr().solve(-r);
    return unrelaxed + W_.leftCols(columns_) * c;
  }

  Options options_;
  bool first_ = true;
  double omega_ = 0.5;
  Eigen::VectorXd residual_, unrelaxed_;
  Eigen::MatrixXd V_, W_;
  Eigen::Index columns_ = 0;
};

}  // namespace dfsi::coupling
