#pragma once
// Where a body may be placed (the validation of Solver::add): a body that moves lies inside the
// domain, and no two bodies overlap unless a collision law lets them touch. A body straddling a
// wall or lying on another would run on silently with SPM, whose forcing would just sum.
#include <algorithm>
#include <vector>

#include "dfsi/core/error.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/particles/particle.hpp"

namespace dfsi::particles {

// How deep two bodies overlap: the largest distance, over points inside both, to the nearer of
// the two surfaces, sampled on `samples` points an axis over the common part of their boxes;
// 0 if they do not overlap (to the sampling's resolution).
template <int dim, class Real>
Real overlap_depth(const Particle<dim, Real>& a, const Particle<dim, Real>& b, int samples = 24) {
  const Vec<dim, Real> ca = a.state().position, cb = b.state().position;
  const Vec<dim, Real> lo = (ca - a.world_half_extent()).cwiseMax(cb - b.world_half_extent());
  const Vec<dim, Real> hi = (ca + a.world_half_extent()).cwiseMin(cb + b.world_half_extent());
  if ((hi - lo).minCoeff() <= 0) return 0;  // their boxes do not meet
  Real depth = 0;
  std::array<int, 3> n{1, 1, 1};
  for (int d = 0; d < dim; ++d) n[d] = samples;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int index[3] = {i, j, k};
        Vec<dim, Real> x;
        for (int d = 0; d < dim; ++d) x[d] = lo[d] + (hi[d] - lo[d]) * (index[d] + Real(0.5)) / samples;
        depth = std::max(depth, std::min(a.signed_distance(x), b.signed_distance(x)));
      }
  return depth;
}

// Refuses p if it moves and leaves the grid's domain, or overlaps one of `others` while
// `contact` (a collision law) is off. Fixed bodies may reach through the boundary (a bump on a
// wall, an obstacle cut by it).
template <int dim, class Real>
void check_placement(const Particle<dim, Real>& p, const std::vector<Particle<dim, Real>>& others, const grid::Grid<dim, Real>& g,
                     bool contact) {
  const Vec<dim, Real> c = p.state().position, h = p.world_half_extent();
  if (p.motion() != Motion::Fixed)
    for (int d = 0; d < dim; ++d) {
      const char axis = "xyz"[d];
      if (c[d] - h[d] < g.lower(d) || c[d] + h[d] > g.upper(d))
        fail(
            "particle {}: its box [{:.6g}, {:.6g}] along {} leaves the domain [{:.6g}, {:.6g}]: a body that moves must lie "
            "inside it",
            p.id(), c[d] - h[d], c[d] + h[d], axis, g.lower(d), g.upper(d));
    }
  if (contact) return;
  for (const Particle<dim, Real>& q : others) {
    const Real depth = overlap_depth(p, q);
    if (depth > 0)
      fail("particles {} and {} overlap by {:.3g} (a length): place them apart, or name a collision law that lets them touch",
           q.id(), p.id(), depth);
  }
}

}  // namespace dfsi::particles
