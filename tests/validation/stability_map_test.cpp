// The stability map of the free disk in a channel (examples/09), for the two combinations at its
// ends: one projection with Aitken relaxation runs to far lighter disks than two projections
// with explicit coupling, and both run a heavy disk.
#include <catch2/catch.hpp>

#include "09-disk-in-channel/disk_in_channel.hpp"

TEST_CASE("Stability map: 1P with Aitken runs to a density ratio below 0.1, 2P explicit stops above 0.2", "[validation][stability]") {
  dfsi::io::CsvWriter runs(dfsi::io::results_dir() / "stability_map_test_runs.csv",
                           {"coupling", "form", "density_ratio", "stable", "failed_at", "mean_subiterations", "wall_seconds"});
  const auto aitken = disk_in_channel::bisect(dfsi::coupling::Method::Aitken, true, 8, 3, runs);
  const auto explicit_2p = disk_in_channel::bisect(dfsi::coupling::Method::Explicit, false, 8, 3, runs);
  fmt::print("1P Aitken runs at {:.4g}, fails at {:.4g}; 2P explicit runs at {:.4g}, fails at {:.4g}\n", aitken.stable,
             aitken.unstable, explicit_2p.stable, explicit_2p.unstable);
  CHECK(aitken.stable > 0);         // runs at ρs/ρf = 10
  CHECK(explicit_2p.stable > 0);
  CHECK(aitken.stable < 0.1);       // measured 0.038
  CHECK(explicit_2p.unstable > 0.2);  // measured 0.33
  CHECK(aitken.stable < explicit_2p.unstable);
}
