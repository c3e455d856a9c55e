// The stability map of the free disk in a channel (examples/09) at its ends: one projection with
// the loads' damping runs the lightest disk the map tries (1e-6) with Aitken (with quasi-Newton
// too on this grid, but that limit is not monotone in ρs/ρf and flips with FFTW's plans); without it
// (the thesis's scheme) it fails above 1e-3 but still runs far lighter disks than two projections
// with explicit coupling; all run a heavy disk.
#include <catch2/catch.hpp>

#include "dfsi/cases/disk_in_channel.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

TEST_CASE("Stability map: 1P runs to 1e-6, 1P lagged stops above 1e-3, 2P explicit above 0.2", "[validation][stability]") {
  using disk_in_channel::Form;
  dfsi::io::CsvWriter runs(dfsi::io::results_dir() / "stability_map_test_runs.csv",
                           {"coupling", "form", "density_ratio", "stable", "failed_at", "mean_subiterations", "wall_seconds"});
  const auto damped = disk_in_channel::bisect(dfsi::coupling::Method::Aitken, Form::OneProjection, 8, 3, runs);
  const auto lagged = disk_in_channel::bisect(dfsi::coupling::Method::QuasiNewton, Form::OneProjectionLagged, 8, 3, runs);
  const auto explicit_2p = disk_in_channel::bisect(dfsi::coupling::Method::Explicit, Form::TwoProjection, 8, 3, runs);
  fmt::print(
      "1P Aitken runs at {:.4g} (fails at {:.4g}); lagged runs at {:.4g}, fails at {:.4g}; 2P explicit runs at "
      "{:.4g}, fails at {:.4g}\n",
      damped.stable, damped.unstable, lagged.stable, lagged.unstable, explicit_2p.stable, explicit_2p.unstable);
  CHECK(damped.stable == 1e-6);  // the lightest ratio the map tries
  CHECK(damped.unstable == 0);
  CHECK(lagged.stable > 0);  // runs at ρs/ρf = 10
  CHECK(explicit_2p.stable > 0);
  CHECK(lagged.unstable > 1e-3);      // measured 0.0061: without the damping the limit is the added mass
  CHECK(lagged.stable < 0.1);         // measured 0.0067; the thesis's SPM: 0.009
  CHECK(explicit_2p.unstable > 0.2);  // measured 0.33
}

// SIM's passes start from the accepted pressure (FractionalStep::restart_pressure()); carrying
// the pressure from pass to pass, no relaxation but quasi-Newton converged at ρs/ρf = 1.
TEST_CASE("SIM sub-iterations converge with Aitken and constant relaxation; Aitken runs at 0.04, not at 0.014",
          "[validation][stability]") {
  using disk_in_channel::Form;
  for (auto method : {dfsi::coupling::Method::Aitken, dfsi::coupling::Method::Constant}) {
    const auto r = disk_in_channel::run(1, method, Form::SharpInterface, 8, 0.5);
    fmt::print("SIM {} at ρs/ρf = 1: {}, {:.1f} sub-iterations a step\n", dfsi::coupling::name(method),
               r.stable ? "runs" : r.failure, r.mean_subiterations);
    CHECK(r.stable);
    CHECK(r.mean_subiterations < 8);  // measured 3.9 (Aitken) and 6.0 (constant)
  }
  // the map's SIM Aitken limit at d/dx 8 (examples/09): runs at 0.035, fails at 0.032 (the thesis's blend: 0.022, 0.021)
  const auto light = disk_in_channel::run(0.04, dfsi::coupling::Method::Aitken, Form::SharpInterface, 8, 3);
  const auto lighter = disk_in_channel::run(0.014, dfsi::coupling::Method::Aitken, Form::SharpInterface, 8, 3);
  CHECK(light.stable);
  CHECK(!lighter.stable);
}
