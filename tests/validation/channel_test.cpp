// Channel with convective outflow: fully developed flow is kept, and mass leaves exactly as
// it enters.
#include <catch2/catch.hpp>

#include "dfsi/cases/channel.hpp"
#include "dfsi/diagnostics/mass.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

using namespace dfsi;

TEST_CASE("A channel with convective outflow keeps Poiseuille flow and conserves mass", "[validation][channel]") {
  const int ny = 24;
  const double length = 4, nu = 0.02;
  const auto profile = channel::discrete_poiseuille(ny);
  auto s = channel::make_solver(length, ny, nu, channel::profile_function(profile));
  // dp/dx of the discrete profile: ν D²u = dp/dx with mean velocity 1
  const double h = 1.0 / ny, dpdx = nu * (profile[1] - 3 * profile[0]) / (h * h);
  s.set_initial([&](const Vec<2>& x) { return Vec<2>(channel::profile_function(profile)(x[1]), 0); },
                [&](const Vec<2>& x) { return dpdx * (x[0] - length); });
  flow::RunOptions o;
  o.end_time = 2 * length;  // two flow-through times
  o.cfl = 0.5;
  o.quiet = true;
  double worst_flux = 0;
  const auto summary = flow::run<channel::Solver>(s, o, [&](const channel::Solver& solver, int) {
    worst_flux = std::max(worst_flux, std::abs(diagnostics::boundary_outflux(solver)));
  });
  double du = 0, dv = 0;
  for_each_cell(s.grid().box(), [&](int i, int j, int k) {
    du = std::max(du, std::abs(s.velocity(0)(i, j, k) - profile[j]));
    dv = std::max(dv, std::abs(s.velocity(1)(i, j, k)));
  });
  double analytic = 0;  // the discrete profile against 6y(1 − y): second order, for the record
  for (int j = 0; j < ny; ++j) {
    const double y = (j + 0.5) * h;
    analytic = std::max(analytic, std::abs(profile[j] - 6 * y * (1 - y)));
  }
  fmt::print(
      "channel: {} steps at CFL <= {:.2f}: |u - u_P| = {:.2e}, |v| = {:.2e}, net flux {:.2e}, "
      "max div {:.2e}; discrete vs analytic profile {:.2e}\n",
      summary.steps, summary.max_cfl, du, dv, std::abs(diagnostics::boundary_outflux(s)), diagnostics::max_divergence(s),
      analytic);
  CHECK(summary.max_cfl <= 0.5 + 1e-12);
  CHECK(du < 1e-8);
  CHECK(dv < 1e-8);
  CHECK(std::abs(diagnostics::boundary_outflux(s)) < 1e-13);
  CHECK(diagnostics::max_divergence(s) < 1e-10);
  CHECK(analytic < 2.0 * h * h);
}

TEST_CASE("A developing channel flow leaves through the convective outflow without reflection", "[validation][channel]") {
  const int ny = 16;
  const double length = 6, nu = 0.01;
  auto s = channel::make_solver(length, ny, nu, [](double) { return 1.0; });
  s.set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });
  flow::RunOptions o;
  o.end_time = 12;
  o.cfl = 0.5;
  o.quiet = true;
  flow::run<channel::Solver>(s, o);
  CHECK(std::abs(diagnostics::boundary_outflux(s)) < 1e-12);
  CHECK(diagnostics::max_divergence(s) < 1e-10);
  // after the entrance length (≈ 0.05 Re h) the outlet carries developed flow
  const auto developed = channel::discrete_poiseuille(ny);
  double deviation = 0;
  for (int j = 0; j < ny; ++j) deviation = std::max(deviation, std::abs(s.velocity(0)(s.grid().cells(0) - 1, j) - developed[j]));
  INFO("outlet deviation from developed flow " << deviation);
  CHECK(deviation < 0.02);
}
