#pragma once
// A body as a collision law's sub-steps move it inside one fluid step: the world frame
// throughout, the fluid's load held (with the linearised drag the interface method gives, so
// that the fluid damps the motion within the step), and the contact impulse summed over the step.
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
  Real inverse_mass = 0;                                  // 0: held in place
  AngularMatrix inverse_inertia = AngularMatrix::Zero();  // world frame, 0: not turning
  Vec<dim, Real> held_force = Vec<dim, Real>::Zero();     // fluid, weight and user forces at rest
  Real drag = 0;                                          // and the fluid's, −drag V, as it moves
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

  // A particle as the sub-steps of the step to t start it, with its held loads: the fluid's as
  // the coupling linearises it, F_k − D (V − V_k), and the weight and user forces in `force`. A
  // body whose rotation is held at t does not turn (coupling/coupled_step.hpp does the same).
  static MovingBody start(const particles::Particle<dim, Real>& p, const coupling::Loads<dim, Real>& load,
                          const coupling::BodyForce<dim, Real>& force, Real t) {
    MovingBody m;
    const auto& s = p.state();
    m.position = s.position;
    m.velocity = s.velocity;
    m.orientation = s.orientation;
    m.angular_velocity = s.orientation.to_world(s.angular_velocity);
    m.shape = &p.shape();
    m.id = p.id();
    const bool translates = p.motion() == particles::Motion::Free;
    const bool rotates = (translates || p.motion() == particles::Motion::Rotating) && !p.rotation_held(t);
    if (translates) m.inverse_mass = 1 / p.body().mass().mass;
    if (rotates) m.inverse_inertia = world_inverse_inertia(p.body().mass().inertia, s.orientation);
    m.drag = load.damping.translation;
    m.held_force = load.force + m.drag * p.body().trial().velocity + force.force;
    m.held_torque = load.torque + force.torque;
    // the load a contact must hold: the held force, or the weight and user forces alone if they
    // are larger (the fluid's drag balances them while a body settles, not once it rests)
    m.pressing = m.inverse_mass * (force.force.squaredNorm() > m.held_force.squaredNorm() ? force.force : m.held_force);
    return m;
  }

  // Semi-implicit Euler over a sub-step h: velocities from the forces (the fluid's drag
  // implicit), then positions from the new velocities; the contact impulse summed.
  void move(Real h) {
    impulse += h * contact_force;
    angular_impulse += h * contact_torque;
    velocity = (velocity + h * inverse_mass * (held_force + contact_force)) / (1 + h * inverse_mass * drag);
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
  static AngularMatrix world_inverse_inertia(const geometry::Inertia<dim, Real>& inertia,
                                             const rigid::Orientation<dim, Real>& q) {
    if constexpr (dim == 2) {
      return AngularMatrix::Constant(1 / inertia[0]);
    } else {
      const Eigen::Matrix<Real, 3, 3> r = q.body_to_world();
      return r * inertia.cwiseInverse().asDiagonal() * r.transpose();
    }
  }
};

}  // namespace dfsi::collision
