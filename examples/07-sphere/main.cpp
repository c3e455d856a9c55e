// A fixed sphere in the 24 × 10 × 10 box of thesis section 3.2.1 (centre 6 D from the inflow,
// free stream on every boundary but the convective outflow): drag against (3-28) and Johnson &
// Patel (1999). The same template as the cylinder, instantiated in 3D.
//   usage: sphere [Re = 50] [cells per diameter = 8] [CFL = 0.4] [2p|1p|sim|sim-fresh] [end time = 30]
//          sphere study [end time = 30]     Re 10, 50, 100 × D/dx 5, 6, 8 × SPM 2P, 1P, as CSV
#include <cstdlib>
#include <string>

#include "../04-cylinder/bluff_body.hpp"

namespace {

using namespace dfsi;

bluff_body::Result drag(double re, int cells, double cfl, examples::Interface method, double end_time) {
  const auto c = bluff_body::sphere_case(re, cells, cfl, method, end_time);
  const auto r = bluff_body::run<3>(c);
  const double correlation = bluff_body::sphere_cd_correlation(re), jp = bluff_body::johnson_patel_cd(re);
  fmt::print("sphere Re {:g}, D/dx = {}, {}: C_D = {:.4f}; (3-28) {:.4f} ({:+.1f}%)", re, cells, examples::label(method), r.cd,
             correlation, 100 * (r.cd / correlation - 1));
  if (!std::isnan(r.cd_pressure)) fmt::print(" (pressure {:.4f}, viscous {:.4f})", r.cd_pressure, r.cd_viscous);
  if (jp > 0) fmt::print("; Johnson & Patel {:.4f} ({:+.1f}%)", jp, 100 * (r.cd / jp - 1));
  fmt::print("; {} steps in {:.0f} s\n", r.steps, r.wall_seconds);
  return r;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc > 1 && std::string(argv[1]) == "study") {
    const double end_time = argc > 2 ? std::atof(argv[2]) : 30;
    io::CsvWriter csv(io::results_dir() / "sphere_study.csv",
                      {"reynolds", "cells_per_diameter", "projections", "cd", "cd_correlation", "cd_johnson_patel",
                       "xi_over_dx", "wall_seconds"});
    for (double re : {10.0, 50.0, 100.0})
      for (int cells : {5, 6, 8})
        for (bool one : {false, true}) {
          const auto r = drag(re, cells, 0.4, one ? examples::Interface::Spm1P : examples::Interface::Spm2P, end_time);
          csv.row({re, double(cells), one ? 1.0 : 2.0, r.cd, bluff_body::sphere_cd_correlation(re), bluff_body::johnson_patel_cd(re),
                   r.xi_over_dx, r.wall_seconds});
        }
    fmt::print("CSV in {}\n", csv.path().string());
    return 0;
  }
  const double re = argc > 1 ? std::atof(argv[1]) : 50;
  const int cells = argc > 2 ? std::atoi(argv[2]) : 8;
  const double cfl = argc > 3 ? std::atof(argv[3]) : 0.4;
  const auto method = argc > 4 ? examples::parse_interface(argv[4]) : examples::Interface::Spm2P;
  drag(re, cells, cfl, method, argc > 5 ? std::atof(argv[5]) : 30);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
