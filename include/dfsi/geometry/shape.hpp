#pragma once
// A particle's shape: one of the analytic shapes, chosen at run time (a scene names it) and
// dispatched once per particle, never per cell (std::visit outside the cell loop).
#include <variant>

#include "dfsi/geometry/block.hpp"
#include "dfsi/geometry/distance_grid.hpp"
#include "dfsi/geometry/ellipsoid.hpp"
#include "dfsi/geometry/gaussian_bump.hpp"
#include "dfsi/geometry/sphere.hpp"

namespace dfsi::geometry {

template <int dim, class Real = double>
using Shape =
    std::variant<Sphere<dim, Real>, Ellipsoid<dim, Real>, Block<dim, Real>, GaussianBump<dim, Real>, DistanceGrid<dim, Real>>;

template <int dim, class Real>
Real volume(const Shape<dim, Real>& s) {
  return std::visit([](const auto& shape) { return shape.volume(); }, s);
}
// Signed distance to the surface at a point in body coordinates: positive inside.
template <int dim, class Real>
Real signed_distance(const Shape<dim, Real>& s, const Vec<dim, Real>& x) {
  return std::visit([&](const auto& shape) { return shape.signed_distance(x); }, s);
}
template <int dim, class Real>
Vec<dim, Real> half_extent(const Shape<dim, Real>& s) {
  return std::visit([](const auto& shape) { return shape.half_extent(); }, s);
}
// The body's size, the length that the particle Reynolds number and the interface-thickness
// correlation (3-29) are written in: a sphere's diameter; the longest axis of other shapes.
template <int dim, class Real>
Real size(const Shape<dim, Real>& s) {
  return 2 * half_extent(s).maxCoeff();
}
// The length ℓ that makes ℓ f of the shape's surface function f a length, equal to the signed
// distance where the body is flattest at its surface and at least that distance outside it:
// the smoothed profile tanh(ℓ f / ξ) then has the width ξ in length (spm/indicator.hpp).
template <int dim, class Real>
Real surface_length(const Shape<dim, Real>& s) {
  return std::visit([](const auto& shape) { return shape.surface_length(); }, s);
}
template <int dim, class Real>
Inertia<dim, Real> principal_inertia(const Shape<dim, Real>& s, Real density) {
  return std::visit([&](const auto& shape) { return shape.principal_inertia(density); }, s);
}

}  // namespace dfsi::geometry
