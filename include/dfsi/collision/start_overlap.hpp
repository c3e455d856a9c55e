#pragma once
// Bodies placed overlapping deeper than a collision law's course (the overlap it is made to
// hold, a fraction of the smaller body's size): the law would push them apart with a spring
// stretched past its design in one violent step. Refused with both ids and the depth, from the
// contact geometry of each pair the cell list finds.
#include <algorithm>
#include <utility>
#include <vector>

#include "dfsi/collision/cell_list.hpp"
#include "dfsi/collision/contact.hpp"
#include "dfsi/core/error.hpp"
#include "dfsi/particles/particle.hpp"

namespace dfsi::collision {

template <int dim, class Real>
void check_start_overlaps(const std::vector<particles::Particle<dim, Real>>& bodies, Real course) {
  std::vector<Placed<dim, Real>> placed;
  std::vector<Vec<dim, Real>> centres;
  std::vector<Real> radii;
  for (const auto& b : bodies) {
    placed.push_back({&b.shape(), b.state().position, b.state().orientation});
    centres.push_back(b.state().position);
    radii.push_back(placed.back().bounding_radius());
  }
  CellList<dim, Real> cells;
  std::vector<std::pair<int, int>> pairs;
  cells.pairs(centres, radii, Real(0), pairs);
  for (const auto& [i, j] : pairs) {
    const auto &a = bodies[std::size_t(i)], &b = bodies[std::size_t(j)];
    if (a.motion() == particles::Motion::Fixed && b.motion() == particles::Motion::Fixed) continue;  // they never meet
    const Real depth = -contact(placed[std::size_t(i)], placed[std::size_t(j)]).gap;
    const Real allowed = course * std::min(geometry::size(a.shape()), geometry::size(b.shape()));
    if (depth > allowed)
      fail(
          "particles {} and {} overlap by {:.3g} at the start, more than the collision law holds ({:.3g}, its collision "
          "course {} of the smaller body's size): place them apart",
          a.id(), b.id(), depth, allowed, course);
  }
}

}  // namespace dfsi::collision
