// Lid-driven cavity at Re = 1000 (or 100) on 128² cells: runs to a steady state, writes VTI
// frames for ParaView, the centreline profiles as CSV beside Ghia, Ghia & Shin (1982), and prints
// the largest deviation from their table.
//   lid_driven_cavity [--reynolds 1000] [--cells 128] [--output DIR]   (--help lists them)
#include <CLI/CLI.hpp>

#include "dfsi/cases/cavity.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  double reynolds = 1000;
  int n = 128;
  std::filesystem::path out = dfsi::io::results_dir() / "cavity";
  CLI::App app{"The lid-driven cavity against Ghia, Ghia & Shin (1982)"};
  app.add_option("--reynolds", reynolds, "Re = U L / ν: Ghia et al.'s table has 100 and 1000")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--cells", n, "cells on each side")->check(CLI::Range(8, 4096))->capture_default_str();
  app.add_option("--output", out, "the folder of the frames and profiles")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  auto solver = cavity::make_solver(n, reynolds);
  dfsi::io::VtiWriter<2> vti(solver.grid());
  auto write_frame = [&](const cavity::Solver& s, int frame) {
    vti.clear();
    vti.add("velocity", s.velocity()).add("pressure", s.pressure());
    vti.write(out / fmt::format("cavity_Re{:g}_{:04d}.vti", reynolds, frame), s.time());
  };
  cavity::run_to_steady(solver, 0.5, 150, 1e-5, write_frame, 5.0, false);
  const auto c = cavity::compare(solver, reynolds);
  {
    dfsi::io::CsvWriter u(out / fmt::format("cavity_Re{:g}_u_centreline.csv", reynolds), {"y", "u", "u_ghia"});
    for (std::size_t i = 0; i < c.reference.y.size(); ++i) u.row({c.reference.y[i], c.computed.u[i], c.reference.u[i]});
    dfsi::io::CsvWriter v(out / fmt::format("cavity_Re{:g}_v_centreline.csv", reynolds), {"x", "v", "v_ghia"});
    for (std::size_t i = 0; i < c.reference.x.size(); ++i) v.row({c.reference.x[i], c.computed.v[i], c.reference.v[i]});
    dfsi::io::CsvWriter profile(out / fmt::format("cavity_Re{:g}_profiles.csv", reynolds), {"s", "u_at_x_half", "v_at_y_half"});
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      profile.row({t, cavity::sample(solver, 0, dfsi::Vec<2>(0.5, t)), cavity::sample(solver, 1, dfsi::Vec<2>(t, 0.5))});
    }
  }
  fmt::print(
      "cavity Re {:g} on {}²: t = {:.1f} after {} steps; largest deviation from Ghia et al. "
      "(1982): u {:.4f}, v {:.4f} (of the lid velocity); output in {}\n",
      reynolds, n, solver.time(), solver.steps(), c.max_u_deviation, c.max_v_deviation, out.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "lid_driven_cavity: {}\n", e.what());
  return 1;
}
