#pragma once
// The steady axisymmetric wake of a fixed sphere (Johnson & Patel 1999; thesis Table 3-2),
// measured on the velocity field in meridional half-planes through the axis: the recirculation
// length behind the sphere, the separation angle from the front stagnation point, and the centre
// of the recirculating vortex from the sphere's centre. Each is the mean over four half-planes
// (±y, ±z), which the Cartesian grid makes differ slightly.
#include <array>
#include <cmath>

#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/grid/sampling.hpp"

namespace dfsi::diagnostics {

struct SphereWake {
  double length = 0;                  // from the rear surface to the end of reversed flow on the axis, in D
  double separation_angle = 0;        // degrees from the front stagnation point, where the flow leaves the wall
  double centre_x = 0, centre_r = 0;  // of the vortex, from the sphere's centre, in D (NaN without one)
};

// The wake of a sphere of diameter D = 1 centred at `centre`, in a stream along +x; h is the
// grid spacing, which sets the sampling step and the wall distances of the separation test.
inline SphereWake measure_sphere_wake(const grid::VectorField<3>& u, const grid::Grid<3>& g, const Vec<3>& centre) {
  const double R = 0.5, h = g.min_spacing(), step = h / 4;
  auto velocity = [&](const Vec<3>& x) { return grid::sample(u, g, x); };
  SphereWake w;
  // the axis: reversed flow from the rear surface to its first zero
  double x = R + step, previous = velocity(centre + Vec<3>(x, 0, 0))[0];
  if (previous < 0) {
    for (; centre[0] + x < g.upper(0); x += step) {
      const double ux = velocity(centre + Vec<3>(x + step, 0, 0))[0];
      if (ux >= 0) {
        w.length = x + step * (-previous / (ux - previous)) - R;  // the zero, linearly between samples
        break;
      }
      previous = ux;
    }
  }
  const std::array<Vec<3>, 4> radial{Vec<3>(0, 1, 0), Vec<3>(0, -1, 0), Vec<3>(0, 0, 1), Vec<3>(0, 0, -1)};
  for (const Vec<3>& e : radial) {
    // separation: the wall shear changes sign. With u_t = τ δ + c δ² + O(δ³) off a no-slip wall,
    // the tangential velocities at δ = h and 2h give 4 u_t(h) − u_t(2h) = 2 τ h + O(h³), the
    // wall shear's sign. (u_t half a cell off the wall changes sign where the reversed layer is
    // that thick, downstream of separation: 10–20° behind Johnson & Patel at D/Δx 8.)
    double angle = 180, last = 0;
    for (double theta = 90; theta <= 180; theta += 0.25) {
      const double t = theta * M_PI / 180;
      const Vec<3> normal = -std::cos(t) * Vec<3>::UnitX() + std::sin(t) * e;
      const Vec<3> tangent = std::sin(t) * Vec<3>::UnitX() + std::cos(t) * e;  // towards the rear along the wall
      auto ut = [&](double delta) { return velocity(centre + (R + delta) * normal).dot(tangent); };
      const double shear = 4 * ut(h) - ut(2 * h);
      if (theta > 90 && shear < 0 && last >= 0) {
        angle = theta - 0.25 * shear / (shear - last);
        break;
      }
      last = shear;
    }
    w.separation_angle += angle / 4;
    // the vortex centre: the minimum of the Stokes stream function ψ = ∫ u_x r dr, zero on the
    // axis and on the sphere (one streamline), inside the recirculation
    double lowest = 0, bx = NAN, br = NAN;
    for (double sx = step; sx < R + w.length; sx += step) {
      const double start = sx < R ? std::sqrt(R * R - sx * sx) : 0.0;
      double psi = 0, last_flux = 0;
      for (double sr = start + step; sr <= R + 0.5; sr += step) {
        const double flux = velocity(centre + sx * Vec<3>::UnitX() + sr * e)[0] * sr;
        psi += 0.5 * (flux + last_flux) * step;
        last_flux = flux;
        if (psi < lowest) lowest = psi, bx = sx, br = sr;
      }
    }
    w.centre_x += bx / 4;
    w.centre_r += br / 4;
  }
  return w;
}

}  // namespace dfsi::diagnostics
