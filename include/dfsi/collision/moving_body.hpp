#pragma once
// A body as a collision law's sub-steps move it inside one fluid step: the world frame
// throughout, the fluid's load held (with the fluid the interface method makes follow the body
// carried as mass), and the contact impulse summed over the step.
#include <Eigen/Geometry>

#include "dfsi/collision/contact.hpp"
#include "dfsi/coupling/coupled_step.hpp"
#include "dfsi/particles/particle.hpp"

namespace dfsi::collision {

template <int dim, class Real = double>
struct MovingBody {
  using Angular = geometry::AngularVector<dim, Real>;
  using AngularMatrix = geometry::AngularMatrix<dim, Real>;

  Vec<dim, Real> position, velocity;
  rigid::Orientation<dim, Real> orientation;
  Angular angular_velocity;                               // world frame
  Real inverse_mass = 0;                                  // of body and fluid carried; 0: held in place
  AngularMatrix inverse_inertia = AngularMatrix::Zero();  // world frame, 0: not turning
  Vec<dim, Real> held_force = Vec<dim, Real>::Zero();     // fluid, weight and user forces
  Angular held_torque = Angular::Zero();
  Vec<dim, Real> pressing = Vec<dim, Real>::Zero();       // the acceleration of the load it puts on a contact
  Vec<dim, Real> contact_force = Vec<dim, Real>::Zero();  // of the contacts, this sub-step
  Angular contact_torque = Angular::Zero();
  Vec<dim, Real> impulse = Vec<dim, Real>::Zero();  // of the contacts over the step
  Angular angular_impulse = Angular::Zero();
  const geometry::Shape<dim, Real>* shape = nullptr;
  int id = 0;
  bool touched = false;  // by a contact in the step

  Placed<dim, Real> placed() const { return {shape, position, orientation}; }
  bool moves() const { return inverse_mass > 0 || !inverse_inertia.isZero(); }
  Vec<dim, Real> velocity_at(const Vec<dim, Real>& x) const {
    return velocity + geometry::cross(angular_velocity, Vec<dim, Real>(x - position));
  }
  // 1/m along direction u at point x: 1/m + (r × u)ᵀ I⁻¹ (r × u).
  Real inverse_mass_along(const Vec<dim, Real>& x, const Vec<dim, Real>& u) const {
    const Angular ru = geometry::moment(Vec<dim, Real>(x - position), u);
    return inverse_mass + ru.dot(inverse_inertia * ru);
  }
  void apply(const Vec<dim, Real>& x, const Vec<dim, Real>& f) {
    contact_force += f;
    contact_torque += geometry::moment(Vec<dim, Real>(x - position), f);
  }

  // A particle as the sub-steps of the step from t − dt to t start it, with its held loads: the
  // fluid's as the coupling linearises it, F_k − D (V − V_k), and the weight and user forces in
  // `force`. D Δt is the fluid the interface method makes follow the body in the step (SPM's
  // inner fluid: D ∝ 1/Δt), so that this part of the load depends on how far the velocity moves
  // over the step, not on its path: the sub-steps carry it as mass, m + D Δt under
  // F_k + D (V_k − V^n), and end at the velocity the coupled body solve gives; a contact stops
  // what moves with the body. A body held at t does not move, one whose rotation is held does not
  // turn (coupling/coupled_step.hpp does the same).
  static MovingBody start(const particles::Particle<dim, Real>& p, const coupling::Loads<dim, Real>& load,
                          const coupling::BodyForce<dim, Real>& force, Real t, Real dt) {
    MovingBody m;
    const auto& s = p.state();
    const auto& trial = p.body().trial();
    m.position = s.position;
    m.velocity = s.velocity;
    m.orientation = s.orientation;
    m.angular_velocity = s.orientation.to_world(s.angular_velocity);
    m.shape = &p.shape();
    m.id = p.id();
    const bool translates = p.motion() == particles::Motion::Free && !p.translation_held(t);
    const bool rotates =
        (p.motion() == particles::Motion::Free || p.motion() == particles::Motion::Rotating) && !p.rotation_held(t);
    const auto& D = load.damping;
    m.held_force = force.force;
    m.held_torque = force.torque;
    if (translates) {
      m.inverse_mass = 1 / (p.body().mass().mass + dt * D.translation);
      m.held_force += load.force + D.translation * (trial.velocity - s.velocity);
    }
    if (rotates) {
      m.inverse_inertia = (world_inertia(p.body().mass().inertia, s.orientation) + dt * D.rotation).inverse();
      m.held_torque += load.torque + D.rotation * (trial.orientation.to_world(trial.angular_velocity) - m.angular_velocity);
    }
    // the load a contact must hold: the held force, or the weight and user forces alone if they
    // are larger (the fluid's drag balances them while a body settles, not once it rests)
    m.pressing = m.inverse_mass * (force.force.squaredNorm() > m.held_force.squaredNorm() ? force.force : m.held_force);
    return m;
  }

  // Semi-implicit Euler over a sub-step h: velocities from the forces, then positions from the
  // new velocities; the contact impulse summed.
  void move(Real h) {
    impulse += h * contact_force;
    angular_impulse += h * contact_torque;
    velocity += h * inverse_mass * (held_force + contact_force);
    angular_velocity += h * inverse_inertia * (held_torque + contact_torque);
    position += h * velocity;
    if constexpr (dim == 2) {
      orientation = rigid::Orientation<2, Real>(orientation.angle() + h * angular_velocity[0]);
    } else {
      const Real turn = h * angular_velocity.norm();
      if (turn > 0)
        orientation = rigid::Orientation<3, Real>(
            Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(turn, angular_velocity.normalized())) * orientation.quaternion());
    }
  }

 private:
  static AngularMatrix world_inertia(const geometry::Inertia<dim, Real>& inertia, const rigid::Orientation<dim, Real>& q) {
    if constexpr (dim == 2) {
      return AngularMatrix::Constant(inertia[0]);
    } else {
      const Eigen::Matrix<Real, 3, 3> r = q.body_to_world();
      return r * inertia.asDiagonal() * r.transpose();
    }
  }
};

}  // namespace dfsi::collision
