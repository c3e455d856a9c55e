// A fixed sphere in the 24 × 10 × 10 box of thesis section 3.2.1 (centre 6 D from the inflow,
// free stream on every boundary but the convective outflow): drag against (3-28) and Johnson &
// Patel (1999). The same case as the cylinder's (cases/bluff_body.hpp), in 3D. Its studies over
// Reynolds numbers, grids and methods are benchmarks/sphere_studies.cpp.
//   sphere [--reynolds 50] [--cells 8] [--cfl 0.4] [--forcing-cfl 0] [--method spm-2p] [--end 30] [--hybrid 0.5]
//   (--help lists them)
#include <CLI/CLI.hpp>
#include <string>

#include "dfsi/cases/bluff_body.hpp"
#include "dfsi/io/command_line.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  CLI::App app{"A fixed sphere in a uniform stream: drag against (3-28) and Johnson & Patel (1999)"};
  double reynolds = 50, cfl = 0.4, forcing_cfl = 0, end_time = 30;
  int cells = 8;
  std::string method = "spm-2p";
  double hybrid = dfsi::sim::GhostFluid<3>::Options{}.hybrid_cells_a_step;
  app.add_option("--reynolds", reynolds, "Re = U D / ν")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--cells", cells, "cells per diameter")->check(CLI::Range(2, 1024))->capture_default_str();
  app.add_option("--cfl", cfl, "U Δt / Δx")->check(CLI::PositiveNumber)->capture_default_str();
  dfsi::io::add_forcing_cfl(app, forcing_cfl);
  dfsi::io::add_method(app, method);
  app.add_option("--end", end_time, "the end time in D / U")->check(CLI::PositiveNumber)->capture_default_str();
  dfsi::io::add_hybrid_blend(app, hybrid);
  auto loads = dfsi::sim::Parameters<3>{}.loads;
  dfsi::io::add_sim_loads(app, loads);
  CLI11_PARSE(app, argc, argv);

  // The case: the sphere of section 3.2.1 with the method asked for.
  auto c = bluff_body::sphere_case(reynolds, cells, cfl, dfsi::methods::parse_method(method), end_time);
  c.hybrid_cells_a_step = hybrid;
  c.sim_loads = loads;
  c.forcing_cfl = forcing_cfl;
  // Run it to a steady state, and compare with the references.
  const auto r = bluff_body::run<3>(c);
  fmt::print("{}\n", bluff_body::sphere_summary(c, r));
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "sphere: {}\n", e.what());
  return 1;
}
