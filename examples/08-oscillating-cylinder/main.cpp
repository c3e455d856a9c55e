// The in-line oscillating cylinder of Dütsch et al. (1998), Re 100, KC 5 (cases/oscillating_cylinder.hpp):
// writes C_D(t) as CSV and prints the last cycle's largest deviation from their in-line force and
// the spurious oscillation. The study over grids, CFL numbers and methods is
// benchmarks/oscillating_study.cpp.
//   oscillating_cylinder [--cells 16] [--cfl 0.1] [--cycles 4] [--method spm-2p]   (--help lists them)
#include <CLI/CLI.hpp>
#include <string>

#include "dfsi/cases/oscillating_cylinder.hpp"
#include "dfsi/io/command_line.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  CLI::App app{"The in-line oscillating cylinder of Dütsch et al. (1998), Re 100, KC 5"};
  oscillating_cylinder::Case c;
  std::string method = "spm-2p";
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::Range(2, 1024))->capture_default_str();
  app.add_option("--cfl", c.cfl, "U_max Δt / Δx")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--cycles", c.cycles, "oscillation cycles")->check(CLI::Range(1, 1000))->capture_default_str();
  dfsi::io::add_method(app, method);
  CLI11_PARSE(app, argc, argv);
  c.method = dfsi::methods::parse_method(method);

  const auto r = oscillating_cylinder::run(c);  // from rest, the cylinder oscillating
  const auto csv = oscillating_cylinder::write_history(c, r, dfsi::io::results_dir() / "oscillating_cylinder");
  fmt::print("{}\nC_D(t) in {}\n", oscillating_cylinder::summary(c, r), csv.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "oscillating_cylinder: {}\n", e.what());
  return 1;
}
