#pragma once
// The ghost extrapolation's fit (least_squares.hpp) guarded against an ill-conditioned cloud: by
// the configured basis where it is well-conditioned, else by the linear one, else none. A cloud
// squeezed into a gap under two cells between bodies lies almost on a line, and the quadratic
// fit through it amplifies the fluid's values without bound: a ghost node's Σ |w_j| is about 4
// on a smooth surface and rose to 179 in a 1.5-cell gap, where the run then diverged. A basis
// is taken only where the cloud over-determines it: a fit with exactly as many points as it
// needs interpolates them, and in the one-cell wedge between a tipping block's face and the
// floor such rows read each other and grew by 1.5 a step (docs/sim.md). An infinite limit
// turns the guard off.
#include <cmath>
#include <vector>

#include "dfsi/core/error.hpp"
#include "dfsi/sim/least_squares.hpp"

namespace dfsi::sim {

template <int dim, class Real = double>
class ConditionedFit {
 public:
  using Point = Vec<dim, Real>;

  ConditionedFit(const ExtrapolationOptions& options, Real h)
      : configured_(options, h), linear_(linear(options), h), limit_(options.amplification_limit) {
    if (!(options.amplification_limit > 1))
      fail("sim: the ghost extrapolation's amplification limit must exceed 1, got {}", options.amplification_limit);
  }

  Real radius() const { return configured_.radius(); }

  // The fit of the cloud with the condition at b whose value at `probe` amplifies the cloud's
  // values at most by the limit (Σ |w_j|): the configured basis's, or the linear one's; nullptr
  // when neither is over-determined and within it. The evaluations of the returned fit read it.
  LeastSquares<dim, Real>* fit(const SurfacePoint<dim, Real>& b, Condition condition, const std::vector<Point>& cloud,
                               const Point& probe) {
    const bool guarded = std::isfinite(limit_);
    for (LeastSquares<dim, Real>* f : {&configured_, &linear_}) {
      if (guarded && int(cloud.size()) <= f->minimum_cloud()) continue;
      if (!f->fit(b, condition, cloud)) continue;
      f->value_weights(probe, weights_);
      Real amplification = 0;
      for (Real w : weights_) amplification += std::abs(w);
      if (amplification <= Real(limit_)) return f;
    }
    return nullptr;
  }

 private:
  static ExtrapolationOptions linear(ExtrapolationOptions options) {
    options.degree = 1;
    return options;
  }

  LeastSquares<dim, Real> configured_, linear_;
  double limit_;
  std::vector<Real> weights_;
};

}  // namespace dfsi::sim
