// Channel flow with convective outflow: a plug inflow at Re = 100 (based on the channel width
// and mean velocity) develops into Poiseuille flow; the outflow lets it leave undisturbed.
// Writes VTI frames and the outlet profile against the fully developed one.
//   usage: channel [cells across] [length]
#include <cstdlib>

#include "channel.hpp"
#include "dfsi/diagnostics/mass.hpp"

int main(int argc, char** argv) try {
  const int ny = argc > 1 ? std::atoi(argv[1]) : 32;
  const double length = argc > 2 ? std::atof(argv[2]) : 8.0, nu = 0.01;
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
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
