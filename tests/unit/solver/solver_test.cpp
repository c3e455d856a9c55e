// dfsi::Solver: the policy bundle chooses the interface and the coupling; particles come and go
// between steps.
#include <catch2/catch.hpp>

#include "dfsi/io/checkpoint.hpp"
#include "dfsi/solver.hpp"
#include "dfsi/spm/two_projection.hpp"
#include "support/scratch.hpp"
#include "wall_spring.hpp"

using namespace dfsi;

namespace {
struct TwoProjectionQuasiNewton : DefaultPolicies {
  template <int d>
  using interface = spm::TwoProjection<d>;
  using coupling = dfsi::coupling::QuasiNewton;
};

// The serial decomposition that counts the ghost fills it is asked for: whether the flow
// fills its ghosts through the bundle's decomposition.
template <int d>
struct CountingSerial : parallel::Serial<d> {
  explicit CountingSerial(const grid::Grid<d>& g) : parallel::Serial<d>(g) {}
  void fill_ghosts(grid::Field<d>& f, const parallel::GhostRules<d>& rules) const {
    ++fills;
    parallel::Serial<d>::fill_ghosts(f, rules);
  }
  static inline long fills = 0;
};
struct Counted : DefaultPolicies {
  template <int d>
  using decomposition = CountingSerial<d>;
};

template <class Policies>
Solver<2, Policies> box() {
  grid::Grid<2> g({32, 64}, Vec<2>(0, 0), Vec<2>(1, 2));
  spm::Parameters<2> p;
  p.interface_thickness = g.spacing(0);
  p.gravity = Vec<2>(0, -1);
  Solver<2, Policies> solver(g, grid::BoundaryConditions<2>{}, 0.05, p);
  solver.options().converge_fluid = false;
  return solver;
}

particles::Particle<2> disk(int id, double x, double y) {
  rigid::State<2> s;
  s.position = Vec<2>(x, y);
  return particles::Particle<2>(id, geometry::Sphere<2>{0.1}, 2.0, s);
}
}  // namespace

TEST_CASE("Solver: the bundle names the interface and the coupling", "[solver]") {
  auto defaults = box<DefaultPolicies>();
  CHECK(std::is_same<decltype(defaults)::Interface, spm::OneProjection<2>>::value);
  CHECK(defaults.options().method == coupling::Method::Aitken);
  auto mine = box<TwoProjectionQuasiNewton>();
  CHECK(std::is_same<decltype(mine)::Interface, spm::TwoProjection<2>>::value);
  CHECK(mine.options().method == coupling::Method::QuasiNewton);
}

TEST_CASE("Solver: the bundle's decomposition is the flow's", "[solver]") {
  auto counted = box<Counted>();
  const long before = CountingSerial<2>::fills;
  counted.add(disk(1, 0.5, 1.5));
  counted.step(counted.time_step(0.5));
  CHECK(CountingSerial<2>::fills > before);
  auto plain = box<DefaultPolicies>();
  plain.add(disk(1, 0.5, 1.5));
  plain.step(plain.time_step(0.5));
  // the same flow either way: the counting decomposition fills the ghosts as the serial one does
  for (int c = 0; c < 2; ++c) {
    const auto &a = counted.flow().velocity(c), &b = plain.flow().velocity(c);
    CHECK(std::equal(a.data(), a.data() + a.size(), b.data()));
  }
}

TEST_CASE("Solver: particles are added and removed while it runs", "[solver]") {
  auto solver = box<TwoProjectionQuasiNewton>();
  solver.add(disk(7, 0.5, 1.5));
  for (int n = 0; n < 5; ++n) solver.step(solver.time_step(0.5));
  CHECK(solver.particles()[0].state().velocity[1] < 0);  // heavier than the fluid: it sinks
  solver.add(disk(9, 0.5, 0.6));
  CHECK_THROWS_WITH(solver.add(disk(9, 0.2, 0.3)), Catch::Contains("id 9"));
  for (int n = 0; n < 5; ++n) solver.step(solver.time_step(0.5));
  CHECK(solver.particles().size() == 2);
  CHECK(solver.particles()[1].state().velocity[1] < 0);  // the newcomer moves too
  solver.remove(7);
  REQUIRE(solver.particles().size() == 1);
  CHECK(solver.particles()[0].id() == 9);
  CHECK_THROWS_WITH(solver.remove(7), Catch::Contains("no particle with id 7"));
  const double before = solver.particles()[0].state().position[1];
  for (int n = 0; n < 5; ++n) solver.step(solver.time_step(0.5));
  CHECK(solver.particles()[0].state().position[1] < before);
  CHECK(solver.mean_subiterations() >= 2);
}

TEST_CASE("Solver: a run restored from a checkpoint takes the steps of the one that never stopped", "[solver][checkpoint]") {
  auto straight = box<DefaultPolicies>();
  straight.add(disk(3, 0.4, 1.5));
  for (int n = 0; n < 4; ++n) straight.step(straight.time_step(0.5));
  const auto path = test_support::scratch("dfsi_solver_test", "solver.checkpoint");
  io::write_checkpoint(path, [&](io::CheckpointWriter& w) { straight.checkpoint(w); });
  for (int n = 0; n < 4; ++n) straight.step(straight.time_step(0.5));

  auto resumed = box<DefaultPolicies>();
  resumed.add(disk(3, 0.4, 1.5));
  io::CheckpointReader in(path);
  resumed.checkpoint(in);
  for (int n = 0; n < 4; ++n) resumed.step(resumed.time_step(0.5));
  CHECK(resumed.time() == Approx(straight.time()).epsilon(1e-14));
  const auto& a = resumed.particles()[0].state();
  const auto& b = straight.particles()[0].state();
  CHECK(b.velocity[1] < -0.01);  // it sank
  CHECK((a.position - b.position).norm() < 1e-13);
  CHECK((a.velocity - b.velocity).norm() < 1e-13);
  CHECK(resumed.mean_subiterations() == Approx(straight.mean_subiterations()));
  std::filesystem::remove(path);
}

TEST_CASE("The last steps land on the end without a sliver", "[solver]") {
  CHECK(flow::step_to_end(0.1, 0.5) == 0.1);
  CHECK(flow::step_to_end(0.1, 0.08) == 0.08);              // within one step: the rest
  CHECK(flow::step_to_end(0.1, 0.12) == Approx(0.06));      // 0.1 would leave 0.02: two halves instead
  CHECK(flow::step_to_end(0.1, 0.1 * (1 + 1e-13)) == 0.1);  // within round-off of one step: that step
  CHECK(flow::step_to_end(0.1, 0.1 * (1 - 1e-13)) == 0.1);
  CHECK(flow::reaches_end(0.1, 0.1 * (1 + 1e-13)));
  CHECK_FALSE(flow::reaches_end(0.1, 0.1001));
  // a run of any length ends on it, and no step is under half the one asked for
  double t = 0, smallest = 1;
  while (t < 1.234 - 1e-12) {
    const double dt = flow::step_to_end(0.1, 1.234 - t);
    smallest = std::min(smallest, dt);
    t += dt;
  }
  CHECK(t == Approx(1.234));
  CHECK(smallest >= 0.05);
}

TEST_CASE("The time step is held while its CFL stays within [0.7, 1] of the target", "[solver]") {
  CHECK(flow::held_step(0, 0.1) == 0.1);                    // the first step: the target's
  CHECK(flow::held_step(0.08, 0.1) == 0.08);                // CFL 0.8 × target: kept
  CHECK(flow::held_step(0.06, 0.1) == 0.1);                 // 0.6 × target: too timid, the target's
  CHECK(flow::held_step(0.12, 0.1) == Approx(0.09));        // above the target: cut below it
  CHECK(flow::held_step(0.06, 0.1, 1.2) == Approx(0.072));  // growth bounded
  // A flow speeding up by 2% a step: the step changes every sixth step or so, not every step,
  // and its CFL never passes the target.
  double dt = 0, speed = 1;
  int changes = 0;
  for (int n = 0; n < 30; ++n, speed *= 1.02) {
    const double next = flow::held_step(dt, 0.5 / speed);
    CHECK(next * speed <= 0.5 * (1 + 1e-12));
    changes += n > 0 && next != dt;
    dt = next;
  }
  CHECK(changes == 5);
  // The solver holds the step it was last given while that stays in the band.
  auto solver = box<TwoProjectionQuasiNewton>();
  solver.add(disk(7, 0.5, 1.5));
  const double target = solver.time_step(0.5);
  solver.step(0.8 * target);
  CHECK(solver.time_step(0.5) == 0.8 * target);
  solver.step(0.5 * target);
  CHECK(solver.time_step(0.5) > 0.5 * target / 0.7);  // too timid: back to the (new) target
}

TEST_CASE("Solver: the first step comes from the run's own scales, not from a speed in some unit", "[solver]") {
  // at rest, a disk of ρs = 2 under g = 1 accelerates at a = g (ρs − ρf)/(ρs + ρf/2) = 0.4: the
  // step reaches the CFL number 0.5 at Δt = √(0.5 h / a)
  auto solver = box<DefaultPolicies>();
  solver.add(disk(1, 0.5, 1.5));
  const double h = 1.0 / 32;
  CHECK(solver.gravity_acceleration() == Approx(0.4));
  CHECK(solver.time_step(0.5) == Approx(std::sqrt(0.5 * h / 0.4)));
  // nothing moves and nothing drives it: no scale, no bound
  auto still = box<DefaultPolicies>();
  CHECK(std::isinf(still.time_step(0.5)));
  // a lid moving at 3 bounds it by the lid's speed
  grid::Grid<2> g({32, 64}, Vec<2>(0, 0), Vec<2>(1, 2));
  grid::BoundaryConditions<2> lid;
  lid.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(3, 0)));
  spm::Parameters<2> p;
  p.interface_thickness = g.spacing(0);
  Solver<2> cavity(g, lid, 0.05, p);
  CHECK(cavity.time_step(0.5) == Approx(0.5 * h / 3));
}

namespace {
struct Bouncing : DefaultPolicies {
  template <int d>
  using collision = WallSpring<d>;
};
}  // namespace

TEST_CASE("Solver: a collision policy's force enters the step; a disk dropped on a wall spring bounces", "[solver]") {
  auto solver = box<Bouncing>();
  solver.collision().range = 2 * solver.flow().grid().spacing(1);
  // stiff enough to stop the disk within the range: k range²/2 well above its kinetic energy
  solver.collision().stiffness = 2000;
  solver.add(disk(1, 0.5, 0.3));
  double fastest_down = 0, fastest_up = 0, lowest = 1;
  while (solver.time() < 4) {
    solver.step(solver.time_step(0.5));
    const auto& s = solver.particles()[0].state();
    lowest = std::min(lowest, double(s.position[1]) - 0.1);
    if (fastest_up == 0) fastest_down = std::min(fastest_down, double(s.velocity[1]));
    fastest_up = std::max(fastest_up, double(s.velocity[1]));
  }
  INFO("falls at " << fastest_down << ", rises at " << fastest_up << ", lowest gap " << lowest);
  CHECK(fastest_down < -0.1);
  CHECK(fastest_up > 0.1 * -fastest_down);  // it came back up
  CHECK(lowest > 0);                        // and never reached the wall
  auto free_fall = box<DefaultPolicies>();  // without the policy the disk falls through the wall
  free_fall.add(disk(1, 0.5, 0.3));
  CHECK_THROWS_WITH(([&] {
                      while (free_fall.time() < 4) free_fall.step(free_fall.time_step(0.5));
                    })(),
                    Catch::Contains("outside the domain"));
}

// An ellipse at 45° in a stream turns under its torque: free and rotating bodies are coupled by
// sub-iterations; with only fixed and prescribed ones there is nothing to couple and a step is one
// pass.
TEST_CASE("Solver: free and rotating bodies take sub-iterations, fixed and prescribed ones one pass", "[solver]") {
  auto passes = [](particles::Motion motion) {
    grid::Grid<2> g({48, 32}, Vec<2>(0, 0), Vec<2>(3, 2));
    grid::BoundaryConditions<2> bc;
    const auto stream = grid::BoundaryCondition<2>::dirichlet([](const Vec<2>&, double) { return Vec<2>(1, 0); });
    bc.set(0, 0, stream).set(0, 1, grid::BoundaryCondition<2>::convective_outflow());
    spm::Parameters<2> p;
    p.interface_thickness = g.spacing(0);
    Solver<2> solver(g, bc, 0.05, p);
    solver.flow().set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });
    rigid::State<2> s;
    s.position = Vec<2>(1, 1);
    s.orientation = rigid::Orientation<2>(M_PI / 4);
    if (motion == particles::Motion::Prescribed)
      solver.add(particles::Particle<2>(0, geometry::Ellipsoid<2>{Vec<2>(0.4, 0.1)}, 1.0, [s](double) { return s; }));
    else solver.add(particles::Particle<2>(0, geometry::Ellipsoid<2>{Vec<2>(0.4, 0.1)}, 1.0, s, motion));
    int most = 0;
    for (int n = 0; n < 3; ++n) most = std::max(most, solver.step(0.02));
    return most;
  };
  CHECK(passes(particles::Motion::Free) > 1);
  CHECK(passes(particles::Motion::Rotating) > 1);
  CHECK(passes(particles::Motion::Fixed) == 1);
  CHECK(passes(particles::Motion::Prescribed) == 1);
}

TEST_CASE("Solver: a body that moves lies inside the domain, and bodies do not overlap without a contact law", "[solver]") {
  auto solver = box<DefaultPolicies>();  // the box is [0, 1] × [0, 2]
  CHECK_THROWS_WITH(solver.add(disk(1, 0.05, 1)), Catch::Contains("leaves the domain"));
  rigid::State<2> big;
  big.position = Vec<2>(0.5, 1);
  CHECK_THROWS_WITH(solver.add(particles::Particle<2>(2, geometry::Sphere<2>{0.6}, 2.0, big)),
                    Catch::Contains("particle 2: its box [-0.1, 1.1] along x leaves the domain"));
  // a fixed body may reach through the boundary, as a bump on a wall does
  CHECK_NOTHROW(solver.add(particles::Particle<2>(
      3, geometry::Sphere<2>{0.2}, 2.0,
      [] {
        rigid::State<2> s;
        s.position = Vec<2>(0, 1);
        return s;
      }(),
      particles::Motion::Fixed)));
  solver.add(disk(4, 0.5, 0.5));
  CHECK_THROWS_WITH(solver.add(disk(5, 0.55, 0.5)), Catch::Contains("particles 4 and 5 overlap by"));
  CHECK_NOTHROW(solver.add(disk(6, 0.5, 0.75)));  // 0.05 apart: they do not touch
  // with a contact law the bodies may touch
  auto touching = box<Bouncing>();
  touching.add(disk(1, 0.5, 0.5));
  CHECK_NOTHROW(touching.add(disk(2, 0.55, 0.5)));
  // an upright ellipse, and a lying one whose side reaches its lower tip
  rigid::State<2> along;
  along.position = Vec<2>(0.5, 1.5);
  along.orientation = rigid::Orientation<2>(M_PI / 2);
  CHECK_NOTHROW(solver.add(particles::Particle<2>(7, geometry::Ellipsoid<2>{Vec<2>(0.2, 0.05)}, 2.0, along)));
  rigid::State<2> across = along;
  across.position = Vec<2>(0.5, 1.32);
  across.orientation = rigid::Orientation<2>(0);
  CHECK_THROWS_WITH(solver.add(particles::Particle<2>(8, geometry::Ellipsoid<2>{Vec<2>(0.3, 0.05)}, 2.0, across)),
                    Catch::Contains("particles 7 and 8 overlap"));
}

TEST_CASE("A particle with a NaN in its state or shape is refused", "[solver]") {
  rigid::State<2> s;
  s.orientation = rigid::Orientation<2>(std::nan(""));
  CHECK_THROWS_WITH(particles::Particle<2>(1, geometry::Sphere<2>{0.1}, 2.0, s), Catch::Contains("finite"));
  CHECK_THROWS_WITH(particles::Particle<2>(1, geometry::Sphere<2>{std::nan("")}, 2.0, rigid::State<2>{}),
                    Catch::Contains("sizes must be positive"));
  CHECK_THROWS_WITH(particles::Particle<2>(1, geometry::Sphere<2>{0.1}, std::nan(""), rigid::State<2>{}),
                    Catch::Contains("density"));
}
