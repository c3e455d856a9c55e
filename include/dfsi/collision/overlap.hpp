#pragma once
// The overlapping functions of thesis 6.3: each body's field ψ_i (6-4), ½ (tanh(d_i / ξ) + 1)
// with d_i its signed distance, cut off where ψ_i < ε, that is outside the body grown by
// σ_i = ξ atanh(1 − 2ε) (its collision course). Where two cut-off fields meet, the region of
// overlap gives the contact: its volume (6-8), centre (6-9), normal (6-10)–(6-12) and the
// overlap distance (6-13). The fields are evaluated where they are needed, at the nodes (cell
// centres) of the grid's lattice in the box the two share, continued past the domain's faces
// so that a wall's field is the half-space behind it; no field is stored.
#include <algorithm>
#include <cmath>
#include <limits>

#include "dfsi/collision/contact.hpp"
#include "dfsi/grid/grid.hpp"

namespace dfsi::collision {

// The nodes of the grid's lattice (cell centres, indices not clipped to the grid) in the
// world box [lo, hi]: f(x) for each.
template <int dim, class Real, class F>
void for_each_node(const grid::Grid<dim, Real>& g, const Vec<dim, Real>& lo, const Vec<dim, Real>& hi, F&& f) {
  std::array<int, 3> first{0, 0, 0}, last{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    if (!(hi[d] > lo[d])) return;
    first[d] = int(std::ceil((lo[d] - g.lower(d)) / g.spacing(d) - Real(0.5)));
    last[d] = int(std::floor((hi[d] - g.lower(d)) / g.spacing(d) - Real(0.5)));
  }
  Vec<dim, Real> x;
  for (int k = first[2]; k <= last[2]; ++k)
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i) {
        const int idx[3] = {i, j, k};
        for (int d = 0; d < dim; ++d) x[d] = g.lower(d) + (idx[d] + Real(0.5)) * g.spacing(d);
        f(x);
      }
}

// The side of a wall: the plane x_axis = plane on the domain's lower (side 0) or upper face.
template <class Real>
struct Wall {
  int axis = 0, side = 0;
  Real plane = 0;
  // how far x lies behind the wall, out of the domain (negative inside)
  template <class Point>
  Real behind(const Point& x) const {
    return side ? x[axis] - plane : plane - x[axis];
  }
};

template <int dim, class Real = double>
struct Overlap {
  Real volume = 0;                                 // V_c (6-8)
  Vec<dim, Real> centre = Vec<dim, Real>::Zero();  // X_cp (6-9)
  Vec<dim, Real> normal = Vec<dim, Real>::Zero();  // N̂ (6-12), unit, from the first body towards the second
  // |δ_N|: the region's thickness through its centre, how far each field reaches into the other
  // there. (6-13) takes the cube root of the volume instead, which grows as the 2/3 power of the
  // approach (a lens), so that the spring of (6-23) would stop a body far inside its course.
  Real depth = 0;
};

namespace detail {
// The region where a's field, cut off at its course σ_a, overlaps b's (course σ_b) or, with b
// null, the wall. The step H of (6-8) is taken over each node's cell, ½ + s / Δx clipped to
// [0, 1] with s the node's signed distance into the region, so that the region's volume grows
// continuously as the bodies approach instead of by whole cells. The normal (6-11) averages a's
// outward normal and the reverse of b's, so that the pair's is one normal whichever is first.
template <int dim, class Real>
Overlap<dim, Real> overlap(const grid::Grid<dim, Real>& g, const Placed<dim, Real>& a, Real course_a, const Placed<dim, Real>* b,
                           Real course_b, const Wall<Real>& wall) {
  const Real h = g.min_spacing(), reach_a = a.bounding_radius() + course_a + h;
  Vec<dim, Real> lo = a.position.array() - reach_a, hi = a.position.array() + reach_a;
  if (b) {
    const Real reach_b = b->bounding_radius() + course_b + h;
    lo = lo.cwiseMax(Vec<dim, Real>(b->position.array() - reach_b));
    hi = hi.cwiseMin(Vec<dim, Real>(b->position.array() + reach_b));
  } else if (wall.side) {
    lo[wall.axis] = std::max(lo[wall.axis], wall.plane - h);
  } else {
    hi[wall.axis] = std::min(hi[wall.axis], wall.plane + h);
  }
  Overlap<dim, Real> o;
  Vec<dim, Real> normal = Vec<dim, Real>::Zero();
  for_each_node(g, lo, hi, [&](const Vec<dim, Real>& x) {
    const Real s_a = a.signed_distance(x) + course_a;
    if (s_a <= -h / 2) return;
    const Real s_b = b ? b->signed_distance(x) + course_b : wall.behind(x);
    const Real w = std::clamp(Real(0.5) + std::min(s_a, s_b) / h, Real(0), Real(1));
    if (w == 0) return;
    o.volume += w;
    o.centre += w * x;
    if (b) normal += w * (a.outward_normal(x) - b->outward_normal(x));
  });
  if (o.volume == 0) return o;
  o.centre /= o.volume;
  o.volume *= g.cell_volume();
  o.depth =
      std::max(a.signed_distance(o.centre) + course_a + (b ? b->signed_distance(o.centre) + course_b : wall.behind(o.centre)),
               Real(0));
  if (!b) {
    normal[wall.axis] = wall.side ? 1 : -1;
    // the contact point midway between the wall and the body's surface across from it, not at
    // (6-9)'s centroid: on a grid coarser than the course that lies on the nodes half a cell
    // behind the wall, and friction would hold still a point that far outside the body (a sphere
    // of 8 cells rolling on the floor slipped 13% of its speed)
    const Real surface = o.centre[wall.axis] - normal[wall.axis] * std::max(-a.signed_distance(o.centre), Real(0));
    o.centre[wall.axis] = (surface + wall.plane) / 2;
  }
  o.normal = normal.norm() > 0 ? Vec<dim, Real>(normal.normalized()) : Vec<dim, Real>((b->position - a.position).normalized());
  return o;
}
}  // namespace detail

// Bodies a and b with their courses, or a body and a wall.
template <int dim, class Real>
Overlap<dim, Real> overlap(const grid::Grid<dim, Real>& g, const Placed<dim, Real>& a, Real course_a, const Placed<dim, Real>& b,
                           Real course_b) {
  return detail::overlap(g, a, course_a, &b, course_b, Wall<Real>{});
}
template <int dim, class Real>
Overlap<dim, Real> overlap(const grid::Grid<dim, Real>& g, const Placed<dim, Real>& a, Real course_a, const Wall<Real>& wall) {
  return detail::overlap(g, a, course_a, static_cast<const Placed<dim, Real>*>(nullptr), Real(0), wall);
}

// The sum of the principal curvatures of a body's surface where it is nearest x: −∇²d of its
// signed distance (positive inside), by central differences over a hundredth of its size.
template <int dim, class Real>
Real curvature(const Placed<dim, Real>& p, const Vec<dim, Real>& near) {
  const Vec<dim, Real> x = near + p.signed_distance(near) * p.outward_normal(near);
  const Real h = Real(0.01) * geometry::size(*p.shape), centre = p.signed_distance(x);
  Real laplacian = 0;
  for (int d = 0; d < dim; ++d) {
    Vec<dim, Real> e = Vec<dim, Real>::Zero();
    e[d] = h;
    laplacian += p.signed_distance(x + e) + p.signed_distance(x - e) - 2 * centre;
  }
  return -laplacian / (h * h);
}

// The reduced radius r* = 1 / (1/r_a + 1/r_b) of two surfaces where they meet near x, each radius
// (dim − 1) over the sum of its curvatures; b null: a wall, flat. Infinite where both are flat.
template <int dim, class Real>
Real reduced_radius(const Placed<dim, Real>& a, const Placed<dim, Real>* b, const Vec<dim, Real>& x) {
  const Real kappa = curvature(a, x) + (b ? curvature(*b, x) : Real(0));
  return kappa > 0 ? (dim - 1) / kappa : std::numeric_limits<Real>::infinity();
}

}  // namespace dfsi::collision
