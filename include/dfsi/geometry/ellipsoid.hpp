#pragma once
// Ellipse (2D) or ellipsoid (3D) with semi-axes a along the body axes.
#include <algorithm>
#include <cmath>

#include "dfsi/core/error.hpp"
#include "dfsi/geometry/traits.hpp"

namespace dfsi::geometry {

template <int dim, class Real = double>
struct Ellipsoid {
  Vec<dim, Real> semi_axes = Vec<dim, Real>::Ones();

  // (3-27): f = 1 − Σ x_i²/a_i²
  Real surface(const Vec<dim, Real>& x) const { return 1 - x.cwiseQuotient(semi_axes).squaredNorm(); }
  // ℓ with ℓ f the signed distance at the ends of the longest axis, and more than it elsewhere
  // outside: a_max / 2
  Real surface_length() const { return semi_axes.maxCoeff() / 2; }

  // Exact Euclidean distance to the surface, positive inside: the closest point is
  // y_i = a_i² x_i / (a_i² + t) with Σ (a_i x_i / (a_i² + t))² = 1, monotone in t, solved by
  // bisection (robust for every point, including the centre and the axes).
  Real signed_distance(const Vec<dim, Real>& x) const {
    const Real s = surface(x);
    if (s == 0) return 0;
    const Real a_min = semi_axes.minCoeff(), a_max = semi_axes.maxCoeff();
    auto g = [&](Real t) {
      Real sum = 0;
      for (int i = 0; i < dim; ++i) {
        const Real q = semi_axes[i] * x[i] / (semi_axes[i] * semi_axes[i] + t);
        sum += q * q;
      }
      return sum - 1;
    };
    // outside: t in (0, a_max |x|]; inside: t in (−a_min², 0)
    Real lo = s < 0 ? Real(0) : -a_min * a_min, hi = s < 0 ? a_max * x.norm() + a_max : Real(0);
    Vec<dim, Real> y;
    if (s > 0 && g(lo * (1 - Real(1e-12))) < 0) {
      // Inside with no root: x is in the plane of the smallest axes (the centre, or an axis), and
      // the nearest points are off that plane. With G the smallest axes, y_i = a_i² x_i /
      // (a_i² − a_min²) off G, and y on G completes the surface along x's direction within G.
      Real rest = 1;
      Vec<dim, Real> in_group = Vec<dim, Real>::Zero();
      for (int i = 0; i < dim; ++i) {
        const Real a2 = semi_axes[i] * semi_axes[i];
        if (semi_axes[i] - a_min > Real(1e-12) * a_max) {
          y[i] = a2 * x[i] / (a2 - a_min * a_min);
          rest -= y[i] * y[i] / a2;
        } else {
          in_group[i] = x[i];
        }
      }
      if (in_group.squaredNorm() == 0)
        for (int i = 0; i < dim; ++i)
          if (semi_axes[i] - a_min <= Real(1e-12) * a_max) {
            in_group[i] = 1;
            break;
          }
      in_group.normalize();
      for (int i = 0; i < dim; ++i)
        if (semi_axes[i] - a_min <= Real(1e-12) * a_max) y[i] = a_min * std::sqrt(std::max(Real(0), rest)) * in_group[i];
    } else {
      for (int it = 0; it < 200 && hi - lo > Real(1e-15) * (a_max * a_max); ++it) {
        const Real mid = Real(0.5) * (lo + hi);
        (g(mid) > 0 ? lo : hi) = mid;
      }
      const Real t = Real(0.5) * (lo + hi);
      for (int i = 0; i < dim; ++i) y[i] = semi_axes[i] * semi_axes[i] * x[i] / (semi_axes[i] * semi_axes[i] + t);
    }
    const Real d = (x - y).norm();
    return s > 0 ? d : -d;
  }
  Vec<dim, Real> half_extent() const { return semi_axes; }
  Real volume() const { return dim == 2 ? Real(M_PI) * semi_axes.prod() : Real(4 * M_PI / 3) * semi_axes.prod(); }
  // Uniform density: m (b² + c²)/5 about a (3D); m (a² + b²)/4 about z (2D).
  Inertia<dim, Real> principal_inertia(Real density) const {
    const Real m = density * volume();
    Inertia<dim, Real> I;
    if constexpr (dim == 2) {
      I[0] = m * semi_axes.squaredNorm() / 4;
    } else {
      const Vec<3, Real> a2 = semi_axes.cwiseProduct(semi_axes);
      I = m / 5 * Vec<3, Real>(a2[1] + a2[2], a2[0] + a2[2], a2[0] + a2[1]);
    }
    return I;
  }
};

}  // namespace dfsi::geometry
