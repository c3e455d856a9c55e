// The settling disk (thesis section 4.2.4) with SPM 2P: strongly coupled with Aitken
// relaxation it follows Bergmann et al. (2014) and lands on the floor by the soft-sphere law,
// where it comes to rest; explicitly coupled it diverges. SPM 1P follows
// it too once its loads take the inner fluid's momentum rate (spm/one_projection.hpp).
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

TEST_CASE("The settling disk with SPM 1P follows Bergmann et al. (2014) as closely as 2P's first grids",
          "[validation][settling-disk]") {
  settling_disk::Case c;
  c.method = {dfsi::methods::Interface::Spm1P, true};  // the calibrated thickness
  const auto r = settling_disk::run(c);
  const auto d = settling_disk::compare(r);
  fmt::print("settling disk, SPM 1P calibrated: max |y - y_B| {:.4f} cm at t = {:.3f}, peak fall speed {:.2f} cm/s\n", d.max_dy,
             d.at, r.peak_fall_speed);
  CHECK(d.points > 40);
  CHECK(d.max_dy < 0.25);  // 0.46 cm when its loads carried the inner fluid's inertia
  CHECK(r.peak_fall_speed > 12.0);
  CHECK(r.peak_fall_speed < 15.0);
}

TEST_CASE("The settling disk diverges with explicit coupling", "[validation][settling-disk]") {
  settling_disk::Case c;
  c.coupling = dfsi::coupling::Method::Explicit;
  CHECK_THROWS_WITH(settling_disk::run(c), Catch::Contains("diverged"));  // the CFL limit, before it leaves the box
}
