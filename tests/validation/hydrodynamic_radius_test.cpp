// SPM's calibrated interface thickness (spm/indicator.hpp) gives a fixed body in Stokes flow its
// geometric radius as its hydrodynamic radius, across the viscous Courant numbers it was fitted
// for, where the thesis's sharp profile loses up to a quarter of the radius.
#include <catch2/catch.hpp>

#include "dfsi/cases/hydrodynamic_radius.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

using dfsi::methods::Interface;

TEST_CASE("SPM's calibrated thickness gives a disk its radius in a periodic Stokes array", "[validation][spm]") {
  for (const Interface form : {Interface::Spm2P, Interface::Spm1P})
    for (const double sigma : {0.03, 0.1, 0.5}) {
      INFO(dfsi::methods::name(form) << " at sigma " << sigma);
      const auto calibrated = hydrodynamic_radius::run<2>(8, {form, true}, sigma, 3);
      // at most 5.3% measured (1P, σ = 0.5: the fit was made with the unsplit penalty, 3.6% there)
      CHECK(std::abs(calibrated.radius_error) < 0.06);
      if (sigma == 0.5) {  // a sharp profile (a tenth of a cell) loses a fifth of the radius
        const auto sharp = hydrodynamic_radius::run<2>(8, {form, false, 0.1}, sigma, 3);
        CHECK(sharp.radius_error < -0.15);
      }
    }
}

TEST_CASE("SPM's calibrated thickness gives a sphere its radius in a periodic Stokes array", "[validation][spm]") {
  const auto r = hydrodynamic_radius::run<3>(8, {Interface::Spm2P, true}, 0.3, 3);
  CHECK(std::abs(r.radius_error) < 0.03);
}

TEST_CASE("At Re 0.1 the calibrated thickness gives a sphere array its Stokes drag, where (3-29) does not", "[validation][spm]") {
  // σ = 0.5, the longest step the calibrated thickness takes: what dfsi::Solver runs at Re 0.1
  for (const Interface form : {Interface::Spm2P, Interface::Spm1P}) {
    INFO(dfsi::methods::name(form));
    const auto calibrated = hydrodynamic_radius::run<3>(8, {form, true}, 0.5, 3, 0.1);
    CHECK(std::abs(calibrated.drag_error) < 0.03);  // −1.3% (2P) and −0.95% (1P) measured
    const auto correlation = hydrodynamic_radius::run<3>(8, {form, false}, 0.5, 3, 0.1);
    CHECK(correlation.drag_error < -0.2);  // −26% and −32%: (3-29) was fitted from Re 10 up
  }
}
