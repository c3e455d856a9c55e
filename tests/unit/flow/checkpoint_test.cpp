#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "04-cylinder/bluff_body.hpp"
#include "dfsi/dfsi.hpp"
#include "support/scratch.hpp"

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
  io::write_atomically(path, [&](std::ostream& out) {
    io::CheckpointWriter w(out);
    s.checkpoint(w);
    w.finish();
  }, true);
}

double largest_difference(const grid::Field<2>& a, const grid::Field<2>& b) {
  double worst = 0;
  for_each_cell(a.box(), [&](int i, int j, int k) { worst = std::max(worst, std::abs(a(i, j, k) - b(i, j, k))); });
  return worst;
}

}  // namespace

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
  for (const auto method : {examples::Interface::Spm2P, examples::Interface::Sim}) {
    bluff_body::Case c;
    c.reynolds = 20;
    c.cells_per_diameter = 8;
    c.upstream = 2;
    c.downstream = 4;
    c.half_height = 2;
    c.method = method;
    c.end_time = 1.5;  // 24 steps at CFL 0.5, and a drift over the last 16
    const auto straight = bluff_body::run(c);

    c.checkpoint = scratch(fmt::format("bluff_body_{}.checkpoint", examples::name(method)));
    fs::remove(c.checkpoint);
    c.checkpoint_seconds = 0;  // after every step
    struct Died {};
    CHECK_THROWS_AS(bluff_body::run(c, [](double t, const bluff_body::Result&) {
                      if (t > 0.6) throw Died{};
                    }),
                    Died);
    REQUIRE(fs::exists(c.checkpoint));
    int resumed_steps = 0;
    const auto resumed = bluff_body::run(c, [&](double, const bluff_body::Result&) { ++resumed_steps; });
    INFO(examples::label(method));
    CHECK(resumed_steps == 15);  // the steps after the last checkpoint, at step 9 (t = 0.5625)
    CHECK(resumed.cd == Approx(straight.cd).epsilon(1e-12));
    CHECK(resumed.drift == Approx(straight.drift).epsilon(1e-12));
    CHECK_FALSE(fs::exists(c.checkpoint));  // removed at the end: the next run starts afresh

    bluff_body::Case other = c;  // a checkpoint of another case is not taken for this one
    other.cfl = 0.25;
    CHECK_THROWS_AS(bluff_body::run(c, [](double t, const bluff_body::Result&) {
                      if (t > 0.6) throw Died{};
                    }),
                    Died);
    CHECK_THROWS_WITH(bluff_body::run(other), Catch::Contains("CFL 0.5"));
    fs::remove(c.checkpoint);
  }
}
