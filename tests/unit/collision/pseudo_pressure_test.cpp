// The Pseudo Pressure Collision Model (thesis 6.4) in dry collisions (no fluid): the force of a
// flat face on a wall against the one-dimensional integral of (6-30)-(6-32), none beyond the
// fields' cut-off, equal and opposite between equal bodies, and a rebound that keeps the energy
// (the pressure of a wall's field is conservative).
#include <catch2/catch.hpp>

#include "dfsi/collision/pseudo_pressure.hpp"
#include "support/moving_ball.hpp"

using namespace dfsi;
using dfsi::test::ball;
using dfsi::test::mass;
using dfsi::test::Moving;

namespace {
collision::PseudoPressureParameters law_parameters(double thickness = 0.05) {
  collision::PseudoPressureParameters p;
  p.stiffness = 1000, p.thickness = thickness;
  return p;
}
}  // namespace

TEST_CASE("PPCM (6-30)-(6-32): a block's face on a wall, against the integral across the fields", "[collision]") {
  const grid::Grid<2> g({640, 160}, Vec<2>(0, 0), Vec<2>(8, 2));
  const collision::PseudoPressureParameters p = law_parameters();
  collision::PseudoPressure<2> law(p);
  const double gap = 0.03, xi = 0.05;
  // the force on a block of half-width w; the difference of two widths is the face's alone, the
  // ends, where the fields round off, cancelling
  const auto force_on = [&](double w) {
    const geometry::Shape<2> block = geometry::Block<2>{Vec<2>(w, 0.25)};
    std::vector<Moving<2>> bodies{ball<2>(1, block, 1.0, Vec<2>(4, 0.25 + gap), Vec<2>::Zero())};
    // no motion: the impulse over a vanishing step is the force
    law.advance(bodies, g, grid::BoundaryConditions<2>{}, 0, 1e-9);
    CHECK(std::abs(bodies[0].impulse[0]) < 1e-6 * std::abs(bodies[0].impulse[1]));
    return bodies[0].impulse[1] / 1e-9;
  };
  const double face = (force_on(2) - force_on(1.5)) / 1;  // the extra width: 1
  // across the face: ∫ ε_P (ξ atanh ψ_w)² dψ_a/dy dy per unit length
  const auto psi = [&](double d) { return (std::tanh(d / xi) + 1) / 2; };
  double expected = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double y = -0.3 + 0.6 * (k + 0.5) / n, inside = y - gap;  // above the floor by y, into the block by inside
    const double eta = xi * std::atanh(std::min(psi(-y), 1 - 1e-12));
    const double sech = 1 / std::cosh(inside / xi);
    if (psi(inside) > p.cutoff && psi(-y) > p.cutoff) expected += p.stiffness * eta * eta * sech * sech / (2 * xi) * 0.6 / n;
  }
  INFO("force per unit width " << face << ", expected " << expected);
  CHECK(face == Approx(expected).epsilon(0.01));
  const geometry::Shape<2> block = geometry::Block<2>{Vec<2>(2, 0.25)};
  std::vector<Moving<2>> far{ball<2>(1, block, 1.0, Vec<2>(4, 0.25 + 0.4), Vec<2>::Zero())};
  law.advance(far, g, grid::BoundaryConditions<2>{}, 0, 1e-9);
  CHECK(far[0].impulse.norm() == 0);
}

TEMPLATE_TEST_CASE_SIG("PPCM: equal bodies repel equally and oppositely; a body rebounds from a wall with its speed",
                       "[collision]", ((int D), D), 2, 3) {
  std::array<int, D> n;
  n.fill(D == 2 ? 160 : 80);
  const grid::Grid<D> g(n, Vec<D>::Zero(), Vec<D>::Constant(4));
  const geometry::Shape<D> shape = geometry::Sphere<D>{0.5};
  collision::PseudoPressure<D> law(law_parameters());
  const Vec<D> u = Vec<D>::UnitX();
  std::vector<Moving<D>> pair{ball<D>(1, shape, 1.0, Vec<D>(Vec<D>::Constant(2) - 0.51 * u), Vec<D>::Zero()),
                              ball<D>(2, shape, 1.0, Vec<D>(Vec<D>::Constant(2) + 0.51 * u), Vec<D>::Zero())};
  law.advance(pair, g, grid::BoundaryConditions<D>{}, 0, 1e-9);
  CHECK(pair[0].impulse[0] < 0);
  CHECK((pair[0].impulse + pair[1].impulse).norm() < 1e-9 * pair[0].impulse.norm());
  CHECK(std::abs(pair[0].impulse[1]) < 1e-9 * pair[0].impulse.norm());
  // thrown at the floor at 0.5: out at 0.5, the fields' pressure the only force
  // from outside the fields' reach, ξ atanh(1 − 2ε) each
  std::vector<Moving<D>> thrown{
      ball<D>(1, shape, 1.0, Vec<D>(Vec<D>::Constant(2) - 1.1 * Vec<D>::UnitY()), Vec<D>(-0.5 * Vec<D>::UnitY()))};
  double lowest = 1;
  for (int step = 0; step < 80; ++step) {
    law.advance(thrown, g, grid::BoundaryConditions<D>{}, 0.02 * step, 0.02);
    lowest = std::min(lowest, thrown[0].position[1] - 0.5);
  }
  INFO("came within " << lowest << " of the floor");
  CHECK(thrown[0].velocity[1] == Approx(0.5).epsilon(0.01));
  CHECK(lowest < 0.05);
}
