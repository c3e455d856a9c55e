#pragma once
// Rigid-body state and inertia: position X, velocity V, orientation, and the angular velocity
// in the body (principal) frame, where the inertia tensor is the constant diagonal of the
// shape's principal moments and Euler's equations (4-12)–(4-14) hold.
#include "dfsi/geometry/traits.hpp"
#include "dfsi/rigid/orientation.hpp"

namespace dfsi::rigid {

template <int dim, class Real = double>
struct State {
  Vec<dim, Real> position = Vec<dim, Real>::Zero();
  Vec<dim, Real> velocity = Vec<dim, Real>::Zero();
  Orientation<dim, Real> orientation;
  geometry::AngularVector<dim, Real> angular_velocity = geometry::AngularVector<dim, Real>::Zero();  // body frame
};

template <int dim, class Real = double>
struct MassProperties {
  Real mass = 1;
  geometry::Inertia<dim, Real> inertia = geometry::Inertia<dim, Real>::Ones();  // principal, body frame

  template <class Shape>
  static MassProperties of(const Shape& shape, Real density) {
    return {density * shape.volume(), shape.principal_inertia(density)};
  }
};

// How the loads on a body depend on its own trial velocities, where the coupling can say:
// F ≈ F_k − D (V − V_k) and T ≈ T_k − D_ω (ω − ω_k) (world frame), V_k, ω_k being the
// velocities the loads F_k, T_k were computed for. A forcing that drags the fluid along acts
// like this damper; solving the body's equations with it makes a sub-iteration converge for
// bodies much lighter than the fluid they carry (added mass). A converged step is the same.
template <int dim, class Real = double>
struct Damping {
  Real translation = 0;
  geometry::AngularMatrix<dim, Real> rotation = geometry::AngularMatrix<dim, Real>::Zero();
};

// Angular acceleration in the body frame for a body-frame torque: (4-12)–(4-14),
// I ω̇ = T + (I ω) × ω, with ω the latest iterate.
template <class Real>
geometry::AngularVector<2, Real> angular_acceleration(const MassProperties<2, Real>& m,
                                                      const geometry::AngularVector<2, Real>& torque,
                                                      const geometry::AngularVector<2, Real>&) {
  return torque.cwiseQuotient(m.inertia);
}
template <class Real>
Vec<3, Real> angular_acceleration(const MassProperties<3, Real>& m, const Vec<3, Real>& torque, const Vec<3, Real>& w) {
  const Vec<3, Real>& I = m.inertia;
  return Vec<3, Real>((torque[0] + w[1] * w[2] * (I[1] - I[2])) / I[0], (torque[1] + w[2] * w[0] * (I[2] - I[0])) / I[1],
                      (torque[2] + w[0] * w[1] * (I[0] - I[1])) / I[2]);
}

// Kinetic energy and world-frame angular momentum (conserved without torque).
template <int dim, class Real>
Real kinetic_energy(const MassProperties<dim, Real>& m, const State<dim, Real>& s) {
  return Real(0.5) * (m.mass * s.velocity.squaredNorm() + s.angular_velocity.dot(m.inertia.cwiseProduct(s.angular_velocity)));
}
template <class Real>
Vec<3, Real> angular_momentum(const MassProperties<3, Real>& m, const State<3, Real>& s) {
  return s.orientation.to_world(Vec<3, Real>(m.inertia.cwiseProduct(s.angular_velocity)));
}

}  // namespace dfsi::rigid
