#pragma once
// A rigid particle: its shape, density, how it moves, and its rigid-body integrator (which
// holds the state). surface() evaluates the shape's f at a world point through the
// particle's position and orientation.
#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <variant>

#include "dfsi/geometry/shape.hpp"
#include "dfsi/rigid/integrator.hpp"

namespace dfsi::particles {

// Free: translates and rotates; Fixed: held in place; Rotating: centre held, rotation free;
// Prescribed: follows a given state history (oscillation (3-30)/(3-31), plunging, …).
enum class Motion { Free, Fixed, Rotating, Prescribed };

template <int dim, class Real = double>
class Particle {
 public:
  using Shape = geometry::Shape<dim, Real>;
  using State = rigid::State<dim, Real>;

  using Trajectory = std::function<State(Real t)>;

  // A particle moving as `trajectory` prescribes (its loads are still measured).
  Particle(int id, const Shape& shape, Real density, Trajectory trajectory, Real t0 = 0)
      : Particle(id, shape, density, trajectory(t0), Motion::Prescribed) {
    trajectory_ = std::move(trajectory);
  }

  Particle(int id, const Shape& shape, Real density, const State& initial, Motion motion = Motion::Free,
           rigid::Scheme scheme = rigid::Scheme::Bdf3)
      : id_(id),
        shape_(shape),
        density_(checked_density(id, shape, density, initial)),
        motion_(motion),
        body_(scheme,
              rigid::MassProperties<dim, Real>{density * geometry::volume(shape), geometry::principal_inertia(shape, density)},
              initial) {
    if (std::holds_alternative<geometry::GaussianBump<dim, Real>>(shape) && motion != Motion::Fixed)
      fail("particle {}: a Gaussian bump is a fixed body (its origin is not its centroid)", id);
  }

  int id() const { return id_; }
  // The density, once the particle's numbers are known to be usable: NaN passes every range
  // test downstream (a body with a NaN angle would feel no fluid), so it is refused here.
  static Real checked_density(int id, const Shape& shape, Real density, const State& initial) {
    if (!(density > 0 && std::isfinite(density))) fail("particle {}: the density must be a positive number, got {}", id, density);
    const Real v = geometry::volume(shape);
    if (!(v > 0 && std::isfinite(v))) fail("particle {}: the shape's sizes must be positive numbers (its volume is {})", id, v);
    if (!initial.position.allFinite() || !initial.velocity.allFinite() || !initial.angular_velocity.allFinite() ||
        !initial.orientation.to_world(Vec<dim, Real>(Vec<dim, Real>::UnitX())).allFinite())
      fail("particle {}: its position, velocity and orientation must be finite numbers", id);
    return density;
  }
  // A free body whose rotation is held (no torque, ω stays as it starts) up to time t: the
  // constraint of a body released to turn only once the flow has developed.
  void hold_rotation_until(Real t) { rotation_held_until_ = t; }
  bool rotation_held(Real t) const { return t <= std::max(rotation_held_until_, held_until_); }
  // A free body held up to time t: neither accelerating nor turning, it moves on at the velocity
  // it starts with (in place if it starts at rest); a body released once the flow around it has
  // developed, or once it has reached a wall.
  void hold_until(Real t) { held_until_ = t; }
  bool translation_held(Real t) const { return t <= held_until_; }
  State prescribed_state(Real t) const {
    if (!trajectory_) fail("particle {}: no prescribed trajectory", id_);
    return trajectory_(t);
  }
  // The state between steps (rigid::Integrator::checkpoint), under a prefix that names the
  // particle; its motion is the constructor's and is checked.
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix) {
    archive.same(prefix + "motion", int(motion_));
    body_.checkpoint(archive, prefix);
  }

  const Shape& shape() const { return shape_; }
  Real density() const { return density_; }
  Motion motion() const { return motion_; }
  const State& state() const { return body_.current(); }
  rigid::Integrator<dim, Real>& body() { return body_; }
  const rigid::Integrator<dim, Real>& body() const { return body_; }

  // Signed distance to its surface at a world point (positive inside), in its current state.
  Real signed_distance(const Vec<dim, Real>& x) const {
    return geometry::signed_distance(shape_, Vec<dim, Real>(state().orientation.to_body(Vec<dim, Real>(x - state().position))));
  }
  // Half-extents of a world-axis box that contains the particle in its current orientation.
  Vec<dim, Real> world_half_extent() const {
    const Vec<dim, Real> h = geometry::half_extent(shape_);
    Vec<dim, Real> w = Vec<dim, Real>::Zero();
    for (int d = 0; d < dim; ++d) {
      Vec<dim, Real> axis = Vec<dim, Real>::Zero();
      axis[d] = h[d];
      w += state().orientation.to_world(axis).cwiseAbs();
    }
    return w;
  }
  // Rigid-body velocity at a world point, V + ω × r, of the accepted state and of the
  // coupling's latest trial state.
  Vec<dim, Real> velocity_at(const Vec<dim, Real>& x) const { return velocity_at(state(), x); }
  Vec<dim, Real> trial_velocity_at(const Vec<dim, Real>& x) const { return velocity_at(body_.trial(), x); }
  Vec<dim, Real> past_velocity_at(int level, const Vec<dim, Real>& x) const { return velocity_at(body_.past(level), x); }
  // The rigid acceleration at a point of the trial state: the change of V and ω from the
  // accepted state over dt (if dt > 0) and the centripetal ω × (ω × r).
  Vec<dim, Real> trial_acceleration_at(const Vec<dim, Real>& x, Real dt) const {
    const auto& trial = body_.trial();
    const auto w = trial.orientation.to_world(trial.angular_velocity);
    const Vec<dim, Real> r = x - trial.position;
    Vec<dim, Real> a = geometry::cross(w, Vec<dim, Real>(geometry::cross(w, r)));
    if (dt > 0) {
      const auto& now = body_.current();
      a += (trial.velocity - now.velocity) / dt +
           geometry::cross(decltype(w)((w - now.orientation.to_world(now.angular_velocity)) / dt), r);
    }
    return a;
  }

 private:
  static Vec<dim, Real> velocity_at(const State& s, const Vec<dim, Real>& x) {
    return s.velocity + geometry::cross(s.orientation.to_world(s.angular_velocity), Vec<dim, Real>(x - s.position));
  }

  int id_;
  Shape shape_;
  Real density_;
  Motion motion_;
  rigid::Integrator<dim, Real> body_;
  Trajectory trajectory_;
  Real rotation_held_until_ = -std::numeric_limits<Real>::infinity();
  Real held_until_ = -std::numeric_limits<Real>::infinity();
};

}  // namespace dfsi::particles
