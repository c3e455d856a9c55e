#include <catch2/catch.hpp>

#include <filesystem>

#include "dfsi/dfsi.hpp"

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
    io::VtiWriter<2>(solver.grid()).add("velocity", solver.velocity()).write(dir / fmt::format("frame{:04d}.vti", frame), solver.time());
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
  CHECK(s.max_divergence() < 1e-10);
  CHECK(std::abs(s.boundary_outflux()) < 1e-14);
}
