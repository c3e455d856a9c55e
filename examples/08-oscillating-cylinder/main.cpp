// The in-line oscillating cylinder (oscillating_cylinder.hpp): writes C_D(t) as CSV and prints
// the last cycle's largest deviation from Dütsch et al. (1998) and the spurious oscillation.
//   usage: oscillating_cylinder [cells per diameter = 16] [CFL = 0.1] [cycles = 4] [2p|1p|sim|sim-fresh] [xi/dx, 0 = (3-29)]
#include <cstdlib>
#include <string>

#include "oscillating_cylinder.hpp"

int main(int argc, char** argv) try {
  using namespace oscillating_cylinder;
  Case c;
  if (argc > 1) c.cells_per_diameter = std::atoi(argv[1]);
  if (argc > 2) c.cfl = std::atof(argv[2]);
  if (argc > 3) c.cycles = std::atoi(argv[3]);
  if (argc > 4) c.method = examples::parse_interface(argv[4]);
  if (argc > 5) c.xi_over_dx = std::atof(argv[5]);
  const Result r = run(c);
  const auto out = io::results_dir() / "oscillating_cylinder";
  io::CsvWriter csv(out / fmt::format("oscillating_cylinder_{}_dx{}_cfl{:g}_xi{:g}.csv", examples::name(c.method),
                                      c.cells_per_diameter, c.cfl, c.xi_over_dx),
                    {"t", "phase", "cd"});
  for (const auto& [t, phase, cd] : r.history) csv.row({t, phase, cd});
  const bool sharp = c.method == examples::Interface::Sim || c.method == examples::Interface::SimFreshOnly;
  fmt::print("oscillating cylinder {}, D/dx = {}, CFL {:g}{}: last cycle max |C_D - C_D,Dutsch| = {:.3f} over {} points "
             "(C_D range ±3.3), spurious oscillation RMS {:.4f}; {:.0f} s\n",
             examples::label(c.method), c.cells_per_diameter, c.cfl,
             sharp ? std::string() : fmt::format(", xi/dx {}", c.xi_over_dx > 0 ? fmt::format("{:g}", c.xi_over_dx) : "(3-29)"),
             r.max_deviation, r.reference_points, r.spurious_rms, r.wall_seconds);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
