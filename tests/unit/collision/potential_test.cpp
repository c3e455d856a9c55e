// The repulsive potentials of thesis 6.1: Glowinski's (6-2) and (6-3) and the repulsive
// Lennard-Jones force of (6-1), against their closed forms; and through the solver, a settling
// disk held off the floor by the repulsion.
#include <catch2/catch.hpp>

#include "dfsi/collision/potential.hpp"
#include "dfsi/solver.hpp"

using namespace dfsi;

namespace {
template <class Law>
std::vector<coupling::BodyForce<2>> forces_on(collision::Potential<2, Law>& law,
                                              const std::vector<particles::Particle<2>>& bodies) {
  const grid::Grid<2> g({8, 8}, Vec<2>(0, 0), Vec<2>(4, 4));
  std::vector<coupling::BodyForce<2>> f(bodies.size());
  law.add_forces(bodies, std::vector<coupling::Loads<2>>(bodies.size()), g, grid::BoundaryConditions<2>{}, 0, 0.01, f);
  return f;
}
struct Repelling : DefaultPolicies {
  template <int d>
  using collision = collision::GlowinskiRepulsion<d>;
};
particles::Particle<2> disk(int id, double radius, const Vec<2>& x) {
  rigid::State<2> s;
  s.position = x;
  return particles::Particle<2>(id, geometry::Sphere<2>{radius}, 1.0, s);
}
}  // namespace

TEST_CASE("repulsion (6-2): (1/ε_p)(x_i − x_j)(R_i + R_j + ρ − d)², equal and opposite, none past the range", "[collision]") {
  collision::Repulsion r;
  r.epsilon = 1e-3, r.wall_epsilon = 2e-3, r.range = 0.1;
  collision::GlowinskiRepulsion<2> law(r);
  const double d = 0.2 + 0.3 + 0.04;  // radii 0.2 and 0.3, gap 0.04
  const auto f = forces_on(law, {disk(0, 0.2, Vec<2>(1.5, 2)), disk(1, 0.3, Vec<2>(1.5 + d, 2))});
  const double expected = 1 / 1e-3 * d * (0.5 + 0.1 - d) * (0.5 + 0.1 - d);
  CHECK(f[0].force[0] == Approx(-expected).epsilon(1e-12));
  CHECK(f[1].force[0] == Approx(expected).epsilon(1e-12));
  CHECK(std::abs(f[0].force[1]) < 1e-12 * expected);
  CHECK(std::abs(f[0].torque[0]) < 1e-12 * expected);
  const auto apart = forces_on(law, {disk(0, 0.2, Vec<2>(1, 2)), disk(1, 0.3, Vec<2>(1 + 0.5 + 0.1001, 2))});
  CHECK(apart[0].force.norm() == 0);
  // (6-3): the wall as the mirror image, d = 2h
  const double h = 0.23;
  const auto wall = forces_on(law, {disk(0, 0.2, Vec<2>(2, h))});
  CHECK(wall[0].force[1] == Approx(1 / 2e-3 * 2 * h * (0.4 + 0.1 - 2 * h) * (0.4 + 0.1 - 2 * h)).epsilon(1e-12));
  CHECK_THROWS_WITH(collision::GlowinskiRepulsion<2>(collision::Repulsion{1e-3, 1e-3, 0}), Catch::Contains("range"));
}

TEST_CASE("Lennard-Jones (6-1): ε (12 σ¹²/d¹³ − 6 σ⁶/d⁷) below d = 2^(1/6) σ, none beyond", "[collision]") {
  collision::LennardJonesRepulsion<2> law(collision::LennardJones{0.4});
  const double sigma = 0.5, d = 1.05 * sigma;  // two disks of radius 0.25
  const auto f = forces_on(law, {disk(0, 0.25, Vec<2>(1, 2)), disk(1, 0.25, Vec<2>(1, 2 + d))});
  CHECK(f[1].force[1] ==
        Approx(0.4 * (12 * std::pow(sigma, 12) / std::pow(d, 13) - 6 * std::pow(sigma, 6) / std::pow(d, 7))).epsilon(1e-12));
  CHECK((f[0].force + f[1].force).norm() < 1e-12);
  const auto apart = forces_on(law, {disk(0, 0.25, Vec<2>(1, 2)), disk(1, 0.25, Vec<2>(1, 2 + 1.123 * sigma))});
  CHECK(apart[1].force.norm() == 0);
}

TEST_CASE("repulsion in the solver: a settling disk comes to rest held off the floor within the range", "[collision]") {
  grid::Grid<2> g({32, 64}, Vec<2>(0, 0), Vec<2>(1, 2));
  spm::Parameters<2> p;
  p.interface_thickness = g.spacing(0);
  p.gravity = Vec<2>(0, -1);
  Solver<2, Repelling> solver(g, grid::BoundaryConditions<2>{}, 0.05, p);
  solver.options().converge_fluid = false;
  const double radius = 0.1, range = 2 * g.spacing(0);
  // ε_w so that the buoyant weight W is held at a quarter of the range, (1/ε) 2R (ρ/2)² = W, and
  // explicit forces stay stable at the fluid's step (the thesis: a parameter for each case)
  const double weight = (2.0 - 1.0) * M_PI * radius * radius, epsilon = 0.25 * range * range * 2 * radius / weight;
  solver.collision() = collision::GlowinskiRepulsion<2>(collision::Repulsion{epsilon, epsilon, range});
  rigid::State<2> s;
  s.position = Vec<2>(0.5, 0.5);
  solver.add(particles::Particle<2>(1, geometry::Sphere<2>{radius}, 2.0, s));
  double lowest = 1;
  // the explicit force is stable only on steps short against its period (here 2π/8)
  while (solver.time() < 8) {
    solver.step(std::min(solver.time_step(0.5), 0.05));
    lowest = std::min(lowest, double(solver.particles()[0].state().position[1]) - radius);
  }
  const auto& end = solver.particles()[0].state();
  INFO("lowest gap " << lowest << ", at the end " << end.position[1] - radius << " moving at " << end.velocity.norm());
  CHECK(lowest > 0);
  CHECK(end.position[1] - radius < range / 2);  // the image's gap, twice the body's, within ρ
  CHECK(end.velocity.norm() < 2e-3);            // 1.3e-3 measured, of a fall at about 0.1
}
