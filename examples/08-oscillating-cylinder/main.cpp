// The in-line oscillating cylinder (oscillating_cylinder.hpp): writes C_D(t) as CSV and prints
// the last cycle's largest deviation from Dütsch et al. (1998) and the spurious oscillation.
//   usage: oscillating_cylinder [cells per diameter = 16] [CFL = 0.1] [cycles = 4] [2p|1p|sim|sim-fresh] [xi/dx, 0 = (3-29)]
//          oscillating_cylinder study <cells, e.g. 16,24,32> <CFLs, e.g. 0.1,0.2,0.4,0.8> <methods, e.g. 2p,sim-fresh,sim>
//                               [cycles = 4] [checkpoint minutes = 0: none]: every combination (Figures
//                               3-18/3-19), one CSV row each; with checkpoints (results/checkpoints/)
//                               a run that dies goes on from its last one when the study is run again
#include <cstdlib>
#include <string>

#include "command_line.hpp"
#include "oscillating_cylinder.hpp"

namespace {

using namespace oscillating_cylinder;

void write_history(const Case& c, const Result& r) {
  io::CsvWriter csv(io::results_dir() / "oscillating_cylinder" /
                        fmt::format("oscillating_cylinder_{}_dx{}_cfl{:g}_xi{:g}.csv", examples::command_name(c.method),
                                    c.cells_per_diameter, c.cfl, c.xi_over_dx),
                    {"t", "phase", "cd"});
  for (const auto& [t, phase, cd] : r.history) csv.row({t, phase, cd});
}

void print(const Case& c, const Result& r) {
  fmt::print(
      "oscillating cylinder {}, D/dx = {}, CFL {:g}{}: last cycle max |C_D - C_D,Dutsch| = {:.3f} over {} points "
      "(C_D range ±3.3), spurious oscillation RMS {:.4f}; {:.0f} s\n",
      examples::label(c.method), c.cells_per_diameter, c.cfl,
      examples::is_sim(c.method) ? std::string()
                                 : fmt::format(", xi/dx {}", c.xi_over_dx > 0 ? fmt::format("{:g}", c.xi_over_dx) : "(3-29)"),
      r.max_deviation, r.reference_points, r.spurious_rms, r.wall_seconds);
}

int study(int argc, char** argv) {
  if (argc < 5) fail("oscillating_cylinder study <cells,...> <CFL,...> <method,...> [cycles] [checkpoint minutes]");
  Case c;
  if (argc > 5) c.cycles = std::atoi(argv[5]);
  const double checkpoint_minutes = argc > 6 ? std::atof(argv[6]) : 0;
  if (!(checkpoint_minutes >= 0)) fail("oscillating_cylinder study: the checkpoint interval is minutes >= 0, not '{}'", argv[6]);
  c.checkpoint_seconds = 60 * checkpoint_minutes;
  io::CsvWriter csv(io::results_dir() / "oscillating_cylinder" / "oscillating_study.csv",
                    {"cells_per_diameter", "cfl", "method", "cycles", "max_deviation", "spurious_rms", "wall_seconds"}, true);
  for (const auto& cells : examples::split(argv[2]))
    for (const auto& cfl : examples::split(argv[3]))
      for (const auto& method : examples::split(argv[4])) {
        c.cells_per_diameter = std::stoi(cells);
        c.cfl = std::stod(cfl);
        c.method = examples::parse_interface(method);
        if (checkpoint_minutes > 0)
          c.checkpoint = io::results_dir() / "checkpoints" /
                         fmt::format("oscillating_cylinder_{}_dx{}_cfl{:g}_cycles{}.checkpoint", examples::command_name(c.method),
                                     c.cells_per_diameter, c.cfl, c.cycles);
        try {
          const Result r = run(c);
          write_history(c, r);
          print(c, r);
          csv.row({double(c.cells_per_diameter), c.cfl, double(int(c.method)), double(c.cycles), r.max_deviation, r.spurious_rms,
                   r.wall_seconds});
        } catch (const Error& e) {  // a run that fails is a result of the study, not its end
          fmt::print("oscillating cylinder {}, D/dx = {}, CFL {:g}: failed: {}\n", examples::label(c.method),
                     c.cells_per_diameter, c.cfl, e.what());
          csv.row({double(c.cells_per_diameter), c.cfl, double(int(c.method)), double(c.cycles), NAN, NAN, NAN});
        }
      }
  fmt::print("CSV in {} (appended; method 0 2P, 1 1P, 2 SIM, 3 SIM fresh only)\n", csv.path().string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc > 1 && std::string(argv[1]) == "study") return study(argc, argv);
  Case c;
  if (argc > 1) c.cells_per_diameter = std::atoi(argv[1]);
  if (argc > 2) c.cfl = std::atof(argv[2]);
  if (argc > 3) c.cycles = std::atoi(argv[3]);
  if (argc > 4) c.method = examples::parse_interface(argv[4]);
  if (argc > 5) c.xi_over_dx = std::atof(argv[5]);
  const Result r = run(c);
  write_history(c, r);
  print(c, r);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
