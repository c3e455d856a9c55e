// The settling disk of Glowinski et al. (2001): writes VTI frames, the trajectory as CSV, and
// prints the largest deviation of its height from Bergmann et al. (2014).
//   usage: settling_disk [cells per diameter = 16] [aitken|quasi-newton|constant|explicit] [output folder]
//   [2p|1p|sim|sim-fresh|2p-cal|1p-cal|2p-xi<ξ/Δx>] [1P penalty η = 1]
//                        [ξ as a multiple of (3-29); default 1 for 2P, 1.3 for 1P] [CFL of the disk = 0.5]
#include <cstdlib>
#include <cstring>

#include "settling_disk.hpp"

int main(int argc, char** argv) try {
  settling_disk::Case c;
  if (argc > 1) c.cells_per_diameter = std::atoi(argv[1]);
  if (argc > 2) c.method = dfsi::coupling::parse_method(argv[2]);
  const examples::Method method = argc > 4 ? examples::parse_method(argv[4]) : examples::Method{};
  c.interface = method.interface;
  c.calibrated = method.calibrated;
  c.xi_over_dx = method.xi_over_dx;
  if (argc > 5) c.penalty = std::atof(argv[5]);
  if (argc > 6) c.thickness_factor = std::atof(argv[6]);
  if (argc > 7) c.cfl = std::atof(argv[7]);
  const std::filesystem::path out = argc > 3 ? std::filesystem::path(argv[3]) : dfsi::io::results_dir() / "settling_disk";
  std::unique_ptr<dfsi::io::VtiWriter<2>> vti;
  auto frame = [&](const dfsi::flow::FractionalStep<2>& flow, int n) {
    if (!vti) vti = std::make_unique<dfsi::io::VtiWriter<2>>(flow.grid());
    vti->clear();
    vti->add("velocity", flow.velocity()).add("pressure", flow.pressure());
    vti->write(out / fmt::format("settling_disk_{:04d}.vti", n), flow.time());
  };
  const auto r = settling_disk::run(c, frame);
  {
    dfsi::io::CsvWriter csv(out / "settling_disk_trajectory.csv", {"t", "x", "y", "vx", "vy"});
    for (const auto& s : r.trajectory) csv.row({s.t, s.x, s.y, s.vx, s.vy});
  }
  const auto d = settling_disk::compare(r);
  fmt::print(
      "settling disk, {}, d/dx = {}: reached y = {:.3f} at t = {:.4f} s; peak fall speed {:.2f} cm/s "
      "(Re = {:.0f}); {:.1f} sub-iterations per step; largest |y - y_Bergmann| = {:.4f} cm at t = {:.3f} s "
      "over {} reference points; {:.0f} s; output in {}\n",
      examples::label(method), c.cells_per_diameter, r.trajectory.back().y, r.trajectory.back().t, r.peak_fall_speed,
      r.peak_fall_speed * settling_disk::diameter / settling_disk::nu, r.mean_subiterations, d.max_dy, d.at, d.points,
      r.wall_seconds, out.string());
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
