#pragma once
// Time integration of one rigid body: variable-step BDF of order 1 to 3 ((4-4)–(4-11)) for
// velocity, position, body-frame angular velocity (Euler's equations (4-12)–(4-14)) and
// orientation ((4-24), renormalised after each update), or symplectic Euler (section 3.1.2).
// solve() computes the state at t + Δt for given loads without committing it, so that a
// strongly coupled step can call it once per sub-iteration; accept() commits.
#include <array>
#include <deque>
#include <string>
#include <vector>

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

  // Forgets the past levels: the next steps start again at first order from the current state
  // (after an impulse, whose jump the history would carry on).
  void restart() {
    history_.resize(1);
    steps_.clear();
  }

  // The state at t + dt for the world-frame force and torque at t + dt, computed for the
  // current trial velocities; the damping, if given, is their dependence on those velocities.
  const StateType& solve(Real dt, const Vec<dim, Real>& force, const Angular& torque_world,
                         const Damping<dim, Real>& damping = {}) {
    if (!(dt > 0)) fail("rigid: the time step must be positive, got {}", dt);
    const StateType& now = history_.front();
    const Real m = mass_.mass;
    const Vec<dim, Real> v_k = trial_.velocity;
    const Angular w_k = trial_.angular_velocity;
    const auto inertia = mass_.inertia.asDiagonal().toDenseMatrix();
    if (scheme_ == Scheme::SymplecticEuler) {  // M (V − Vⁿ)/Δt = F_k − D (V − V_k)
      const auto K = in_body_frame(now.orientation, damping.rotation);
      const Angular torque = now.orientation.to_body(torque_world) + K * w_k;
      const Angular w = (inertia + dt * K).inverse() *
                        Angular(mass_.inertia.cwiseProduct(now.angular_velocity +
                                                           dt * angular_acceleration(mass_, torque, now.angular_velocity)));
      return move(dt, (m * now.velocity + dt * (force + damping.translation * v_k)) / (m + dt * damping.translation), w);
    }
    const auto c = coefficients(dt);
    const auto v_hist = history_sum(c, [](const StateType& s) { return s.velocity; });
    const auto w_hist = history_sum(c, [](const StateType& s) { return s.angular_velocity; });
    const Vec<dim, Real> v = (force + damping.translation * v_k - m * v_hist) / (m * c[0] + damping.translation);
    // The gyroscopic term and the body-frame torque depend on the unknowns: fixed-point
    // iteration, a contraction for |ω| Δt well below c0 Δt ~ 1.
    Angular w = w_k;
    for (int it = 0; it < 50; ++it) {
      const auto K = in_body_frame(trial_.orientation, damping.rotation);
      const Angular torque = trial_.orientation.to_body(torque_world) + K * w_k;
      // (c0 I + K) ω = T + K ω_k + (I ω) × ω − I Σ c_j ω_j
      const Angular w_new =
          (c[0] * inertia + K).inverse() * Angular(mass_.inertia.cwiseProduct(angular_acceleration(mass_, torque, w) - w_hist));
      const Real change = (w_new - w).norm();
      w = w_new;
      move(dt, v, w);
      if (change < Real(1e-15) * (1 + w.norm())) break;
    }
    return trial_;
  }

  // Kinematics alone: position and orientation at t + dt for given velocities at t + dt (a
  // relaxed sub-iterate of the coupling), by the same scheme.
  const StateType& move(Real dt, const Vec<dim, Real>& velocity, const Angular& angular_velocity_body) {
    const StateType& now = history_.front();
    trial_.velocity = velocity;
    trial_.angular_velocity = angular_velocity_body;
    using O = Orientation<dim, Real>;
    if (scheme_ == Scheme::SymplecticEuler) {  // velocity by explicit Euler, position by the trapezoidal rule
      trial_.position = now.position + Real(0.5) * dt * (now.velocity + velocity);
      const auto q = now.orientation.coefficients();
      trial_.orientation =
          O::from_coefficients(q + dt * O::rate(q, Angular(Real(0.5) * (now.angular_velocity + angular_velocity_body))));
      return trial_;
    }
    const auto c = coefficients(dt);
    trial_.position = (velocity - history_sum(c, [](const StateType& s) { return s.position; })) / c[0];
    const auto q_hist = history_sum(c, [](const StateType& s) { return s.orientation.coefficients(); });
    auto q = trial_.orientation.coefficients();
    for (int it = 0; it < 50; ++it) {  // (4-24) is linear in q: a contraction for |ω| Δt < 2 c0 Δt
      const auto q_new = ((O::rate(q, angular_velocity_body) - q_hist) / c[0]).eval();
      const Real change = (q_new - q).norm();
      q = q_new;
      if (change < Real(1e-15)) break;
    }
    trial_.orientation = O::from_coefficients(q);
    return trial_;
  }

  // Moves the trial position by dx: the path an impulse within the step adds (its timing).
  void shift(const Vec<dim, Real>& dx) { trial_.position += dx; }

  // A state given from outside (prescribed motion) as the trial.
  void set_trial(const StateType& s) { trial_ = s; }

  // The last solved state becomes the newest level.
  void accept(Real dt) {
    history_.push_front(trial_);
    steps_.push_front(dt);
    if (history_.size() > std::size_t(bdf::max_order)) history_.pop_back();
    if (steps_.size() > std::size_t(bdf::max_order)) steps_.pop_back();
  }

  // The state between steps, visited with an archive (io/checkpoint.hpp): the trial and the
  // accepted levels with their steps, so that a restored body takes the steps this one would.
  // The scheme and mass are the constructor's and are checked.
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix) {
    archive.same(prefix + "scheme", int(scheme_));
    archive.same(prefix + "mass", mass_.mass);
    std::size_t levels = history_.size(), step_count = steps_.size();
    archive.value(prefix + "levels", levels);
    archive.value(prefix + "step_count", step_count);
    if (levels < 1 || levels > std::size_t(bdf::max_order) || step_count > std::size_t(bdf::max_order))
      fail("rigid: a checkpoint's body has {} levels and {} steps; 1 to {} are kept", levels, step_count, bdf::max_order);
    history_.resize(levels);
    steps_.resize(step_count);
    std::vector<Real> packed;  // the trial, then the levels newest first
    pack(trial_, packed);
    for (const StateType& s : history_) pack(s, packed);
    archive.array(prefix + "states", packed.data(), packed.size());
    std::vector<Real> steps(steps_.begin(), steps_.end());
    archive.array(prefix + "steps", steps.data(), steps.size());
    const Real* at = packed.data();
    unpack(at, trial_);
    for (StateType& s : history_) unpack(at, s);
    steps_.assign(steps.begin(), steps.end());
  }

  const StateType& current() const { return history_.front(); }
  // Accepted level j (0 = current); the oldest stored one where fewer are kept.
  const StateType& past(int j) const { return history_[std::min<std::size_t>(std::size_t(j), history_.size() - 1)]; }
  const StateType& trial() const { return trial_; }
  const MassProperties<dim, Real>& mass() const { return mass_; }
  Scheme scheme() const { return scheme_; }

 private:
  // The order in use: the scheme's, or less while the history fills up.
  int order() const { return std::min<int>(int(scheme_), int(history_.size())); }
  std::array<Real, bdf::max_order + 1> coefficients(Real dt) const {
    std::array<Real, bdf::max_order> steps{dt};
    for (int j = 1; j < order(); ++j) steps[j] = steps_[j - 1];
    return bdf::derivative(order(), steps.data());
  }
  // Rᵀ K R: a world-frame tensor on angular vectors in the body frame.
  static geometry::AngularMatrix<dim, Real> in_body_frame(const Orientation<dim, Real>& o,
                                                          const geometry::AngularMatrix<dim, Real>& world) {
    geometry::AngularMatrix<dim, Real> body;
    for (int j = 0; j < geometry::rotational_dofs<dim>; ++j)
      body.col(j) = o.to_body(Angular(world * o.to_world(Angular(Angular::Unit(j)))));
    return body;
  }
  // A state's numbers in the checkpoint's order: position, velocity, orientation, angular velocity.
  static void pack(const StateType& s, std::vector<Real>& out) {
    const auto append = [&](const auto& v) {
      for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
    };
    append(s.position);
    append(s.velocity);
    append(s.orientation.coefficients());
    append(s.angular_velocity);
  }
  static void unpack(const Real*& in, StateType& s) {
    const auto take = [&](auto& v) {
      for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = *in++;
    };
    typename Orientation<dim, Real>::Coefficients q;
    take(s.position);
    take(s.velocity);
    take(q);
    take(s.angular_velocity);
    s.orientation = Orientation<dim, Real>::from_coefficients(q);
  }
  // Σ_{j≥1} c_j y^{n+1−j} over the stored levels
  template <class Get>
  auto history_sum(const std::array<Real, bdf::max_order + 1>& c, Get get) const {
    const int order = this->order();
    auto s = (c[1] * get(history_[0])).eval();
    for (int j = 2; j <= order; ++j) s += c[j] * get(history_[j - 1]);
    return s;
  }

  Scheme scheme_;
  MassProperties<dim, Real> mass_;
  std::deque<StateType> history_;  // newest first
  std::deque<Real> steps_;         // steps_[j]: from history_[j+1] to history_[j]
  StateType trial_;
};

}  // namespace dfsi::rigid
