// A body's drag must not depend on whether it moves through fluid at rest or the fluid moves
// past it: a disk settling at Re 10 in a closed channel, its net weight set to the drag of the
// fixed disk in its frame (the stream between walls moving with it) on the same grid by the
// same method, must fall at U = 1, whatever the step: within 2% at CFL 0.4, 0.2, 0.1, the three
// within 1%, converging. Each interface method on d/Δx 8.
#include <catch2/catch.hpp>

#include <algorithm>

#include "dfsi/cases/bluff_body.hpp"
#include "dfsi/cases/settling_sphere.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

TEST_CASE("A disk settling at Re 10 falls at the speed at which the fixed disk feels its net weight",
          "[validation][settling-disk][moving-frame]") {
  const auto method = GENERATE(dfsi::methods::Method{dfsi::methods::Interface::Spm1P, true},
                               dfsi::methods::Method{dfsi::methods::Interface::Spm2P, true},
                               dfsi::methods::Method{dfsi::methods::Interface::Sim});
  constexpr double reynolds = 10, width = 10, forcing_cfl = 0.4;
  bluff_body::Case fixed;
  fixed.reynolds = reynolds;
  fixed.cells_per_diameter = 8;
  fixed.cfl = fixed.forcing_cfl = forcing_cfl;
  fixed.method = method;
  fixed.half_height = width / 2;
  fixed.end_time = 20;
  const auto steady = bluff_body::run(fixed);

  settling_sphere::Case c;
  c.dimension = 2;
  c.reynolds = reynolds;
  c.density_ratio = 2;
  c.drag_coefficient = steady.cd;
  c.cells_per_diameter = 8;
  c.method = method;
  c.width = width;
  c.height = 30;
  c.end_time = 30;
  c.forcing_cfl = forcing_cfl;
  std::vector<double> speeds;
  for (double cfl : {0.4, 0.2, 0.1}) {
    c.cfl = cfl;
    speeds.push_back(settling_sphere::run(c).history.back().w);  // 4 d above the floor
  }
  fmt::print(
      "settling disk Re 10, d/dx 8, {}: fixed C_D {:.4f} (drift {:+.1e}); fall speed {:.4f}, {:.4f}, {:.4f} at CFL 0.4, 0.2, "
      "0.1\n",
      dfsi::methods::label(method), steady.cd, steady.drift, speeds[0], speeds[1], speeds[2]);
  CHECK(std::abs(steady.drift) < 1e-3);
  for (double w : speeds) CHECK(std::abs(w - 1) < 0.02);
  const auto [slowest, fastest] = std::minmax_element(speeds.begin(), speeds.end());
  CHECK(*fastest - *slowest < 0.01);
  // converging in the step: a blend of fixed strength for SIM's moving bodies fell 1.0147,
  // 1.0102, 1.0045, each halving moving it more
  CHECK(std::abs(speeds[2] - speeds[1]) < std::abs(speeds[1] - speeds[0]));
}
