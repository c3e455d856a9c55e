#pragma once
// Time integration of one rigid body: variable-step BDF of order 1 to 3 ((4-4)–(4-11)) for
// velocity, position, body-frame angular velocity (Euler's equations (4-12)–(4-14)) and
// orientation ((4-24), renormalised after each update), or symplectic Euler (section 3.1.2).
// solve() computes the state at t + Δt for given loads without committing it, so that a
// strongly coupled step can call it once per sub-iteration; accept() commits.
#include <array>
#include <deque>

#include "dfsi/bdf/bdf.hpp"
#include "dfsi/rigid/body.hpp"

namespace dfsi::rigid {

enum class Scheme { Bdf1 = 1, Bdf2 = 2, Bdf3 = 3, SymplecticEuler = 0 };

template <int dim, class Real = double>
class Integrator {
 public:
  using StateType = State<dim, Real>;
  using Angular = geometry::AngularVector<dim, Real>;

  Integrator(Scheme scheme, const MassProperties<dim, Real>& mass, const StateType& initial)
      : scheme_(scheme), mass_(mass), trial_(initial) {
    if (!(mass.mass > 0) || !(mass.inertia.minCoeff() > 0))
      fail("rigid: mass ({}) and principal moments of inertia must be positive", mass.mass);
    history_.push_front(initial);
  }

  // Seeds past levels (newest first, each with the step that led to the level before it), for
  // a full-order start or a restart.
  void set_history(const std::vector<StateType>& newest_first, const std::vector<Real>& steps) {
    history_.assign(newest_first.begin(), newest_first.end());
    steps_.assign(steps.begin(), steps.end());
    trial_ = history_.front();
  }

  // The state at t + dt for the world-frame force and torque at t + dt.
  const StateType& solve(Real dt, const Vec<dim, Real>& force, const Angular& torque_world) {
    if (!(dt > 0)) fail("rigid: the time step must be positive, got {}", dt);
    const StateType& now = history_.front();
    if (scheme_ == Scheme::SymplecticEuler) {
      // velocity by explicit Euler, position by the trapezoidal rule
      trial_.velocity = now.velocity + dt * force / mass_.mass;
      trial_.position = now.position + Real(0.5) * dt * (now.velocity + trial_.velocity);
      const Angular torque = now.orientation.to_body(torque_world);
      trial_.angular_velocity = now.angular_velocity + dt * angular_acceleration(mass_, torque, now.angular_velocity);
      const auto q = now.orientation.coefficients();
      const auto w_mid = Real(0.5) * (now.angular_velocity + trial_.angular_velocity);
      trial_.orientation = Orientation<dim, Real>::from_coefficients(q + dt * Orientation<dim, Real>::rate(q, w_mid));
      return trial_;
    }
    const int order = std::min<int>(int(scheme_), int(history_.size()));
    std::array<Real, bdf::max_order> steps{dt};
    for (int j = 1; j < order; ++j) steps[j] = steps_[j - 1];
    const auto c = bdf::derivative(order, steps.data());
    // y^{n+1} = (g − Σ_{j≥1} c_j y^{n+1−j}) / c0 for dy/dt = g
    auto history_sum = [&](auto get) {
      auto s = (c[1] * get(history_[0])).eval();
      for (int j = 2; j <= order; ++j) s += c[j] * get(history_[j - 1]);
      return s;
    };
    const auto v_hist = history_sum([](const StateType& s) { return s.velocity; });
    const auto x_hist = history_sum([](const StateType& s) { return s.position; });
    const auto w_hist = history_sum([](const StateType& s) { return s.angular_velocity; });
    const auto q_hist = history_sum([](const StateType& s) { return s.orientation.coefficients(); });

    trial_.velocity = (force / mass_.mass - v_hist) / c[0];
    trial_.position = (trial_.velocity - x_hist) / c[0];
    // Gyroscopic term and the orientation depend on the unknowns: fixed-point iteration,
    // a contraction for |ω| Δt well below c0 Δt ~ 1.
    auto q = trial_.orientation.coefficients();
    for (int it = 0; it < 50; ++it) {
      const Angular torque = Orientation<dim, Real>::from_coefficients(q).to_body(torque_world);
      const Angular w = (angular_acceleration(mass_, torque, trial_.angular_velocity) - w_hist) / c[0];
      const auto q_new = ((Orientation<dim, Real>::rate(q, w) - q_hist) / c[0]).eval();
      const Real change = (w - trial_.angular_velocity).norm() + (q_new - q).norm();
      trial_.angular_velocity = w;
      q = q_new;
      if (change < Real(1e-15) * (1 + w.norm())) break;
    }
    trial_.orientation = Orientation<dim, Real>::from_coefficients(q);
    return trial_;
  }

  // The last solved state becomes the newest level.
  void accept(Real dt) {
    history_.push_front(trial_);
    steps_.push_front(dt);
    if (history_.size() > std::size_t(bdf::max_order)) history_.pop_back();
    if (steps_.size() > std::size_t(bdf::max_order)) steps_.pop_back();
  }

  const StateType& current() const { return history_.front(); }
  const StateType& trial() const { return trial_; }
  const MassProperties<dim, Real>& mass() const { return mass_; }
  Scheme scheme() const { return scheme_; }

 private:
  Scheme scheme_;
  MassProperties<dim, Real> mass_;
  std::deque<StateType> history_;  // newest first
  std::deque<Real> steps_;         // steps_[j]: from history_[j+1] to history_[j]
  StateType trial_;
};

}  // namespace dfsi::rigid
