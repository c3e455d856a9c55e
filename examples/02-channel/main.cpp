// Channel flow with convective outflow: a plug inflow at Re = 100 (based on the channel width
// and mean velocity) develops into Poiseuille flow; the outflow lets it leave undisturbed.
// Writes VTI frames and the outlet profile against the fully developed one.
//   channel [--cells 32] [--length 8]   (--help lists them)
#include <CLI/CLI.hpp>

#include "dfsi/cases/channel.hpp"
#include "dfsi/diagnostics/mass.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  int ny = 32;
  double length = 8.0;
  const double nu = 0.01;
  CLI::App app{"A plug inflow developing into Poiseuille flow, leaving through a convective outflow"};
  app.add_option("--cells", ny, "cells across the channel")->check(CLI::Range(4, 4096))->capture_default_str();
  app.add_option("--length", length, "the channel's length in widths")->check(CLI::PositiveNumber)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  auto solver = channel::make_solver(length, ny, nu, [](double) { return 1.0; });
  solver.set_initial([](const dfsi::Vec<2>&) { return dfsi::Vec<2>(1, 0); });
  const auto out = dfsi::io::results_dir() / "channel";
  dfsi::flow::RunOptions o;
  o.end_time = 3 * length;
  o.cfl = 0.5;
  o.output_interval = length / 4;
  dfsi::io::VtiWriter<2> vti(solver.grid());
  dfsi::flow::run<channel::Solver>(solver, o, [&](const channel::Solver& s, int frame) {
    vti.clear();
    vti.add("velocity", s.velocity()).add("pressure", s.pressure());
    vti.write(out / fmt::format("channel_{:04d}.vti", frame), s.time());
  });
  const auto developed = channel::discrete_poiseuille(ny);
  dfsi::io::CsvWriter csv(out / "channel_outlet_profile.csv", {"y", "u_outlet", "u_developed"});
  double deviation = 0;
  const int i = solver.grid().cells(0) - 1;
  for (int j = 0; j < ny; ++j) {
    csv.row({(j + 0.5) / ny, solver.velocity(0)(i, j), developed[j]});
    deviation = std::max(deviation, std::abs(solver.velocity(0)(i, j) - developed[j]));
  }
  fmt::print(
      "channel {}×{}: t = {:.1f}, outlet profile within {:.2e} of developed Poiseuille flow, "
      "net boundary flux {:.1e}, max |div U| {:.1e}\n",
      solver.grid().cells(0), ny, solver.time(), deviation, dfsi::diagnostics::boundary_outflux(solver),
      dfsi::diagnostics::max_divergence(solver));
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "channel: {}\n", e.what());
  return 1;
}
