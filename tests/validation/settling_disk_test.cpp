// The settling disk (thesis section 4.2.4) with SPM 2P: strongly coupled with Aitken
// relaxation it follows Bergmann et al. (2014) and lands on the floor by the soft-sphere law,
// where it comes to rest; explicitly coupled too, its density ratio 1.5 above 2P's explicit
// limit (0.36, examples/09), once the step also keeps the fluid's CFL number in bounds. SPM 1P, with its loads' inner
// momentum rate and its penalty η = 3 (spm/one_projection.hpp), follows it more closely than
// 2P on the same grid. By SIM, explicitly coupled, it lands with its contact two cells off the
// floor and rests there.
#include <catch2/catch.hpp>

#include "dfsi/cases/settling_disk.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

TEST_CASE("The settling disk with Aitken coupling follows Bergmann et al. (2014) and rests on the floor",
          "[validation][settling-disk]") {
  settling_disk::Case c;
  c.lands = true;
  const auto r = settling_disk::run(c);
  const auto d = settling_disk::compare(r);
  dfsi::io::CsvWriter csv(dfsi::io::results_dir() / "settling_disk_spm2p.csv",
                          {"cells_per_diameter", "max_dy_cm", "at_t", "peak_fall_speed", "peak_reynolds", "mean_subiterations",
                           "wall_seconds"});
  csv.row({double(c.cells_per_diameter), d.max_dy, d.at, r.peak_fall_speed, r.peak_fall_speed * 25, r.mean_subiterations,
           r.wall_seconds});
  fmt::print("settling disk: max |y - y_B| {:.4f} cm at t = {:.3f}, peak fall speed {:.2f} cm/s, {:.1f} sub-iterations\n",
             d.max_dy, d.at, r.peak_fall_speed, r.mean_subiterations);
  CHECK(d.points > 40);
  CHECK(d.max_dy < 0.25);           // of a 3.7 cm fall
  CHECK(r.peak_fall_speed > 12.0);  // Bergmann's curve: 13.5-14.2 cm/s
  CHECK(r.peak_fall_speed < 15.0);
  // it lands, rebounds less than it fell, and rests on the floor, overlapping it by less than
  // 1% of its diameter, 2% while landing (Bergmann's disk rests 0.087 cm above it, held by their repulsion range)
  double lowest = 1e9, rebound = 0;
  for (const auto& s : r.trajectory) {
    lowest = std::min(lowest, s.y - settling_disk::diameter / 2);
    if (lowest < 0.01) rebound = std::max(rebound, s.vy);
  }
  const auto& end = r.trajectory.back();
  INFO("lowest gap " << lowest << " cm, rebound " << rebound << " cm/s, at the end gap " << end.y - settling_disk::diameter / 2
                     << " cm moving at " << end.vy << " cm/s");
  CHECK(end.t > 0.499);
  CHECK(rebound > 0);
  CHECK(rebound < 0.7 * r.peak_fall_speed);
  CHECK(lowest > -0.02 * settling_disk::diameter);
  CHECK(std::abs(end.y - settling_disk::diameter / 2) < 0.01 * settling_disk::diameter);
  CHECK(std::abs(end.vy) < 0.01);
}

TEST_CASE("The settling disk with SPM 1P follows Bergmann et al. (2014) more closely than 2P on 16 cells",
          "[validation][settling-disk]") {
  settling_disk::Case c;                               // 16 cells per diameter
  c.method = {dfsi::methods::Interface::Spm1P, true};  // the calibrated thickness
  const auto r = settling_disk::run(c);
  const auto d = settling_disk::compare(r);
  c.method = {dfsi::methods::Interface::Spm2P, true};
  const auto two = settling_disk::compare(settling_disk::run(c));
  fmt::print(
      "settling disk, calibrated: SPM 1P max |y - y_B| {:.4f} cm at t = {:.3f}, peak fall speed {:.2f} cm/s; 2P {:.4f} cm\n",
      d.max_dy, d.at, r.peak_fall_speed, two.max_dy);
  CHECK(d.points > 40);
  CHECK(d.max_dy < 0.20);  // 0.110 measured; 0.22 with the thesis's η = 1, 0.46 when its loads carried the inner fluid's inertia
  CHECK(d.max_dy <= two.max_dy);  // 0.135
  CHECK(r.peak_fall_speed > 12.0);
  CHECK(r.peak_fall_speed < 15.0);
}

TEST_CASE("The settling disk runs with explicit coupling", "[validation][settling-disk]") {
  settling_disk::Case c;
  c.coupling = dfsi::coupling::Method::Explicit;
  c.lands = true;
  const auto r = settling_disk::run(c);
  const auto d = settling_disk::compare(r);
  fmt::print("settling disk, explicit: max |y - y_B| {:.4f} cm at t = {:.3f}\n", d.max_dy, d.at);
  CHECK(r.trajectory.back().t > 0.499);
  // 0.090 cm measured; with the step set by the disk's speed alone the fluid's CFL number ran
  // away, past 5 at t = 0.124 s
  CHECK(d.max_dy < 0.15);
}

TEST_CASE("The settling disk lands and rests by SIM, two cells off the floor", "[validation][settling-disk]") {
  settling_disk::Case c;  // 16 cells per diameter
  c.method = {dfsi::methods::Interface::Sim};
  c.coupling = dfsi::coupling::Method::Explicit;  // strongly coupled, SIM's contact gains energy (docs/collision.md)
  c.lands = true;
  const auto r = settling_disk::run(c);
  const auto d = settling_disk::compare(r);
  const double h = settling_disk::diameter / c.cells_per_diameter;
  double lowest = 1e9, rebound = 0;
  for (const auto& s : r.trajectory) {
    lowest = std::min(lowest, s.y - settling_disk::diameter / 2);
    if (lowest < 3 * h) rebound = std::max(rebound, s.vy);
  }
  const auto& end = r.trajectory.back();
  fmt::print(
      "settling disk, SIM: max |y - y_B| {:.4f} cm over the fall, peak {:.2f} cm/s, lowest gap {:.2f} cells, rebound {:.2f} "
      "cm/s, at the end {:.2f} cells off the floor at {:.1e} cm/s\n",
      d.max_dy, r.peak_fall_speed, lowest / h, rebound, (end.y - settling_disk::diameter / 2) / h, end.vy);
  CHECK(end.t > 0.499);   // it used to become NaN as the film closed, at t = 0.332
  CHECK(d.max_dy < 0.3);  // 0.0158 measured
  CHECK(r.peak_fall_speed > 12.0);
  CHECK(r.peak_fall_speed < 15.5);  // 13.72
  // the contact begins two cells off the floor (SIM's clouds need them): it rebounds, less than
  // it fell, and rests there
  CHECK(lowest > 1.5 * h);  // 1.87
  CHECK(rebound > 0);       // 5.40
  CHECK(rebound < 0.5 * r.peak_fall_speed);
  CHECK(std::abs(end.y - settling_disk::diameter / 2 - 2 * h) < 0.25 * h);  // 1.99 cells
  CHECK(std::abs(end.vy) < 0.01);
}
