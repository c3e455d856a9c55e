#pragma once
// The level set of the sharp-interface method (thesis section 3.1.4.1): the signed distance to
// a body's surface, positive in the fluid, with the closest point on the surface and the
// outward normal there, where the ghost extrapolation imposes the boundary condition (section
// 3.1.4.2: one extension per node, from the closest interface point).
#include "dfsi/core/box.hpp"
#include "dfsi/rigid/body.hpp"

namespace dfsi::sim {

template <int dim, class Real = double>
struct SurfacePoint {
  Real level = 0;                                  // ψ: distance to the surface, positive in the fluid
  Vec<dim, Real> point = Vec<dim, Real>::Zero();   // the closest point on the surface, world frame
  Vec<dim, Real> normal = Vec<dim, Real>::Zero();  // the outward unit normal there
};

// ψ(x) for a shape placed by a rigid state: the shapes' signed distance is positive inside.
template <class Shape, int dim, class Real>
Real level(const Shape& shape, const rigid::State<dim, Real>& s, const Vec<dim, Real>& x) {
  return -shape.signed_distance(s.orientation.to_body(Vec<dim, Real>(x - s.position)));
}

// ψ, the outward normal n = ∇ψ by central differences of the distance (smooth near the surface,
// within its radius of curvature) and the closest point x − ψ n. h sets the difference step.
template <class Shape, int dim, class Real>
SurfacePoint<dim, Real> surface_point(const Shape& shape, const rigid::State<dim, Real>& s, const Vec<dim, Real>& x, Real h) {
  const Vec<dim, Real> body = s.orientation.to_body(Vec<dim, Real>(x - s.position));
  const Real step = Real(1e-4) * h;
  Vec<dim, Real> gradient;
  for (int d = 0; d < dim; ++d) {
    Vec<dim, Real> e = Vec<dim, Real>::Zero();
    e[d] = step;
    gradient[d] =
        (shape.signed_distance(Vec<dim, Real>(body - e)) - shape.signed_distance(Vec<dim, Real>(body + e))) / (2 * step);
  }
  SurfacePoint<dim, Real> p;
  p.level = -shape.signed_distance(body);
  p.normal = s.orientation.to_world(Vec<dim, Real>(gradient.normalized()));
  p.point = x - p.level * p.normal;
  return p;
}

// The surface element at the surface point of x per unit area of the level surface through x:
// det(1 − ψ ∇∇ψ), from the Hessian of the distance by central differences of step h/4. (The
// level surface at distance ψ has the element Π (1 + κ_i ψ) for principal curvatures κ_i, and
// the Hessian's eigenvalues are κ_i / (1 + κ_i ψ).) A surface integral over a band of cells
// needs it to be free of the Gaussian-curvature bias of a delta function's second moment.
template <class Shape, int dim, class Real>
Real surface_element_ratio(const Shape& shape, const rigid::State<dim, Real>& s, const Vec<dim, Real>& x, Real h) {
  const Real e = h / 4;
  auto psi = [&](const Vec<dim, Real>& y) { return level(shape, s, y); };
  const Real centre = psi(x);
  Eigen::Matrix<Real, dim, dim> hessian;
  for (int a = 0; a < dim; ++a)
    for (int b = a; b < dim; ++b) {
      Vec<dim, Real> ea = Vec<dim, Real>::Zero(), eb = Vec<dim, Real>::Zero();
      ea[a] = e;
      eb[b] = e;
      hessian(a, b) = a == b ? (psi(Vec<dim, Real>(x + ea)) - 2 * centre + psi(Vec<dim, Real>(x - ea))) / (e * e)
                             : (psi(Vec<dim, Real>(x + ea + eb)) - psi(Vec<dim, Real>(x + ea - eb)) -
                                psi(Vec<dim, Real>(x - ea + eb)) + psi(Vec<dim, Real>(x - ea - eb))) /
                                   (4 * e * e);
      hessian(b, a) = hessian(a, b);
    }
  return (Eigen::Matrix<Real, dim, dim>::Identity() - centre * hessian).determinant();
}

}  // namespace dfsi::sim
