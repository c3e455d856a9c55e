// The collision laws in dfsi::Solver: a disk settling through a viscous fluid lands on the
// floor and comes to rest on it, overlapping it by no more than the law allows (the soft
// sphere, SSCM) or held off it (PPCM, the soft sphere's lubrication film); a dry contact shorter
// than a fluid step gives back no more than its restitution; a checkpoint taken in mid-contact
// restores the contact; a sphere on the floor of a shear flow rolls or slides as its friction
// says.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>

#include "dfsi/cases/sphere_in_shear.hpp"
#include "dfsi/collision/pseudo_pressure.hpp"
#include "dfsi/collision/simplified_spring.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/io/checkpoint.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/solver.hpp"
#include "support/scratch.hpp"

using namespace dfsi;

namespace {
template <template <int> class Law>
struct Touching : DefaultPolicies {
  template <int d>
  using collision = Law<d>;
};
using Contacts = Touching<collision::SoftSphere>;
constexpr double radius = 0.1;

// A disk (radius 0.1, ρs/ρf = 2) settling in a viscous fluid onto the floor of a 1 × 2 box: it
// lands at a Stokes number ρs/ρf Re/9 of 0.1, far below the ~10 of any rebound in a fluid.
template <template <int> class Law = collision::SoftSphere>
Solver<2, Touching<Law>> landing_disk(const Law<2>& law = collision::SoftSphere<2>([] {
                                        collision::SoftSphereParameters contact;
                                        contact.restitution = contact.tangential_restitution = 0.1;
                                        return contact;
                                      }())) {
  grid::Grid<2> g({32, 64}, Vec<2>(0, 0), Vec<2>(1, 2));
  spm::Parameters<2> p;
  p.interface_thickness = g.spacing(0);
  // the thesis's η = 1: with ξ a cell and ν Δt/Δx² ≈ 6 the default η = 3 thickens this disk, which then
  // lands at 0.066 where these tests ask above 0.1
  p.penalty = 1;
  p.gravity = Vec<2>(0, -1);
  Solver<2, Touching<Law>> solver(g, grid::BoundaryConditions<2>{}, 0.05, p);
  solver.options().converge_fluid = false;
  solver.collision() = law;
  rigid::State<2> s;
  s.position = Vec<2>(0.5, 0.5);
  solver.add(particles::Particle<2>(1, geometry::Sphere<2>{radius}, 2.0, s));
  return solver;
}
}  // namespace

TEST_CASE("soft sphere in the solver: a settling disk lands on the floor and rests there", "[collision]") {
  Solver<2, Contacts> solver = landing_disk();
  double deepest = 0, fastest_down = 0, fastest_up = 0;
  while (solver.time() < 5) {
    solver.step(solver.time_step(0.5));
    const auto& now = solver.particles()[0].state();
    deepest = std::min(deepest, double(now.position[1]) - radius);
    fastest_down = std::min(fastest_down, double(now.velocity[1]));
    if (deepest < 0) fastest_up = std::max(fastest_up, double(now.velocity[1]));
  }
  const auto& end = solver.particles()[0].state();
  INFO("lands at " << fastest_down << ", rebounds at " << fastest_up << ", deepest overlap " << -deepest << ", rests at gap "
                   << end.position[1] - radius << " moving at " << end.velocity.norm());
  CHECK(fastest_down < -0.1);
  CHECK(fastest_up < 0.2 * -fastest_down);
  // the spring stops the approach and holds the weight each within 1% of the diameter
  CHECK(-deepest < 0.02 * 2 * radius);
  CHECK(std::abs(end.position[1] - radius) < 0.005 * 2 * radius);
  CHECK(end.velocity.norm() < 1e-3 * -fastest_down);
}

// A disk landed by a law: the lowest gap at the steps' ends, the fastest fall (the speed it lands
// with: it falls at its terminal speed until the contact, which can begin and end within one
// fluid step) and the fastest rise after its fall.
struct Landing {
  double lowest = 1, fastest_down = 0, fastest_up = 0;
};
template <class Solver>
Landing land(Solver& solver) {
  Landing l;
  while (solver.time() < 5) {
    solver.step(solver.time_step(0.5));
    const auto& now = solver.particles()[0].state();
    l.lowest = std::min(l.lowest, double(now.position[1]) - radius);
    l.fastest_down = std::min(l.fastest_down, double(now.velocity[1]));
    if (now.velocity[1] > 0 && l.fastest_down < -0.1) l.fastest_up = std::max(l.fastest_up, double(now.velocity[1]));
  }
  return l;
}

TEST_CASE("the thesis's laws in the solver: a settling disk lands and rests, within the SSCM's course or held off by PPCM",
          "[collision]") {
  // SSCM, wet: St = m u / (6π μ r²) ≈ 0.2 here, so e = 0 (6-19); the course 0.1 d = 0.02
  collision::SimplifiedSpringParameters spring;
  spring.viscosity = 0.05;
  auto sscm = landing_disk<collision::SimplifiedSpring>(collision::SimplifiedSpring<2>(spring));
  const Landing by_spring = land(sscm);
  const auto& rest = sscm.particles()[0].state();
  INFO("SSCM: lands at " << by_spring.fastest_down << ", rises at " << by_spring.fastest_up << ", lowest gap " << by_spring.lowest
                         << ", rests at " << rest.position[1] - radius << " moving at " << rest.velocity.norm());
  CHECK(by_spring.fastest_down < -0.1);
  CHECK(by_spring.fastest_up < 0.15 * -by_spring.fastest_down);  // 0.11 measured; dry, e = 0.9 gives back 0.79 (below)
  CHECK(by_spring.lowest > -0.002);
  CHECK(rest.position[1] - radius < 0.02);
  // and stays there: with the undamped floor of the load alone it rose 0.0023 off its lowest by t = 5
  CHECK(rest.position[1] - radius - by_spring.lowest < 0.001);
  CHECK(rest.velocity.norm() < 0.01 * -by_spring.fastest_down);  // the floor holds it at rest
  // PPCM: ξ a cell; ε_P holds the buoyant weight π R² g (ρs/ρf − 1) off the floor
  collision::PseudoPressureParameters pressure;
  pressure.stiffness = 2000, pressure.thickness = 1.0 / 32;
  auto ppcm = landing_disk<collision::PseudoPressure>(collision::PseudoPressure<2>(pressure));
  const Landing by_pressure = land(ppcm);
  const auto& held = ppcm.particles()[0].state();
  INFO("PPCM: lands at " << by_pressure.fastest_down << ", rises at " << by_pressure.fastest_up << ", lowest gap "
                         << by_pressure.lowest << ", rests at " << held.position[1] - radius << " moving at "
                         << held.velocity.norm());
  CHECK(by_pressure.lowest > 0);
  CHECK(held.position[1] - radius < 2 * pressure.thickness);
  CHECK(held.velocity.norm() < 0.05 * -by_pressure.fastest_down);  // 0.033 measured; no dissipation of its own: the fluid's only
}

TEST_CASE("soft sphere in the solver: a run restored from a checkpoint in mid-contact takes the same steps", "[collision]") {
  Solver<2, Contacts> straight = landing_disk();
  while (straight.time() < 3.5) straight.step(straight.time_step(0.5));
  REQUIRE(straight.collision().contacts() == 1);  // at rest on the floor: its spring set and pressed
  const auto path = test_support::scratch("dfsi_wet_contact_test", "contact.checkpoint");
  io::write_checkpoint(path, [&](io::CheckpointWriter& w) { straight.checkpoint(w); });
  for (int n = 0; n < 10; ++n) straight.step(straight.time_step(0.5));

  Solver<2, Contacts> resumed = landing_disk();
  io::CheckpointReader in(path);
  resumed.checkpoint(in);
  REQUIRE(resumed.collision().contacts() == 1);
  for (int n = 0; n < 10; ++n) resumed.step(resumed.time_step(0.5));
  const auto &a = resumed.particles()[0].state(), &b = straight.particles()[0].state();
  INFO("at t = " << straight.time() << ": heights " << a.position[1] << " and " << b.position[1]);
  CHECK(resumed.time() == Approx(straight.time()).epsilon(1e-14));
  CHECK((a.position - b.position).norm() < 1e-13);
  CHECK((a.velocity - b.velocity).norm() < 1e-13);
  std::filesystem::remove(path);
}

TEST_CASE("soft sphere in the solver: the lubrication film lands a disk at St 0.1 without a rebound, short of the floor",
          "[collision]") {
  // e = 0.9 dry; the film of the box's fluid (ν = 0.05, ρf = 1) under a cell slows the approach
  // so much at this Stokes number that the disk does not reach the floor by t = 5
  Landing l[2];
  for (int lubricated : {0, 1}) {
    collision::SoftSphereParameters contact;
    contact.restitution = contact.tangential_restitution = 0.9;
    if (lubricated) contact.lubrication.viscosity = 0.05;
    auto solver = landing_disk(collision::SoftSphere<2>(contact));
    l[lubricated] = land(solver);
    if (!lubricated) continue;
    const auto& rest = solver.particles()[0].state();
    INFO("lands at " << l[1].fastest_down << ", rises at " << l[1].fastest_up << ", lowest gap " << l[1].lowest
                     << ", at t = 5 at gap " << rest.position[1] - radius << " moving at " << rest.velocity.norm());
    CHECK(l[1].lowest > 0);
    CHECK(l[1].fastest_up < 0.01 * -l[1].fastest_down);
    CHECK(rest.position[1] - radius < 1.0 / 32);  // within a cell
    CHECK(rest.velocity.norm() < 0.02 * -l[1].fastest_down);
  }
  INFO("without the film it lands at " << l[0].fastest_down << " and rises at " << l[0].fastest_up);
  CHECK(l[1].fastest_down == Approx(l[0].fastest_down).epsilon(0.01));  // the same fall: the film acts under a cell only
  CHECK(l[0].fastest_up > 0.5 * -l[0].fastest_down);                    // and without it the disk touches and rebounds
}

TEST_CASE("soft sphere in the solver: a dry contact shorter than the fluid step gives back at most e of the landing speed",
          "[collision]") {
  // The contact (T_c ≈ 0.05) ends within one fluid step (≈ 0.12 at CFL 0.5): the body's step
  // must end where its sub-steps put it, or the overlap it is left with is released next step.
  for (double e : {0.9, 1.0}) {
    collision::SoftSphereParameters contact;
    contact.restitution = contact.tangential_restitution = e;
    auto solver = landing_disk(collision::SoftSphere<2>(contact));
    const Landing l = land(solver);
    const double impact = -l.fastest_down;
    INFO("e = " << e << ": lands at " << impact << ", rises at " << l.fastest_up << ", lowest gap " << l.lowest);
    CHECK(impact > 0.1);
    CHECK(l.fastest_up > 0.5 * e * impact);  // it does rebound: the fluid takes a part only
    CHECK(l.fastest_up < e * impact);
  }
}

// SIM with bodies that touch: a disk settling onto a fixed one lands and rests on it. The nodes
// within a cell of both surfaces are the contact's (sim/node_map.hpp), where the sharp interface
// used to stop the run ("touching"); their rows take the wall's velocity.
TEST_CASE("SIM in the solver: a disk settling onto a fixed disk lands and rests on it", "[collision]") {
  using Policies = methods::WithCollision<methods::SharpInterface, collision::SoftSphere>;
  grid::Grid<2> g({32, 64}, Vec<2>(0, 0), Vec<2>(1, 2));
  sim::Parameters<2> p;
  p.gravity = Vec<2>(0, -1);
  Solver<2, Policies> solver(g, grid::BoundaryConditions<2>{}, 0.05, p);
  solver.options().converge_fluid = false;
  collision::SoftSphereParameters contact;
  contact.restitution = contact.tangential_restitution = 0.1;
  solver.collision() = collision::SoftSphere<2>(contact);
  rigid::State<2> below, above;
  below.position = Vec<2>(0.5, 0.4);
  above.position = Vec<2>(0.5, 1.0);
  solver.add(particles::Particle<2>(1, geometry::Sphere<2>{radius}, 10.0, below, particles::Motion::Fixed));
  solver.add(particles::Particle<2>(2, geometry::Sphere<2>{radius}, 10.0, above));
  double lowest = 1, fastest_down = 0;
  int contact_steps = 0;
  while (solver.time() < 4) {
    solver.step(solver.time_step(0.5));
    const auto& now = solver.particles()[1].state();
    lowest = std::min(lowest, double(now.position[1]) - 0.4 - 2 * radius);
    fastest_down = std::min(fastest_down, double(now.velocity[1]));
    const auto& rows = solver.interface().ghost_fluid().rows();
    contact_steps += std::any_of(rows.begin(), rows.end(), [](const auto& r) { return !r.velocity_fitted; });
  }
  const auto& rest = solver.particles()[1].state();
  INFO("lands at " << fastest_down << ", lowest gap " << lowest << ", rests at gap " << rest.position[1] - 0.4 - 2 * radius
                   << " moving at " << rest.velocity.norm() << "; " << contact_steps << " steps with contact rows");
  CHECK(fastest_down < -0.2);
  CHECK(contact_steps > 10);
  CHECK(lowest > -0.02 * 2 * radius);                     // the spring holds the overlap
  CHECK(rest.position[1] - 0.4 - 2 * radius < 1.0 / 32);  // on the fixed disk, within a cell
  CHECK(std::abs(rest.position[0] - 0.5) < 1e-6);         // and on its axis
  CHECK(rest.velocity.norm() < 0.01 * -fastest_down);
}

// Thesis 6.5.1.4 on 6 cells per diameter, to T = 0.2 (steady from about 0.1), at Re_w 10:
// SSCM's μ_s = 0.8 holds the sphere's contact point still, the soft sphere's μ = 0.15 lets it
// slide (as the thesis's sphere does at Re_w 10). With the wall contact's point at (6-9)'s centroid, half
// a cell behind the floor, SSCM's sphere slipped 17% of its speed.
TEST_CASE("a sphere on the floor of a Couette flow rolls under SSCM's static friction and slides under mu 0.15", "[collision]") {
  cases::sphere_in_shear::Case c;
  c.cells_per_diameter = 6;
  c.end_time = 0.2;
  const auto sscm = cases::sphere_in_shear::run(c);
  c.law = cases::sphere_in_shear::Case::Law::SoftSphere;
  const auto soft = cases::sphere_in_shear::run(c);
  const auto slip = [](const cases::sphere_in_shear::Result& r) { return (r.final_u - r.final_rolling) / r.final_u; };
  INFO("SSCM: u " << sscm.final_u << ", rolling " << sscm.final_rolling << "; soft sphere: u " << soft.final_u << ", rolling "
                  << soft.final_rolling);
  CHECK(sscm.final_u > 0.03);  // it moves downstream, slower than the flow at its centre (0.0625)
  CHECK(sscm.final_u < 0.0625);
  CHECK(std::abs(slip(sscm)) < 0.01);  // 0.1%; 1.4% on 8 cells while static friction held against the force alone
  CHECK(slip(soft) > 0.15);
  CHECK(soft.samples.back().gap > -0.01 * c.diameter);  // resting on the floor, not sinking into it
}
