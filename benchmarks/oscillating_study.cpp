// The in-line oscillating cylinder (cases/oscillating_cylinder.hpp) over grids, CFL numbers and
// methods (thesis Figures 3-18/3-19): every combination, its C_D(t) as CSV and one row of
// results/oscillating_cylinder/oscillating_study.csv each; with checkpoints (results/checkpoints/)
// a run that dies goes on from its last one when the study is run again.
//   oscillating_study --cells 16,24,32 --cfl 0.1,0.2,0.4,0.8 --methods spm-2p,sim-fresh,sim [--cycles 4]
//                     [--checkpoint-minutes 0: none]
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dfsi/cases/oscillating_cylinder.hpp"
#include "dfsi/io/command_line.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  using namespace dfsi;
  CLI::App app{"The oscillating cylinder over grids, CFL numbers and methods"};
  std::vector<int> cells{16};
  std::vector<double> cfls{0.1};
  std::vector<std::string> method_names{"spm-2p", "sim"};
  oscillating_cylinder::Case c;
  double checkpoint_minutes = 0;
  app.add_option("--cells", cells, "cells per diameter, a list")
      ->delimiter(',')
      ->check(CLI::Range(2, 1024))
      ->capture_default_str();
  app.add_option("--cfl", cfls, "CFL numbers, a list")->delimiter(',')->check(CLI::PositiveNumber)->capture_default_str();
  io::add_methods(app, method_names);
  app.add_option("--cycles", c.cycles, "oscillation cycles")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--checkpoint-minutes", checkpoint_minutes, "checkpoints every so many minutes (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  c.checkpoint.seconds = 60 * checkpoint_minutes;
  const auto folder = io::results_dir() / "oscillating_cylinder";
  io::CsvWriter csv(folder / "oscillating_study.csv",
                    {"cells_per_diameter", "cfl", "method", "cycles", "max_deviation", "spurious_rms", "wall_seconds"}, true);
  for (const int n : cells)
    for (const double cfl : cfls)
      for (const auto& name : method_names) {
        c.cells_per_diameter = n;
        c.cfl = cfl;
        c.method = methods::parse_method(name);
        if (checkpoint_minutes > 0)
          c.checkpoint.path = io::results_dir() / "checkpoints" /
                              fmt::format("oscillating_cylinder_{}_dx{}_cfl{:g}_cycles{}.checkpoint", methods::name(c.method),
                                          c.cells_per_diameter, c.cfl, c.cycles);
        const auto row = [&](double deviation, double rms, double seconds) {
          csv.row(std::vector<std::string>{std::to_string(n), fmt::format("{:g}", cfl), methods::name(c.method),
                                           std::to_string(c.cycles), fmt::format("{:.6g}", deviation), fmt::format("{:.6g}", rms),
                                           fmt::format("{:.1f}", seconds)});
        };
        try {
          const auto r = oscillating_cylinder::run(c);
          oscillating_cylinder::write_history(c, r, folder);
          fmt::print("{}\n", oscillating_cylinder::summary(c, r));
          row(r.max_deviation, r.spurious_rms, r.wall_seconds);
        } catch (const io::CheckpointError&) {  // a refused checkpoint would be refused on every rerun
          throw;
        } catch (const Error& e) {  // a run that fails is a result of the study, not its end
          fmt::print("oscillating cylinder {}, D/dx = {}, CFL {:g}: failed: {}\n", methods::label(c.method), n, cfl, e.what());
          row(NAN, NAN, NAN);
        }
      }
  fmt::print("CSV in {} (appended)\n", csv.path().string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "oscillating_study: {}\n", e.what());
  return 1;
}
