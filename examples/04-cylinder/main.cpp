// Steady flow past a fixed cylinder with SPM (two projections): drag against Dennis & Chang
// (1970).   usage: cylinder [Re = 20] [cells per diameter = 16] [CFL = 0.5] [xi/dx, 0 = (3-29)]
#include <cstdlib>
#include <string>

#include "bluff_body.hpp"

int main(int argc, char** argv) try {
  bluff_body::Case c;
  if (argc > 1) c.reynolds = std::atof(argv[1]);
  if (argc > 2) c.cells_per_diameter = std::atoi(argv[2]);
  if (argc > 3) c.cfl = std::atof(argv[3]);
  if (argc > 4) c.xi_over_dx = std::atof(argv[4]);
  if (argc > 5) c.one_projection = std::string(argv[5]) == "1p";
  const auto r = bluff_body::run(c);
  const double ref = bluff_body::reference_cd(c.reynolds);
  fmt::print("cylinder Re {:g}, D/dx = {}, CFL {:g}, xi/dx = {:.3f}: C_D = {:.4f} (Dennis & Chang {:.3f}, {:+.1f}%), "
             "C_L = {:.1e}, {} steps in {:.1f} s\n",
             c.reynolds, c.cells_per_diameter, c.cfl, r.xi_over_dx, r.cd, ref, 100 * (r.cd / ref - 1), r.cl, r.steps,
             r.wall_seconds);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
