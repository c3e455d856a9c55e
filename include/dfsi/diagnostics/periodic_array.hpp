#pragma once
// Stokes flow through a periodic array of bodies: the drag of a sphere in a simple cubic array
// (Hasimoto 1959, the series of Sangani & Acrivos 1982, which Zick & Homsy 1982 confirm: K =
// 2.008 at the solid fraction 0.027) and of a cylinder in a square array (Sangani & Acrivos
// 1982), and from a measured drag the hydrodynamic radius: the radius of the exact body that
// would feel it. That is how a diffuse interface is calibrated against a sharp one (a lattice
// code's hydrodynamic radius, Ladd 1994).
#include <cmath>

#include "dfsi/core/error.hpp"

namespace dfsi::diagnostics {

// K in F = 6π μ a U K (3D, per sphere) or F = 4π μ U K (2D, per unit length) for the solid
// fraction c, with U the mean (superficial) velocity through the array. Dilute arrays: the
// series is good to 0.1% up to c ≈ 0.1 (3D) and c ≈ 0.3 (2D).
template <int dim>
double array_drag_factor(double c) {
  static_assert(dim == 2 || dim == 3, "array_drag_factor: dim is 2 or 3");
  if (!(c > 0 && c < 0.5)) fail("array_drag_factor: the solid fraction must be in (0, 0.5), got {}", c);
  if constexpr (dim == 3) {
    const double x = std::cbrt(c);
    return 1 / (1 - 1.7601 * x + c - 1.5593 * c * c + 3.9799 * std::pow(x, 8) - 3.0734 * std::pow(x, 10));
  } else {
    return 1 / (-0.5 * std::log(c) - 0.738 + c - 0.887 * c * c + 2.039 * c * c * c);
  }
}

// The array's drag on a body of radius a at mean velocity U, viscosity μ, in a periodic cell of
// side L: F = 6π μ a U K(c(a)) in 3D, 4π μ U K(c(a)) per unit length in 2D.
template <int dim>
double array_drag(double a, double mu, double mean_velocity, double side) {
  const double c = dim == 3 ? 4 * M_PI / 3 * a * a * a / (side * side * side) : M_PI * a * a / (side * side);
  return (dim == 3 ? 6 * M_PI * a : 4 * M_PI) * mu * mean_velocity * array_drag_factor<dim>(c);
}

// The radius a of the body whose array drag is `force`; by bisection (the drag grows with a).
template <int dim>
double hydrodynamic_radius(double force, double mu, double mean_velocity, double side) {
  auto drag = [&](double a) { return array_drag<dim>(a, mu, mean_velocity, side); };
  double lo = 1e-3 * side, hi = (dim == 3 ? 0.45 : 0.35) * side;  // c below 0.4
  if (!(drag(lo) < force && drag(hi) > force))
    fail("hydrodynamic_radius: a drag of {} at U = {} is outside the array's range", force, mean_velocity);
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (drag(mid) < force ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace dfsi::diagnostics
