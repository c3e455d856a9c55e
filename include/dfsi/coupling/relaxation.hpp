#pragma once
// Fluid–structure coupling of a time step: explicit (one pass), or sub-iterations with
// constant or Aitken relaxation of the structure's velocities (4-25)/(4-26), converged when
// the changes of fluid velocity, pressure, particle velocity and angular velocity between
// sub-iterations are all below ε Δt² (4-27).
#include <cmath>

#include <Eigen/Core>

#include "dfsi/core/error.hpp"

namespace dfsi::coupling {

enum class Method { Explicit, Constant, Aitken };

struct Options {
  Method method = Method::Aitken;
  double relaxation = 0.5;  // the constant factor, and Aitken's first one
  double epsilon = 0.01;    // (4-27): converged when every change < ε Δt̂² (in units of U, ρU²)
  int max_subiterations = 100;
  // (4-27) is written for nondimensional variables: Δt̂ = Δt U / L, velocity changes in units
  // of U, pressure changes in units of ρ U². Give the scales of a dimensional problem here.
  double velocity_scale = 1, length_scale = 1, density_scale = 1;
  // false: converge on the particles' velocities alone (the fluid iterate is then whatever
  // those sub-iterations produced). With two projections the fluid converges like an
  // alternating projection, slowly (measured: a factor 0.93 per sub-iteration on the settling
  // disk), while the particles converge in a few.
  bool converge_fluid = true;

  double nondimensional_step(double dt) const { return dt * velocity_scale / length_scale; }
  double velocity_tolerance(double dt) const {
    const double s = nondimensional_step(dt);
    return epsilon * s * s * velocity_scale;
  }
  double pressure_tolerance(double dt) const {
    return velocity_tolerance(dt) * density_scale * velocity_scale;
  }
};

// The relaxed iterate x_{k+1} = x_k + ω_k (x̃_{k+1} − x_k); with λ = 1 − ω this is (4-25), and
// the Aitken update ω_k = −ω_{k−1} r_k·(r_{k+1} − r_k) / |r_{k+1} − r_k|² is (4-26).
class Relaxation {
 public:
  explicit Relaxation(const Options& o) : options_(o) {}

  void reset() {
    first_ = true;
    omega_ = options_.relaxation;
  }

  Eigen::VectorXd relax(const Eigen::VectorXd& previous, const Eigen::VectorXd& unrelaxed) {
    const Eigen::VectorXd r = unrelaxed - previous;
    if (options_.method == Method::Explicit) return unrelaxed;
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
  Options options_;
  bool first_ = true;
  double omega_ = 0.5;
  Eigen::VectorXd residual_;
};

}  // namespace dfsi::coupling
