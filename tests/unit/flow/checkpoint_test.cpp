#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dfsi/cases/bluff_body.hpp"
#include "dfsi/cases/oscillating_cylinder.hpp"
#include "dfsi/cases/settling_sphere.hpp"
#include "dfsi/dfsi.hpp"
#include "support/scratch.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

using namespace dfsi;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return test_support::scratch("dfsi_checkpoint_test", name); }

// A channel with a vortex carried to a convective outflow: every part of the state between
// steps (both velocity levels, the old convection, the fluxes, the outflow's boundary values)
// changes from step to step.
flow::FractionalStep<2> channel(int n, double nu) {
  grid::Grid<2> g({2 * n, n}, Vec<2>(0, 0), Vec<2>(2, 1));
  grid::BoundaryConditions<2> bc;
  bc.set(0, 0, grid::BoundaryCondition<2>::dirichlet([](const Vec<2>& x, double t) {
           return Vec<2>(4 * x[1] * (1 - x[1]) * (1 + 0.2 * std::sin(3 * t)), 0);
         }))
      .set(0, 1, grid::BoundaryCondition<2>::convective_outflow());
  flow::FractionalStep<2> s(g, bc, nu);
  s.set_initial([](const Vec<2>& x) {
    const double r2 = (x - Vec<2>(0.6, 0.5)).squaredNorm(), swirl = 2 * std::exp(-r2 / 0.02);
    return Vec<2>(4 * x[1] * (1 - x[1]) - swirl * (x[1] - 0.5), swirl * (x[0] - 0.6));
  });
  return s;
}

double step_size(int n) { return 0.01 * (1 + 0.3 * (n % 3)); }  // variable steps: BDF2's coefficients change

void save(flow::FractionalStep<2>& s, const fs::path& path) {
  io::write_checkpoint(path, [&](io::CheckpointWriter& w) { s.checkpoint(w); });
}

double largest_difference(const grid::Field<2>& a, const grid::Field<2>& b) {
  double worst = 0;
  for_each_cell(a.box(), [&](int i, int j, int k) { worst = std::max(worst, std::abs(a(i, j, k) - b(i, j, k))); });
  return worst;
}

// A disk (ρ 1.5, D/Δx 8) falling off the middle of a closed box, under Aitken sub-iterations
// and variable steps: it turns as well as falls, so that the flow, the body's BDF3 levels and,
// for SIM, the previous step's levels all change from step to step. Steps from a restored
// checkpoint if `restore` is given (the flow's part alone if not `bodies_too`), writes one after
// step `save_after` to `save`; returns the body's state and the flow's velocity at the end.
std::pair<rigid::State<2>, grid::VectorField<2>> falling_disk(dfsi::methods::Interface method, long steps,
                                                              const fs::path& save = {}, long save_after = 0,
                                                              const fs::path& restore = {}, bool bodies_too = true) {
  grid::Grid<2> g({24, 40}, Vec<2>(0, 0), Vec<2>(1.5, 2.5));
  flow::FractionalStep<2> flow(g, grid::BoundaryConditions<2>{}, 0.02);
  flow.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
  rigid::State<2> start;
  start.position = Vec<2>(0.6, 1.7);
  std::vector<particles::Particle<2>> body;
  body.emplace_back(0, geometry::Sphere<2>{0.25}, 1.5, start);
  dfsi::methods::Settings<2> settings;
  settings.length = 0.5;
  settings.reynolds = 10;
  settings.cfl = 0.2;
  settings.spm.gravity = settings.sim.gravity = Vec<2>(0, -2);
  return dfsi::methods::with_interface(method, g, settings, [&](auto& coupling) {
    const auto visit = [&](auto& archive) {
      flow.checkpoint(archive);
      coupling.checkpoint(archive, body);
    };
    if (!restore.empty()) {
      io::CheckpointReader in(restore);
      if (bodies_too) visit(in);
      else flow.checkpoint(in);
    }
    for (long n = flow.steps(); n < steps; ++n) {
      coupling.step(flow, body, 0.5 * step_size(int(n)), coupling::Options{coupling::Method::Aitken});
      if (n + 1 == save_after) io::write_checkpoint(save, visit);
    }
    return std::make_pair(body[0].state(), flow.velocity());
  });
}

}  // namespace

TEST_CASE("A free body's run restored from a checkpoint takes the steps of the run that never stopped", "[flow][checkpoint]") {
  for (const auto method : {dfsi::methods::Interface::Spm1P, dfsi::methods::Interface::Sim}) {
    INFO(dfsi::methods::label(method));
    const fs::path path = scratch(fmt::format("falling_disk_{}.checkpoint", dfsi::methods::name(method)));
    const auto [straight, u_straight] = falling_disk(method, 16, path, 8);
    const auto [resumed, u_resumed] = falling_disk(method, 16, {}, 0, path);
    CHECK(straight.velocity.norm() > 0.01);                // it fell
    CHECK(std::abs(straight.angular_velocity[0]) > 1e-6);  // and turned
    CHECK((resumed.position - straight.position).norm() == Approx(0).margin(1e-13));
    CHECK((resumed.velocity - straight.velocity).norm() == Approx(0).margin(1e-13));
    CHECK(resumed.orientation.angle() == Approx(straight.orientation.angle()).margin(1e-13));
    CHECK(resumed.angular_velocity[0] == Approx(straight.angular_velocity[0]).margin(1e-13));
    for (int c = 0; c < 2; ++c) CHECK(largest_difference(u_resumed[c], u_straight[c]) < 1e-12);
    // and the body's part matters: the checkpoint's flow with the body back at rest where it started
    const auto [restarted, u_restarted] = falling_disk(method, 16, {}, 0, path, false);
    CHECK((restarted.velocity - straight.velocity).norm() > 1e-3);
    fs::remove(path);
  }
}

TEST_CASE("A moving body's checkpoint is refused by a run whose bodies differ", "[flow][checkpoint]") {
  const fs::path path = scratch("falling_disk_refused.checkpoint");
  falling_disk(dfsi::methods::Interface::Spm2P, 2, path, 1);
  grid::Grid<2> g({24, 40}, Vec<2>(0, 0), Vec<2>(1.5, 2.5));
  flow::FractionalStep<2> flow(g, grid::BoundaryConditions<2>{}, 0.02);
  spm::TwoProjection<2> coupling(g, spm::Parameters<2>{0.1});
  io::CheckpointReader in(path);
  flow.checkpoint(in);
  std::vector<particles::Particle<2>> heavier;
  heavier.emplace_back(0, geometry::Sphere<2>{0.25}, 3.0, rigid::State<2>{});
  CHECK_THROWS_WITH(coupling.checkpoint(in, heavier), Catch::Contains("mass") && Catch::Contains("another run"));
  std::vector<particles::Particle<2>> fixed;
  fixed.emplace_back(0, geometry::Sphere<2>{0.25}, 1.5, rigid::State<2>{}, particles::Motion::Fixed);
  CHECK_THROWS_WITH(coupling.checkpoint(in, fixed), Catch::Contains("motion"));
  std::vector<particles::Particle<2>> two = fixed;
  two.emplace_back(1, geometry::Sphere<2>{0.25}, 1.5, rigid::State<2>{});
  CHECK_THROWS_WITH(coupling.checkpoint(in, two), Catch::Contains("count"));
  fs::remove(path);
}

TEST_CASE("An oscillating-cylinder run that dies goes on from its checkpoint to the answer of one that did not",
          "[flow][checkpoint]") {
  for (const auto method : {dfsi::methods::Interface::Spm2P, dfsi::methods::Interface::Sim}) {
    INFO(dfsi::methods::label(method));
    oscillating_cylinder::Case c;
    c.cells_per_diameter = 4;
    c.cfl = 0.4;
    c.cycles = 1;
    c.method = method;
    const auto straight = oscillating_cylinder::run(c);
    c.checkpoint.path = scratch(fmt::format("oscillating_{}.checkpoint", dfsi::methods::name(method)));
    fs::remove(c.checkpoint.path);
    c.checkpoint.seconds = 0;  // after every step
    struct Died {};
    CHECK_THROWS_AS(oscillating_cylinder::run(c,
                                              [](double t) {
                                                if (t > 3.05) throw Died{};
                                              }),
                    Died);
    REQUIRE(fs::exists(c.checkpoint.path));
    int resumed_steps = 0;
    const auto resumed = oscillating_cylinder::run(c, [&](double) { ++resumed_steps; });
    CHECK(resumed_steps == int(straight.history.size()) - 30);  // after the last checkpoint, at step 30 (t = 3)
    REQUIRE(resumed.history.size() == straight.history.size());
    CHECK(resumed.history.back()[2] == Approx(straight.history.back()[2]).epsilon(1e-12));
    CHECK(resumed.spurious_rms == Approx(straight.spurious_rms).epsilon(1e-10));
    CHECK(resumed.max_deviation == Approx(straight.max_deviation).epsilon(1e-10));
    CHECK_FALSE(fs::exists(c.checkpoint.path));
  }
}

TEST_CASE("A settling-sphere run that dies goes on from its checkpoint to the fall of one that did not, CSV included",
          "[flow][checkpoint]") {
  settling_sphere::Case c;  // a small box: the sphere starts at z = 6 and falls for 0.6
  c.cells_per_diameter = 3;
  c.width = 4;
  c.height = 14;
  c.end_time = 0.6;
  c.method = dfsi::methods::Interface::Sim;
  c.coupling = coupling::Method::Aitken;  // the sub-iteration count is part of the loop's state
  const auto straight = settling_sphere::run(c);
  REQUIRE(straight.history.back().w > 0.05);  // it does fall
  c.csv = scratch("settling_sphere.csv");
  c.checkpoint.path = scratch("settling_sphere.checkpoint");
  fs::remove(c.checkpoint.path);
  c.checkpoint.seconds = 0;  // after every step
  struct Died {};
  CHECK_THROWS_AS(settling_sphere::run(c,
                                       [](double t) {
                                         if (t > 0.3) throw Died{};
                                       }),
                  Died);
  REQUIRE(fs::exists(c.checkpoint.path));
  int resumed_steps = 0;
  const auto resumed = settling_sphere::run(c, [&](double) { ++resumed_steps; });
  CHECK(resumed_steps > 0);
  CHECK(resumed_steps < straight.steps / 2 + 2);
  REQUIRE(resumed.history.size() == straight.history.size());
  CHECK(resumed.steps == straight.steps);
  CHECK(resumed.history.back().t == Approx(straight.history.back().t).epsilon(1e-14));
  CHECK(resumed.history.back().w == Approx(straight.history.back().w).epsilon(1e-12));
  CHECK(resumed.subiterations_a_step == Approx(straight.subiterations_a_step).epsilon(1e-14));
  CHECK_FALSE(fs::exists(c.checkpoint.path));
  const auto rows = io::read_table(c.csv);  // the rows before the checkpoint are written again
  REQUIRE(rows.size() == straight.history.size());
  CHECK(rows.back()[2] == Approx(straight.history.back().w).epsilon(1e-9));
}

TEST_CASE("A flow restored from a checkpoint takes the steps of the run that never stopped", "[flow][checkpoint]") {
  auto straight = channel(16, 0.01);
  for (int n = 0; n < 9; ++n) straight.step(step_size(n));

  const fs::path path = scratch("channel.checkpoint");
  {
    auto first = channel(16, 0.01);
    for (int n = 0; n < 4; ++n) first.step(step_size(n));
    save(first, path);
  }
  auto resumed = channel(16, 0.01);  // built afresh, at t = 0, then restored
  io::CheckpointReader in(path);
  resumed.checkpoint(in);
  CHECK(resumed.steps() == 4);
  for (int n = 4; n < 9; ++n) resumed.step(step_size(n));

  CHECK(resumed.time() == straight.time());
  for (int c = 0; c < 2; ++c) CHECK(largest_difference(resumed.velocity(c), straight.velocity(c)) == 0);
  CHECK(largest_difference(resumed.pressure(), straight.pressure()) == 0);
  // and the run moved: a restore that lost the state would not match it to the bit
  auto fresh = channel(16, 0.01);
  for (int n = 4; n < 9; ++n) fresh.step(step_size(n));
  CHECK(largest_difference(fresh.velocity(0), straight.velocity(0)) > 1e-3);
}

TEST_CASE("A checkpoint of another run, or one cut short, is refused with a message", "[flow][checkpoint]") {
  const fs::path path = scratch("refused.checkpoint");
  auto s = channel(16, 0.01);
  s.step(0.01);
  save(s, path);

  auto coarser = channel(8, 0.01);
  io::CheckpointReader for_coarser(path);
  CHECK_THROWS_WITH(coarser.checkpoint(for_coarser), Catch::Contains("another grid"));

  auto other_viscosity = channel(16, 0.02);
  io::CheckpointReader for_viscosity(path);
  CHECK_THROWS_WITH(other_viscosity.checkpoint(for_viscosity), Catch::Contains("viscosity") && Catch::Contains("another run"));

  s.begin_step(0.01);
  std::ostringstream sink;
  io::CheckpointWriter w(sink);
  CHECK_THROWS_WITH(s.checkpoint(w), Catch::Contains("between steps"));

  const auto size = fs::file_size(path);
  {  // one byte of the velocity changed: the checksum no longer matches
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(std::streamoff(size / 2));
    char c = 0;
    f.read(&c, 1);
    c = char(c ^ 0x10);
    f.seekp(std::streamoff(size / 2));
    f.write(&c, 1);
  }
  CHECK_THROWS_WITH(io::CheckpointReader(path), Catch::Contains("damaged") && Catch::Contains("remove it to start afresh"));
  fs::resize_file(path, size / 2);
  CHECK_THROWS_WITH(io::CheckpointReader(path), Catch::Contains("cut short"));
  fs::resize_file(path, size - 1);  // only the closing block damaged
  CHECK_THROWS_WITH(io::CheckpointReader(path), Catch::Contains("cut short"));
  {
    std::ofstream out(path, std::ios::binary);
    out << "not a checkpoint";
  }
  CHECK_THROWS_WITH(io::CheckpointReader(path), Catch::Contains("not a dfsi checkpoint"));
}

TEST_CASE("A bluff-body run that dies goes on from its checkpoint to the answer of one that did not", "[flow][checkpoint]") {
  for (const auto method : {dfsi::methods::Interface::Spm2P, dfsi::methods::Interface::Sim}) {
    bluff_body::Case c;
    c.reynolds = 20;
    c.cells_per_diameter = 8;
    c.upstream = 2;
    c.downstream = 4;
    c.half_height = 2;
    c.method = method;
    c.end_time = 1.5;  // 24 steps at CFL 0.5, and a drift over the last 16
    const auto straight = bluff_body::run(c);

    c.checkpoint.path = scratch(fmt::format("bluff_body_{}.checkpoint", dfsi::methods::name(method)));
    fs::remove(c.checkpoint.path);
    c.checkpoint.seconds = 0;  // after every step
    struct Died {};
    CHECK_THROWS_AS(bluff_body::run(c,
                                    [](double t, const bluff_body::Result&) {
                                      if (t > 0.6) throw Died{};
                                    }),
                    Died);
    REQUIRE(fs::exists(c.checkpoint.path));
    int resumed_steps = 0;
    const auto resumed = bluff_body::run(c, [&](double, const bluff_body::Result&) { ++resumed_steps; });
    INFO(dfsi::methods::label(method));
    CHECK(resumed_steps == 15);  // the steps after the last checkpoint, at step 9 (t = 0.5625)
    CHECK(resumed.cd == Approx(straight.cd).epsilon(1e-12));
    CHECK(resumed.drift == Approx(straight.drift).epsilon(1e-12));
    CHECK_FALSE(fs::exists(c.checkpoint.path));  // removed at the end: the next run starts afresh

    bluff_body::Case other = c;  // a checkpoint of another case is not taken for this one
    other.cfl = 0.25;
    CHECK_THROWS_AS(bluff_body::run(c,
                                    [](double t, const bluff_body::Result&) {
                                      if (t > 0.6) throw Died{};
                                    }),
                    Died);
    CHECK_THROWS_WITH(bluff_body::run(other), Catch::Contains("CFL 0.5"));
    fs::remove(c.checkpoint.path);
  }
}
