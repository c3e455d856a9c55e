// Steady flow past a fixed cylinder with SPM (two projections or one) or SIM (hybridised or with
// fresh nodes alone): drag against Dennis & Chang (1970).
//   usage: cylinder [Re = 20] [cells per diameter = 16] [CFL = 0.5] [xi/dx, 0 = (3-29)] [2p|1p|sim|sim-fresh]
//                   [SIM's pressure ghost: extrapolated|neumann]
#include <cstdlib>
#include <string>

#include "bluff_body.hpp"

int main(int argc, char** argv) try {
  bluff_body::Case c;
  if (argc > 1) c.reynolds = std::atof(argv[1]);
  if (argc > 2) c.cells_per_diameter = std::atoi(argv[2]);
  if (argc > 3) c.cfl = std::atof(argv[3]);
  if (argc > 4) c.xi_over_dx = std::atof(argv[4]);
  if (argc > 5) c.method = examples::parse_interface(argv[5]);
  if (argc > 6) c.pressure_ghost = std::string(argv[6]) == "neumann" ? dfsi::sim::PressureGhost::Neumann : dfsi::sim::PressureGhost::Extrapolated;
  const auto r = bluff_body::run(c);
  const double ref = bluff_body::reference_cd(c.reynolds);
  fmt::print("cylinder Re {:g}, D/dx = {}, CFL {:g}, {}: C_D = {:.4f} (Dennis & Chang {:.3f}, {:+.1f}%), C_L = {:.1e}",
             c.reynolds, c.cells_per_diameter, c.cfl, examples::name(c.method), r.cd, ref, 100 * (r.cd / ref - 1), r.cl);
  if (std::isfinite(r.cd_pressure)) fmt::print(" (pressure {:.4f}, viscous {:.4f})", r.cd_pressure, r.cd_viscous);
  if (r.xi_over_dx > 0) fmt::print(", xi/dx = {:.3f}", r.xi_over_dx);
  fmt::print(", {} steps in {:.1f} s\n", r.steps, r.wall_seconds);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
