// The soft-sphere law in dry collisions (no fluid): momentum kept, the restitution asked for,
// the sticking and sliding regimes of the oblique impact with Coulomb friction, the lubrication
// film's loss, and a pile at rest.
#include <catch2/catch.hpp>

#include <random>

#include "dfsi/collision/soft_sphere.hpp"
#include "support/moving_ball.hpp"

using namespace dfsi;

using dfsi::test::ball;
using dfsi::test::mass;
using dfsi::test::Moving;

namespace {
template <int dim>
grid::Grid<dim> box() {
  std::array<int, dim> n;
  n.fill(8);
  return grid::Grid<dim>(n, Vec<dim>::Zero(), Vec<dim>::Constant(4));
}

collision::SoftSphereParameters dry(double e, double friction = 0) {
  collision::SoftSphereParameters p;
  p.restitution = p.tangential_restitution = e;
  p.friction = friction;
  p.contact_time = 0.01;
  return p;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("soft sphere: two bodies keep their momentum and rebound with the restitution asked for", "[collision]",
                       ((int D), D), 2, 3) {
  const geometry::Shape<D> small = geometry::Sphere<D>{0.2}, large = geometry::Sphere<D>{0.3};
  const Vec<D> u = Vec<D>::Ones().normalized();
  for (double e : {0.3, 0.7, 1.0}) {
    collision::SoftSphere<D> law(dry(e));
    std::vector<Moving<D>> bodies{ball<D>(1, small, 1.0, Vec<D>(Vec<D>::Constant(2) - 0.2002 * u), Vec<D>(0.7 * u)),
                                  ball<D>(2, large, 2.0, Vec<D>(Vec<D>::Constant(2) + 0.3 * u), Vec<D>(-0.3 * u))};
    const Vec<D> momentum = mass(bodies[0]) * bodies[0].velocity + mass(bodies[1]) * bodies[1].velocity;
    law.advance(bodies, box<D>(), grid::BoundaryConditions<D>{}, 0, 0.05);
    const Vec<D> after = mass(bodies[0]) * bodies[0].velocity + mass(bodies[1]) * bodies[1].velocity;
    const double rebound = (bodies[1].velocity - bodies[0].velocity).dot(u);
    INFO("e = " << e << ": relative speed after " << rebound);
    CHECK((after - momentum).norm() < 1e-12 * momentum.norm());
    CHECK(rebound == Approx(e).epsilon(0.01));
    CHECK(bodies[0].angular_velocity.norm() < 1e-12);
    CHECK(law.contacts() == 0);
  }
}

TEMPLATE_TEST_CASE_SIG("soft sphere: a body rebounds from a wall with the restitution asked for", "[collision]", ((int D), D), 2,
                       3) {
  const geometry::Shape<D> shape = geometry::Sphere<D>{0.25};
  for (double e : {0.2, 0.9}) {
    collision::SoftSphere<D> law(dry(e));
    std::vector<Moving<D>> bodies{
        ball<D>(1, shape, 3.0, Vec<D>(Vec<D>::Constant(2) - 1.7499 * Vec<D>::UnitY()), Vec<D>(-Vec<D>::UnitY()))};
    law.advance(bodies, box<D>(), grid::BoundaryConditions<D>{}, 0, 0.05);
    INFO("e = " << e);
    CHECK(bodies[0].velocity[1] == Approx(e).epsilon(0.01));
    CHECK(bodies[0].velocity[0] == Approx(0).margin(1e-12));
  }
}

TEMPLATE_TEST_CASE_SIG("soft sphere: the lubrication film slows the approach and the parting by its closed form", "[collision]",
                       ((int D), D), 2, 3) {
  // A body thrown at the floor through the film from beyond its range h_Δ loses K L of its
  // speed on the way in and again on the way out, the contact in between returning e times
  // what reaches it: u_out = e (u_0 − K L) − K L, with K = 6π μ r² / m, L = ln(h_Δ / h_σ) in 3D
  // and K = 3√2 π μ r^{3/2} / m, L = 3 (h_σ^{−1/2} − h_Δ^{−1/2}) in 2D (the film's force
  // integrated over the gap, held at its value at h_σ below it).
  const double radius = 0.25, density = 3, e = 0.9;
  const geometry::Shape<D> shape = geometry::Sphere<D>{radius};
  collision::SoftSphereParameters p = dry(e);
  p.substeps = 400;
  p.lubrication.viscosity = D == 3 ? 0.0066 : 5.7e-4;  // K L ≈ 0.3 of the speed
  const grid::Grid<D> g = box<D>();
  const double resolved = p.lubrication.cells * g.min_spacing(), rough = p.lubrication.roughness * radius;
  const double m = density * geometry::volume(shape);
  const double K = D == 3 ? 6 * M_PI * p.lubrication.viscosity * radius * radius / m
                          : 3 * std::sqrt(2.0) * M_PI * p.lubrication.viscosity * std::pow(radius, 1.5) / m;
  const double L = D == 3 ? std::log(resolved / rough) : 3 * (1 / std::sqrt(rough) - 1 / std::sqrt(resolved));
  collision::SoftSphere<D> law(p);
  Vec<D> start = Vec<D>::Constant(2);
  start[1] = radius + 1.2 * resolved;
  std::vector<Moving<D>> bodies{ball<D>(1, shape, density, start, Vec<D>(-Vec<D>::UnitY()))};
  double lowest = 1, t = 0;
  const double dt = 0.01;
  while (!(bodies[0].velocity[1] > 0 && bodies[0].position[1] - radius > 1.1 * resolved) && t < 5) {
    law.advance(bodies, g, grid::BoundaryConditions<D>{}, t, dt);
    t += dt;
    lowest = std::min(lowest, bodies[0].position[1] - radius);
  }
  const double expected = e * (1 - K * L) - K * L;
  INFO("K L = " << K * L << ", lowest gap " << lowest);
  CHECK(K * L == Approx(0.3).epsilon(0.05));
  CHECK(lowest < 0);  // it touched
  CHECK(bodies[0].velocity[1] == Approx(expected).margin(0.01));
  CHECK(bodies[0].velocity[0] == Approx(0).margin(1e-12));
}

TEMPLATE_TEST_CASE_SIG("soft sphere: an oblique impact sticks below the friction's angle and slides above it", "[collision]",
                       ((int D), D), 2, 3) {
  // With the same restitution normal and tangential, a contact that sticks throughout returns
  // the contact point's slip as −e times itself; one that slides throughout loses μ (1 + e) v_n
  // of its tangential speed (Foerster et al. 1994). Between them lies ψ = v_t / v_n =
  // μ (1 + 1/K), K = I / (m R²) (1/2 for a disk, 2/5 for a sphere).
  const double e = 0.8, mu = 0.2, radius = 0.25, K = D == 2 ? 0.5 : 0.4;
  const geometry::Shape<D> shape = geometry::Sphere<D>{radius};
  for (double psi : {0.3 * mu * (1 + 1 / K), 3 * mu * (1 + 1 / K)}) {
    collision::SoftSphere<D> law(dry(e, mu));
    std::vector<Moving<D>> bodies{ball<D>(1, shape, 3.0, Vec<D>(Vec<D>::Constant(2) - 1.7499 * Vec<D>::UnitY()),
                                          Vec<D>(psi * Vec<D>::UnitX() - Vec<D>::UnitY()))};
    law.advance(bodies, box<D>(), grid::BoundaryConditions<D>{}, 0, 0.05);
    const double spin = D == 2 ? bodies[0].angular_velocity[0] : bodies[0].angular_velocity[D - 1];
    const double slip = bodies[0].velocity[0] + spin * radius;  // the contact point's, along x
    INFO("psi = " << psi << ": slip after " << slip << ", speed after " << bodies[0].velocity[0]);
    CHECK(bodies[0].velocity[1] == Approx(e).epsilon(0.01));
    if (psi < mu * (1 + 1 / K)) CHECK(slip == Approx(-e * psi).epsilon(0.01));
    else CHECK(bodies[0].velocity[0] == Approx(psi - mu * (1 + e)).epsilon(0.01));
  }
}

TEMPLATE_TEST_CASE_SIG("soft sphere: materials per body give the pair the geometric mean and a wall the body's", "[collision]",
                       ((int D), D), 2, 3) {
  const geometry::Shape<D> shape = geometry::Sphere<D>{0.2};
  const Vec<D> u = Vec<D>::UnitX();
  collision::SoftSphere<D> law(dry(0.9));
  law.set_material(2, {0.4, 0.4, 0});
  law.set_material(1, {0.9, 0.9, 0});
  CHECK(law.material(2).restitution == 0.4);
  CHECK(law.material(7).restitution == 0.9);  // not set: the law's
  std::vector<Moving<D>> pair{ball<D>(1, shape, 1.0, Vec<D>(Vec<D>::Constant(2) - 0.2001 * u), Vec<D>(0.5 * u)),
                              ball<D>(2, shape, 1.0, Vec<D>(Vec<D>::Constant(2) + 0.2 * u), Vec<D>(-0.5 * u))};
  law.advance(pair, box<D>(), grid::BoundaryConditions<D>{}, 0, 0.05);
  CHECK((pair[1].velocity - pair[0].velocity).dot(u) == Approx(std::sqrt(0.9 * 0.4)).epsilon(0.01));
  std::vector<Moving<D>> on_wall{
      ball<D>(2, shape, 1.0, Vec<D>(Vec<D>::Constant(2) - 1.7999 * Vec<D>::UnitY()), Vec<D>(-Vec<D>::UnitY()))};
  law.advance(on_wall, box<D>(), grid::BoundaryConditions<D>{}, 0, 0.05);
  CHECK(on_wall[0].velocity[1] == Approx(0.4).epsilon(0.01));
  CHECK_THROWS_WITH(law.set_material(3, {1.5, 0.5, 0}), Catch::Contains("restitution"));
}

TEST_CASE("soft sphere: a block dropped tilted on the floor comes to rest flat, and friction holds it below mu N",
          "[collision]") {
  // the copper block of thesis 6.5.1.5 lying on its long side (weight less buoyancy), landing
  // on a corner 0.02 rad from flat: the contact moves from corner to corner as it rocks, and the
  // dashpot takes the rocking out
  const geometry::Shape<2> block = geometry::Block<2>{Vec<2>(1, 0.25)};
  const grid::Grid<2> g({8, 8}, Vec<2>(0, 0), Vec<2>(4, 4));
  const double weight = 7.96 * 9.81 * geometry::volume(block), friction = 0.36;
  Moving<2> b = ball<2>(1, block, 8.96, Vec<2>(2, 0.27), Vec<2>(0, -0.5));
  b.inverse_inertia.setConstant(1 / geometry::principal_inertia(block, 8.96)[0]);
  b.orientation = rigid::Orientation<2>(0.02);
  b.held_force = Vec<2>(0, -weight);
  b.pressing = b.inverse_mass * b.held_force;
  collision::SoftSphereParameters p = dry(0.5, friction);
  p.contact_time = 0.02;
  collision::SoftSphere<2> law(p);
  std::vector<Moving<2>> bodies{b};
  auto run = [&](double from, double to) {
    for (double t = from; t < to - 1e-9; t += 0.01) law.advance(bodies, g, grid::BoundaryConditions<2>{}, t, 0.01);
  };
  run(0, 3);
  const Moving<2>& now = bodies[0];
  const double tilt = now.orientation.angle(), lowest = now.position[1] - 0.25 * std::cos(tilt) - 1 * std::abs(std::sin(tilt));
  INFO("at rest at tilt " << tilt << ", moving at " << now.velocity.norm() << ", turning at " << now.angular_velocity.norm()
                          << ", lowest point " << lowest);
  CHECK(std::abs(tilt) < 1e-4);
  CHECK(now.velocity.norm() < 1e-3);
  CHECK(now.angular_velocity.norm() * 1 < 1e-4 * 0.5);  // its ends, against the landing speed
  CHECK(std::abs(lowest) < 0.01 * 2);                   // the course: 1% of its size
  // pushed along the floor by 0.8 μ N it stays; by 1.4 μ N it slides, μ N holding it back
  const double x0 = bodies[0].position[0];
  bodies[0].held_force[0] = 0.8 * friction * weight;
  run(3, 4);
  INFO("moved " << bodies[0].position[0] - x0 << " under 0.8 μ N");
  CHECK(std::abs(bodies[0].position[0] - x0) < 1e-3);
  bodies[0].held_force[0] = 1.4 * friction * weight;
  run(4, 5);
  const double slides = 0.4 * friction * weight * bodies[0].inverse_mass;  // a unit of time at (1.4 − 1) μ N / m
  CHECK(bodies[0].velocity[0] == Approx(slides).epsilon(0.05));
}

TEST_CASE("soft sphere: 100 disks dropped into a box come to rest in a pile, no overlap past 1% of a diameter", "[collision]") {
  const geometry::Shape<2> disk = geometry::Sphere<2>{0.5};
  const grid::Grid<2> g({12, 24}, Vec<2>(0, 0), Vec<2>(12, 24));
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::vector<Moving<2>> bodies;
  for (int n = 0; n < 100; ++n) {
    bodies.push_back(ball<2>(n, disk, 2.0, Vec<2>((n % 10 + 0.5) * 1.2 + jitter(random), 22.8 - (n / 10) * 1.2 + jitter(random)),
                             Vec<2>::Zero()));
    bodies.back().held_force = Vec<2>(0, -0.5 * mass(bodies.back()));  // weight less buoyancy
    bodies.back().pressing = bodies.back().inverse_mass * bodies.back().held_force;
  }
  collision::SoftSphereParameters p;
  p.restitution = p.tangential_restitution = 0.5;
  p.friction = 0.3;
  p.max_overlap = 0.002;  // the course; a stack's weight is held within about four
  collision::SoftSphere<2> law(p);
  double deepest = 0, peak = 0, energy = 0;
  for (int step = 0; step < 1250; ++step) {  // to t = 25: a fall of 12 s, then the pile settles
    law.advance(bodies, g, grid::BoundaryConditions<2>{}, 0.02 * step, 0.02);
    energy = 0;
    for (const auto& b : bodies) {
      energy += 0.5 * mass(b) * b.velocity.squaredNorm() + 0.5 * b.angular_velocity.squaredNorm() / b.inverse_inertia(0, 0);
      deepest = std::max({deepest, 0.5 - b.position[1], 0.5 - b.position[0], b.position[0] - 11.5});
    }
    for (std::size_t i = 0; i < bodies.size(); ++i)
      for (std::size_t j = i + 1; j < bodies.size(); ++j)
        deepest = std::max(deepest, 1 - (bodies[i].position - bodies[j].position).norm());
    peak = std::max(peak, energy);
  }
  double top = 0;
  for (const auto& b : bodies) top = std::max(top, double(b.position[1]));
  INFO("deepest overlap " << deepest << ", kinetic energy " << energy << " of a peak " << peak << ", " << law.contacts()
                          << " contacts, top at " << top);
  CHECK(deepest < 0.01);
  CHECK(energy < 1e-5 * peak);
  CHECK(law.contacts() > 150);  // a pile: each disk on others
  CHECK(top < 10);
}
