// A fixed sphere in the 24 × 10 × 10 box of thesis section 3.2.1 (centre 6 D from the inflow,
// free stream on every boundary but the convective outflow): drag against (3-28) and Johnson &
// Patel (1999). The same template as the cylinder, instantiated in 3D.
//   usage: sphere [Re = 50] [cells per diameter = 8] [CFL = 0.4] [2p|1p] [end time = 30]
#include <cstdlib>
#include <string>

#include "../04-cylinder/bluff_body.hpp"

int main(int argc, char** argv) try {
  bluff_body::Case c;
  c.reynolds = argc > 1 ? std::atof(argv[1]) : 50;
  c.cells_per_diameter = argc > 2 ? std::atoi(argv[2]) : 8;
  c.cfl = argc > 3 ? std::atof(argv[3]) : 0.4;
  c.one_projection = argc > 4 && std::string(argv[4]) == "1p";
  c.end_time = argc > 5 ? std::atof(argv[5]) : 30;
  c.upstream = 6;
  c.downstream = 18;
  c.half_height = 5;
  const auto r = bluff_body::run<3>(c);
  double johnson_patel = 0;
  for (const auto& row : dfsi::io::read_table(std::filesystem::path(DFSI_SOURCE_DIR) / "examples/07-sphere/johnson_patel_1999_sphere_cd.csv"))
    if (row[0] == c.reynolds) johnson_patel = row[1];
  const double correlation = bluff_body::sphere_cd_correlation(c.reynolds);
  fmt::print("sphere Re {:g}, D/dx = {}, SPM {}: C_D = {:.4f}; (3-28) {:.4f} ({:+.1f}%)", c.reynolds, c.cells_per_diameter,
             c.one_projection ? "1P" : "2P", r.cd, correlation, 100 * (r.cd / correlation - 1));
  if (johnson_patel > 0) fmt::print("; Johnson & Patel {:.4f} ({:+.1f}%)", johnson_patel, 100 * (r.cd / johnson_patel - 1));
  fmt::print("; {} steps in {:.0f} s\n", r.steps, r.wall_seconds);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
