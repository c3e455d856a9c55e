// The Simplified Spring Collision Model (thesis 6.3) in dry collisions (no fluid): the overlap
// region of two fields against its closed form, momentum kept, the restitution asked for, the
// Stokes number's restitution (6-19), and friction's rolling and sliding.
#include <catch2/catch.hpp>

#include "dfsi/collision/simplified_spring.hpp"
#include "support/moving_ball.hpp"

using namespace dfsi;
using dfsi::test::ball;
using dfsi::test::mass;
using dfsi::test::Moving;

namespace {
// 16 cells across a body of size 1, in a box wide enough that no body meets a wall it is not
// thrown at
template <int dim>
grid::Grid<dim> lattice() {
  std::array<int, dim> n;
  n.fill(128);
  return grid::Grid<dim>(n, Vec<dim>::Zero(), Vec<dim>::Constant(8));
}
collision::SimplifiedSpringParameters dry(double e, double mu_s = 0, double mu_k = 0) {
  collision::SimplifiedSpringParameters p;
  p.restitution = e;
  p.static_friction = mu_s, p.kinetic_friction = mu_k;
  return p;
}
}  // namespace

TEST_CASE("SSCM overlap (6-8)-(6-13): the lens of two grown disks and the cap of a disk behind a wall", "[collision]") {
  const grid::Grid<2> g({256, 256}, Vec<2>(0, 0), Vec<2>(4, 4));
  const geometry::Shape<2> disk = geometry::Sphere<2>{0.5};
  const rigid::Orientation<2> level(0.0);
  const double course = 0.1, gap = 0.1;  // the grown disks (radius 0.6) overlap by 0.1
  const collision::Placed<2> a{&disk, Vec<2>(1.5, 2), level}, b{&disk, Vec<2>(2.1, 2.3), level};
  const Vec<2> axis = (b.position - a.position).normalized();
  const collision::Placed<2> c{&disk, Vec<2>(a.position + (1 + gap) * axis), level};
  const auto o = collision::overlap(g, a, course, c, course);
  // two circles of radius R a distance D apart: 2 R² acos(D / 2R) − (D / 2) √(4R² − D²)
  const double R = 0.6, D = 1 + gap, lens = 2 * R * R * std::acos(D / (2 * R)) - D / 2 * std::sqrt(4 * R * R - D * D);
  CHECK(o.volume == Approx(lens).epsilon(0.03));
  CHECK((o.centre - (a.position + D / 2 * axis)).norm() < 0.01 * D);
  CHECK((o.normal - axis).norm() < 1e-5);
  CHECK(o.depth == Approx(2 * R - D).epsilon(1e-3));
  // behind the floor: a cap of height 0.05
  const collision::Placed<2> low{&disk, Vec<2>(2, 0.55), level};
  const auto w = collision::overlap(g, low, course, collision::Wall<double>{1, 0, 0.0});
  const double h = 0.05, cap = R * R * std::acos((R - h) / R) - (R - h) * std::sqrt(2 * R * h - h * h);
  CHECK(w.volume == Approx(cap).epsilon(0.05));
  CHECK((w.normal - Vec<2>(0, -1)).norm() < 1e-12);
  CHECK(w.depth == Approx(h).epsilon(1e-3));
  CHECK(std::abs(w.centre[0] - 2) < 1e-9);
  CHECK(w.centre[1] == Approx(0.025).epsilon(1e-3));  // midway between the floor and the disk, 0.05 above it
  const collision::Placed<2> far{&disk, Vec<2>(2, 0.7), level};
  CHECK(collision::overlap(g, far, course, collision::Wall<double>{1, 0, 0.0}).volume == 0);
}

TEMPLATE_TEST_CASE_SIG("SSCM: two bodies keep their momentum and rebound with the restitution asked for", "[collision]",
                       ((int D), D), 2, 3) {
  const geometry::Shape<D> small = geometry::Sphere<D>{0.4}, large = geometry::Sphere<D>{0.5};
  const Vec<D> u = Vec<D>::Ones().normalized();
  for (double e : {0.3, 1.0}) {
    collision::SimplifiedSpring<D> law(dry(e));
    // the grown surfaces (courses 0.08 and 0.1) a hair apart
    std::vector<Moving<D>> bodies{ball<D>(1, small, 1.0, Vec<D>(Vec<D>::Constant(4) - 0.5801 * u), Vec<D>(0.7 * u)),
                                  ball<D>(2, large, 2.0, Vec<D>(Vec<D>::Constant(4) + 0.5 * u), Vec<D>(-0.3 * u))};
    const Vec<D> momentum = mass(bodies[0]) * bodies[0].velocity + mass(bodies[1]) * bodies[1].velocity;
    for (int step = 0; step < 30; ++step) law.advance(bodies, lattice<D>(), grid::BoundaryConditions<D>{}, 0.05 * step, 0.05);
    const Vec<D> after = mass(bodies[0]) * bodies[0].velocity + mass(bodies[1]) * bodies[1].velocity;
    const double rebound = (bodies[1].velocity - bodies[0].velocity).dot(u);
    double closest = (bodies[1].position - bodies[0].position).norm();
    INFO("e = " << e << ": relative speed after " << rebound);
    CHECK((after - momentum).norm() < 1e-12 * momentum.norm());
    CHECK(rebound == Approx(e).epsilon(0.01));
    CHECK(closest > 0.9);  // apart again
    CHECK(law.contacts() == 0);
  }
}

TEMPLATE_TEST_CASE_SIG("SSCM: a body stops within the course of a wall and rebounds with e", "[collision]", ((int D), D), 2, 3) {
  const geometry::Shape<D> shape = geometry::Sphere<D>{0.5};
  for (double e : {0.2, 0.9}) {
    collision::SimplifiedSpring<D> law(dry(e));
    std::vector<Moving<D>> bodies{
        ball<D>(1, shape, 3.0, Vec<D>(Vec<D>::Constant(4) - 3.3999 * Vec<D>::UnitY()), Vec<D>(-Vec<D>::UnitY()))};
    double lowest = 1;
    for (int step = 0; step < 120; ++step) {  // the rebound lasts 1/e times the approach
      law.advance(bodies, lattice<D>(), grid::BoundaryConditions<D>{}, 0.01 * step, 0.01);
      lowest = std::min(lowest, bodies[0].position[1] - 0.5);
    }
    INFO("e = " << e << ": the surface came within " << lowest << " of the wall");
    CHECK(bodies[0].velocity[1] == Approx(e).epsilon(0.01));
    CHECK(bodies[0].velocity[0] == Approx(0).margin(1e-12));
    CHECK(lowest > 0);
    CHECK(lowest < 0.1);
  }
}

TEST_CASE("SSCM (6-19): the wet restitution 1 − 8.65 St^-0.75 above St = 18, none below", "[collision]") {
  CHECK(collision::wet_restitution(10) == 0);
  CHECK(collision::wet_restitution(152) == Approx(1 - 8.65 * std::pow(152, -0.75)));
  // a sphere on a wall: m |u| / (6π μ R²) with the sphere's radius (its curvature 2/R)
  const geometry::Shape<3> shape = geometry::Sphere<3>{0.5};
  collision::SimplifiedSpringParameters p;
  const double m = 3.0 * M_PI / 6, stokes = 152, speed = 1;
  p.viscosity = m * speed / (6 * M_PI * stokes * 0.25);
  collision::SimplifiedSpring<3> law(p);
  std::vector<Moving<3>> bodies{ball<3>(1, shape, 3.0, Vec<3>(4, 0.6001, 4), Vec<3>(0, -speed, 0))};
  for (int step = 0; step < 40; ++step) law.advance(bodies, lattice<3>(), grid::BoundaryConditions<3>{}, 0.01 * step, 0.01);
  CHECK(bodies[0].velocity[1] == Approx(collision::wet_restitution(stokes)).epsilon(0.02));
}

TEMPLATE_TEST_CASE_SIG("SSCM friction (6.3.2): an oblique impact rolls below μ_s and slides with μ_k above it", "[collision]",
                       ((int D), D), 2, 3) {
  // Sliding throughout loses μ_k times the normal impulse (1 + e) v_n of its tangential speed.
  // Rolling: the slip of the point the force acts at (the overlap region's centre, a course
  // inside the wall) is held near zero while the normal force lasts.
  const double e = 0.8, radius = 0.5, course = 0.1;
  const geometry::Shape<D> shape = geometry::Sphere<D>{radius};
  for (double psi : {0.1, 4.0}) {
    collision::SimplifiedSpring<D> law(dry(e, 0.4, 0.3));
    std::vector<Moving<D>> bodies{ball<D>(1, shape, 3.0, Vec<D>(Vec<D>::Constant(4) - 3.3999 * Vec<D>::UnitY()),
                                          Vec<D>(psi * Vec<D>::UnitX() - Vec<D>::UnitY()))};
    for (int step = 0; step < 40; ++step) law.advance(bodies, lattice<D>(), grid::BoundaryConditions<D>{}, 0.01 * step, 0.01);
    const double spin = D == 2 ? bodies[0].angular_velocity[0] : bodies[0].angular_velocity[D - 1];
    const double slip = bodies[0].velocity[0] + spin * (radius + course / 2);
    INFO("psi = " << psi << ": slip after " << slip << ", speed after " << bodies[0].velocity[0]);
    CHECK(bodies[0].velocity[1] == Approx(e).epsilon(0.01));
    if (psi < 1) {
      CHECK(std::abs(slip) < 0.15 * psi);
      CHECK(bodies[0].velocity[0] < 0.85 * psi);
    } else {
      CHECK(bodies[0].velocity[0] == Approx(psi - 0.3 * (1 + e)).epsilon(0.005));
    }
  }
}
