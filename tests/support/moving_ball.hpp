#pragma once
// A body as the collision laws' sub-steps move it (collision/moving_body.hpp), for dry tests.
#include "dfsi/collision/moving_body.hpp"

namespace dfsi::test {

template <int dim>
using Moving = collision::MovingBody<dim>;

// a uniform disk (2D) or sphere (3D) moving at v; the shape must outlive it
template <int dim>
Moving<dim> ball(int id, const geometry::Shape<dim>& shape, double density, const Vec<dim>& x, const Vec<dim>& v) {
  Moving<dim> m;
  m.id = id;
  m.shape = &shape;
  m.position = x;
  m.velocity = v;
  m.angular_velocity.setZero();
  const auto mass = rigid::MassProperties<dim>{density * geometry::volume(shape), geometry::principal_inertia(shape, density)};
  m.inverse_mass = 1 / mass.mass;
  m.inverse_inertia = geometry::AngularMatrix<dim>::Identity() / mass.inertia[0];
  return m;
}
template <int dim>
double mass(const Moving<dim>& m) {
  return 1 / m.inverse_mass;
}

}  // namespace dfsi::test
