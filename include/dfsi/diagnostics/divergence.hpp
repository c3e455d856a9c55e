#pragma once
// Signs, step by step, that a run diverges, so that it stops while its last good state is still
// at hand: a flow that is no longer finite, a CFL number above the limit, a step too short to
// advance the time, or the fastest speed doubling on each of three steps while the CFL number is
// not small (a start from rest grows as fast, at a negligible CFL number).
#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace dfsi::diagnostics {

class DivergenceWatch {
 public:
  DivergenceWatch(double cfl_limit, double cfl_target, double end_time)
      : limit_(cfl_limit), target_(cfl_target), end_(end_time) {}

  // After an accepted step of size dt that ended at t with `speed` = max Σ|u_d|/h_d: why the run
  // diverges, or an empty string. growth_began() is true after the step where a streak of
  // doublings began: its state is the last one before the blow-up.
  std::string after_step(double speed, double dt, double t) {
    growth_began_ = false;
    const double cfl = speed * dt;
    if (!std::isfinite(speed)) return "the flow is no longer finite";
    if (!(cfl <= limit_)) return fmt::format("CFL {:.3g} above the limit {:g}", cfl, limit_);
    if (!(dt > 1e-10 * std::max(std::abs(end_), std::abs(t))))
      return fmt::format("the step {:.3g} no longer advances t = {:.6g}", dt, t);
    const bool doubled = previous_ > 0 && speed > 2 * previous_ && cfl > 0.25 * target_;
    previous_ = speed;
    streak_ = doubled ? streak_ + 1 : 0;
    growth_began_ = streak_ == 1;
    if (streak_ >= streak_limit)
      return fmt::format("the fastest speed doubled on each of the last {} steps (CFL {:.3g})", streak_, cfl);
    return {};
  }
  bool growth_began() const { return growth_began_; }
  bool growing() const { return streak_ > 0; }

  static constexpr int streak_limit = 3;

 private:
  double limit_, target_, end_;
  double previous_ = 0;
  int streak_ = 0;
  bool growth_began_ = false;
};

}  // namespace dfsi::diagnostics
