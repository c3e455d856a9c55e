#pragma once
// The Gaussian bump of (7-1), a fixed body that makes a constriction in a channel: in body
// coordinates y < H exp(−w r²), with r the distance from the vertical (y) axis (x in 2D; x, z
// in 3D), cut to a finite body by a base at y = −depth and sides at |x|, |z| = half_length.
// The thesis's bump is H = 10, w = 0.2, placed at (18.5, −1) with its wings below the wall.
#include <algorithm>
#include <array>
#include <cmath>

#include "dfsi/geometry/traits.hpp"

namespace dfsi::geometry {

template <int dim, class Real = double>
struct GaussianBump {
  Real height = 10, width = Real(0.2);  // H and w of (7-1)
  Real half_length = 10, depth = 1;

  // (7-1): f = H exp(−w r²) − y, and the base and sides of the cut, positive inside.
  Real surface(const Vec<dim, Real>& x) const { return std::min(crest(radius(x)) - x[1], cut_distance(x)); }
  // f is a length already, at least the distance to the crest
  Real surface_length() const { return 1; }
  // Exact inside the body and above the crest; near the corners of the cut (below the wall
  // in the thesis's use) it is the usual lower bound min(d_crest, d_base, d_sides).
  Real signed_distance(const Vec<dim, Real>& x) const { return std::min(crest_distance(radius(x), x[1]), cut_distance(x)); }
  Vec<dim, Real> half_extent() const {
    Vec<dim, Real> h = Vec<dim, Real>::Constant(half_length);
    h[1] = std::max(height, depth);
    return h;
  }
  Real volume() const {
    const Real spread = std::sqrt(Real(M_PI) / width) * std::erf(half_length * std::sqrt(width));
    const Real base = 2 * half_length;
    return dim == 2 ? height * spread + base * depth : height * spread * spread + base * base * depth;
  }
  // About the body origin, which is not the centroid: the bump is a fixed body (particles
  // refuse to move it), and these moments only complete the shape's interface. By quadrature.
  Inertia<dim, Real> principal_inertia(Real density) const {
    constexpr int n = 400;
    const Real dx = 2 * half_length / n;
    Vec<3, Real> moments = Vec<3, Real>::Zero();  // ∫ x², ∫ y², ∫ z² over the body
    auto column = [&](Real r2, Real x2, Real z2, Real weight) {
      const Real top = crest(std::sqrt(r2)), bottom = -depth, length = top - bottom;
      moments += weight * Vec<3, Real>(x2 * length, (top * top * top - bottom * bottom * bottom) / 3, z2 * length);
    };
    for (int a = 0; a < n; ++a) {
      const Real xa = -half_length + (a + Real(0.5)) * dx;
      if constexpr (dim == 2) column(xa * xa, xa * xa, 0, dx);
      else
        for (int b = 0; b < n; ++b) {
          const Real zb = -half_length + (b + Real(0.5)) * dx;
          column(xa * xa + zb * zb, xa * xa, zb * zb, dx * dx);
        }
    }
    moments *= density;
    Inertia<dim, Real> I;
    if constexpr (dim == 2) I[0] = moments[0] + moments[1];
    else I = Vec<3, Real>(moments[1] + moments[2], moments[0] + moments[2], moments[0] + moments[1]);
    return I;
  }

 private:
  Real crest(Real r) const { return height * std::exp(-width * r * r); }
  Real radius(const Vec<dim, Real>& x) const { return dim == 2 ? x[0] : std::sqrt(x[0] * x[0] + x[dim - 1] * x[dim - 1]); }
  Real cut_distance(const Vec<dim, Real>& x) const {
    Real d = x[1] + depth;
    for (int a = 0; a < dim; ++a)
      if (a != 1) d = std::min(d, half_length - std::abs(x[a]));
    return d;
  }
  // Signed distance to the curve y = crest(s) in the (r, y) plane, positive below it: the
  // nearest point lies within the vertical distance of r; sampled, then refined by bisection
  // of the derivative of the squared distance.
  Real crest_distance(Real r, Real y) const {
    const Real vertical = crest(r) - y, reach = std::abs(vertical);
    if (reach == 0) return 0;
    auto squared = [&](Real s) { return (s - r) * (s - r) + (crest(s) - y) * (crest(s) - y); };
    constexpr int samples = 32;
    Real best = r, best_q = squared(r);
    for (int m = 0; m <= samples; ++m) {
      const Real s = r - reach + 2 * reach * m / samples;
      if (squared(s) < best_q) best_q = squared(s), best = s;
    }
    Real lo = best - 2 * reach / samples, hi = best + 2 * reach / samples;
    auto slope = [&](Real s) { return (s - r) - (crest(s) - y) * 2 * width * s * crest(s); };  // ½ q'(s)
    if (slope(lo) < 0 && slope(hi) > 0) {
      for (int it = 0; it < 60; ++it) {
        const Real mid = Real(0.5) * (lo + hi);
        (slope(mid) < 0 ? lo : hi) = mid;
      }
      best_q = std::min(best_q, squared(Real(0.5) * (lo + hi)));
    }
    return std::copysign(std::sqrt(best_q), vertical);
  }
};

}  // namespace dfsi::geometry
