// The stability map of the free disk in a channel (examples/09), for the two combinations at its
// ends: one projection with quasi-Newton sub-iterations runs to far lighter disks than two
// projections with explicit coupling, and both run a heavy disk.
#include <catch2/catch.hpp>

#include "09-disk-in-channel/disk_in_channel.hpp"

TEST_CASE("Stability map: 1P with quasi-Newton runs below the thesis density ratio 0.009, 2P explicit stops above 0.2", "[validation][stability]") {
  dfsi::io::CsvWriter runs(dfsi::io::results_dir() / "stability_map_test_runs.csv",
                           {"coupling", "form", "density_ratio", "stable", "failed_at", "mean_subiterations", "wall_seconds"});
  const auto quasi_newton = disk_in_channel::bisect(dfsi::coupling::Method::QuasiNewton, true, 8, 3, runs);
  const auto explicit_2p = disk_in_channel::bisect(dfsi::coupling::Method::Explicit, false, 8, 3, runs);
  fmt::print("1P quasi-Newton runs at {:.4g}, fails at {:.4g}; 2P explicit runs at {:.4g}, fails at {:.4g}\n", quasi_newton.stable,
             quasi_newton.unstable, explicit_2p.stable, explicit_2p.unstable);
  CHECK(quasi_newton.stable > 0);   // runs at ρs/ρf = 10
  CHECK(explicit_2p.stable > 0);
  CHECK(quasi_newton.stable < 0.009);  // measured 0.0057; the thesis's SPM: 0.009
  CHECK(explicit_2p.unstable > 0.2);  // measured 0.33
  CHECK(quasi_newton.stable < explicit_2p.unstable);
}
