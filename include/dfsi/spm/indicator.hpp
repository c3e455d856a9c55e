#pragma once
// The smoothed profile: the indicator φ_i of a particle from its surface function (3-27) or
// its signed distance (3-15), the width of the interface band a particle's box is widened by
// (DESIGN decision 5; the box itself is grid::cells_near), and the interface-thickness
// correlation (3-29).
//
// Every length here is a length in the scene's units, so that a scene and the same scene in
// other units give the same nondimensional answer: the argument of the tanh is ℓ f, the shape's
// surface function scaled to a length (geometry::surface_length: the signed distance at the
// surface of a sphere), and ξ is the profile's width in that length.
#include <algorithm>
#include <cmath>

#include "dfsi/core/box.hpp"
#include "dfsi/core/error.hpp"
#include "dfsi/grid/grid.hpp"

namespace dfsi::spm {

// (3-15)/(3-27): φ = ½ (tanh(s/ξ) + 1) for s = ℓ f or s = d, positive inside.
template <class Real>
Real profile(Real s, Real xi) {
  return Real(0.5) * (std::tanh(s / xi) + 1);
}

// Where tanh(s/ξ) is within 1e-9 of ±1: |s| > 10.4 ξ. The band of cells outside a body whose
// indicator is not negligible.
template <class Real>
Real band_width(Real xi) {
  return Real(10.4) * xi;
}

// (3-29): ξ from Δx, the particle Reynolds number and the CFL number (fitted for CFL ≤ 0.5,
// Re < 100), for a body of size d (geometry::size, the diameter of a sphere) and the same
// units for Δx and d. The thesis writes it for d = 1 and its f = 1 − r²/a², whose slope at
// the surface is 4/d: (Δx/d)^1.1 F(Re, CFL) there is d/4 times it here. For SPM with one
// projection the default is 1.3 times this.
template <class Real>
Real interface_thickness(Real dx, Real diameter, Real reynolds, Real cfl) {
  if (!(dx > 0) || !(diameter > 0) || !(reynolds > 0) || !(cfl > 0))
    fail("spm: the interface-thickness correlation (3-29) needs Δx, d, Re and CFL > 0 (got {}, {}, {}, {})", dx, diameter,
         reynolds, cfl);
  const Real h = dx / diameter;
  return diameter / 4 * std::pow(h, Real(1.1)) * (Real(0.17) + Real(1.44) * std::pow(reynolds, Real(-0.35))) *
         std::pow(10 * cfl, Real(0.4) + Real(0.1) / reynolds) * std::pow(reynolds, Real(-0.2));
}
constexpr double one_projection_thickness_factor = 1.3;

// The calibrated thickness: the ξ at which a fixed body's hydrodynamic radius in Stokes flow is
// its geometric radius, as a function of the viscous Courant number σ = ν Δt / Δx², ξ/Δx =
// c0 + c1 σ^p. A forcing applied once per step lets the fluid diffuse into the body for a step,
// which shrinks the body by about √(ν Δt) when the profile is sharp, and a wider profile grows
// it back. Fitted on disks and spheres at 8–16 cells per diameter for σ = 0.01–1
// (benchmarks/hydrodynamic_radius, docs/spm.md); beyond σ ≈ 1 no profile of a cell or two
// restores the radius, and from σ = 0.5 on the fit spreads with the grid, so a longer step is
// refused (SmoothedProfile::max_time_step gives the longest; dfsi::Solver::time_step keeps to it).
// At a particle Reynolds number Re the viscous part c1 σ^p is divided by 1 + Re/Re_c: in a
// stream the Stokes width over-thickens the body (a fixed cylinder at Re 20 and 40 takes the
// drag of the converged grids with about that part, docs/spm.md); Re = 0 is Stokes flow.
struct CalibratedThickness {
  double c0, c1, power;
  static constexpr double max_viscous_courant = 0.5;
  static constexpr double reynolds_scale = 20;  // Re_c

  // The longest step it holds for.
  template <class Real>
  static Real max_step(Real dx, Real viscosity) {
    return Real(max_viscous_courant) * dx * dx / viscosity;
  }
  template <class Real>
  Real operator()(Real dx, Real viscosity, Real dt, Real reynolds = 0) const {
    if (!(dx > 0) || !(viscosity > 0) || !(dt > 0) || !(reynolds >= 0))
      fail("spm: the calibrated interface thickness needs Δx, ν, Δt > 0 and Re ≥ 0 (got {}, {}, {}, {})", dx, viscosity, dt,
           reynolds);
    const Real sigma = viscosity * dt / (dx * dx);
    if (dt > max_step(dx, viscosity) * (1 + Real(1e-9)))
      fail(
          "spm: the step Δt = {:.4g} gives ν Δt/Δx² = {:.3g}, above the {} the calibrated interface thickness "
          "holds for; take Δt ≤ {:.4g} (max_time_step(), which dfsi::Solver::time_step keeps to), or give "
          "interface_thickness",
          dt, sigma, max_viscous_courant, max_step(dx, viscosity));
    return dx * Real(c0 + c1 * std::pow(double(sigma), power) / (1 + double(reynolds) / reynolds_scale));
  }
};

}  // namespace dfsi::spm
