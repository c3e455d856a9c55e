// 100 disks poured into a closed box of fluid (cases/disk_pile.hpp, SPM 2P, 8 cells per
// diameter) settle into a pile that comes to rest, its contacts holding: no overlap past 1% of
// a diameter at any time, and the kinetic energy decayed to a thousandth of its peak. About 6
// minutes on a free core (15 with the machine shared): `ctest -L study -R pile`.
#include <catch2/catch.hpp>

#include "dfsi/cases/disk_pile.hpp"

using namespace dfsi::cases;

TEST_CASE("100 disks poured into a box of fluid settle into a pile at rest, no overlap past 1% of a diameter", "[study]") {
  const disk_pile::Case c;
  const disk_pile::Result r = disk_pile::run(c);
  const disk_pile::Summary s = disk_pile::summarise(r);
  const disk_pile::Sample& end = r.samples.back();
  INFO("deepest overlap " << s.deepest << " of d, at the end " << end.deepest << "; kinetic energy " << s.end_energy
                          << " of a peak " << s.peak_energy << "; fastest " << end.fastest << ", top " << end.highest << "; "
                          << r.wall_seconds << " s");
  CHECK(end.t == Approx(c.end_time));
  CHECK(s.deepest < 0.01);
  CHECK(s.end_energy < 1e-3 * s.peak_energy);
  CHECK(end.fastest < 0.05);
  CHECK(end.highest < 10);  // 100 disks in a box 12 wide: eight or nine rows
}
