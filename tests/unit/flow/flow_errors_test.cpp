#include <catch2/catch.hpp>

#include <filesystem>

#include "dfsi/dfsi.hpp"
#include "dfsi/diagnostics/mass.hpp"

using namespace dfsi;
namespace fs = std::filesystem;

namespace {
flow::FractionalStep<2> cavity(int n, double nu) {
  grid::Grid<2> g({n, n}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;
  bc.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(1, 0)));
  flow::FractionalStep<2> s(g, bc, nu);
  s.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
  return s;
}
}  // namespace

TEST_CASE("A diverging run stops at the step it diverged and keeps the last good output", "[flow][errors]") {
  auto s = cavity(16, 1e-4);
  const fs::path dir = fs::temp_directory_path() / "dfsi_blowup";
  fs::remove_all(dir);
  flow::RunOptions o;
  o.end_time = 50;
  o.dt_initial = 0.4;  // CFL ≈ 6.4 against the lid: far beyond what the scheme tolerates
  o.fixed_dt = true;
  o.cfl_limit = 50;
  o.output_interval = 0.4;
  o.quiet = true;
  int last_frame = -1;
  auto output = [&](const flow::FractionalStep<2>& solver, int frame) {
    io::VtiWriter<2>(solver.grid())
        .add("velocity", solver.velocity())
        .write(dir / fmt::format("frame{:04d}.vti", frame), solver.time());
    last_frame = frame;
  };
  try {
    flow::run<flow::FractionalStep<2>>(s, o, output);
    FAIL("the run should have diverged");
  } catch (const dfsi::Error& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK_THAT(what, Catch::Contains("at step") && Catch::Contains("last good output is kept"));
    CHECK((what.find("CFL") != std::string::npos || what.find("NaN") != std::string::npos));
  }
  REQUIRE(last_frame >= 0);
  const auto frame = io::read_vti(dir / fmt::format("frame{:04d}.vti", last_frame));
  for (double v : frame.arrays.at("velocity")) REQUIRE(std::isfinite(v));
}

TEST_CASE("The flow solver refuses bad parameters with a message", "[flow][errors]") {
  grid::Grid<2> g({8, 8}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;
  CHECK_THROWS_WITH(flow::FractionalStep<2>(g, bc, 0.0), Catch::Contains("viscosity must be positive"));
  grid::BoundaryConditions<2> bad;
  bad.set(0, 1, grid::BoundaryCondition<2>::periodic());
  CHECK_THROWS_WITH(flow::FractionalStep<2>(g, bad, 0.1), Catch::Contains("paired with a non-periodic"));
  auto s = cavity(8, 0.1);
  CHECK_THROWS_WITH(s.step(-1.0), Catch::Contains("time step must be positive"));
}

TEST_CASE("A lid-driven cavity keeps its face velocities divergence-free", "[flow]") {
  auto s = cavity(32, 0.01);
  for (int i = 0; i < 20; ++i) s.step(0.01);
  CHECK(diagnostics::max_divergence(s) < 1e-10);
  CHECK(std::abs(diagnostics::boundary_outflux(s)) < 1e-14);
}

TEST_CASE("Slip walls and a convective outflow carry a uniform stream unchanged", "[flow][boundary]") {
  grid::Grid<2> g({24, 8}, Vec<2>(0, 0), Vec<2>(3, 1));
  grid::BoundaryConditions<2> bc;
  bc.set(0, 0, grid::BoundaryCondition<2>::dirichlet([](const Vec<2>&, double) { return Vec<2>(1, 0); }));
  bc.set(0, 1, grid::BoundaryCondition<2>::convective_outflow());
  bc.set_axis(1, grid::BoundaryCondition<2>::slip());
  flow::FractionalStep<2> s(g, bc, 0.01);
  s.set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });
  for (int i = 0; i < 50; ++i) s.step(0.05);
  double deviation = 0;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    deviation = std::max({deviation, std::abs(s.velocity(0)(i, j, k) - 1), std::abs(s.velocity(1)(i, j, k))});
  });
  CHECK(deviation < 1e-12);
}

TEST_CASE("A time-dependent inflow is matched by the corrected convective outflow", "[flow][boundary]") {
  grid::Grid<2> g({32, 8}, Vec<2>(0, 0), Vec<2>(4, 1));
  grid::BoundaryConditions<2> bc;
  auto inflow = [](const Vec<2>& x, double t) { return Vec<2>((1 + 0.5 * std::sin(3 * t)) * 4 * x[1] * (1 - x[1]), 0); };
  bc.set(0, 0, grid::BoundaryCondition<2>::dirichlet(inflow));
  bc.set(0, 1, grid::BoundaryCondition<2>::convective_outflow());
  flow::FractionalStep<2> s(g, bc, 0.05);
  s.set_initial([&](const Vec<2>& x) { return inflow(x, 0); });
  for (int i = 0; i < 40; ++i) {
    s.step(0.02);
    REQUIRE(std::abs(diagnostics::boundary_outflux(s)) < 1e-14);
    REQUIRE(diagnostics::max_divergence(s) < 1e-10);
  }
  double outlet = 0;  // the outlet carries what enters: the mean outlet velocity follows the inflow
  for (int j = 0; j < 8; ++j) outlet += s.face_velocity()[0](32, j) / 8;
  CHECK(outlet == Approx((1 + 0.5 * std::sin(3 * s.time())) * 2.0 / 3).epsilon(0.01));
}

TEST_CASE("The 3D solver runs the same code: a cavity keeps divergence-free faces", "[flow]") {
  grid::Grid<3> g({12, 12, 12}, Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
  grid::BoundaryConditions<3> bc;
  bc.set(1, 1, grid::BoundaryCondition<3>::moving_wall(Vec<3>(1, 0, 0)));
  flow::FractionalStep<3> s(g, bc, 0.01);
  s.set_initial([](const Vec<3>&) { return Vec<3>(0, 0, 0); });
  for (int i = 0; i < 10; ++i) s.step(0.02);
  CHECK(diagnostics::max_divergence(s) < 1e-10);
  CHECK(s.velocity(0)(6, 11, 6) > 0.05);  // dragged along by the lid
}
