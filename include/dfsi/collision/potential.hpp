#pragma once
// Collision laws of a repulsive potential between bodies close to each other and between a body
// and a wall (thesis 6.1), explicit forces from the bodies' states at the step's start, as the
// codes that introduced them use them (a collision policy of dfsi::Solver: collision/none.hpp):
//   Repulsion: Glowinski et al. (2001), (6-2) and (6-3),
//     F_i = (1/ε_p) (x_i − x_j) (R_i + R_j + ρ − d_ij)²  for d_ij < R_i + R_j + ρ,
//     a wall as the body's mirror image behind it, with ε_w;
//   LennardJones: Nakayama & Yamamoto (2005), (6-1), the repulsive part of the potential
//     E = ε [(σ/d)¹² − (σ/d)⁶] for d < 2^(1/6) σ, σ = R_i + R_j, F = −dE/dd.
// For spheres d_ij is the distance between the centres. For other shapes the law is taken in
// the gap g of the contact geometry (collision/contact.hpp): R_i + R_j − d_ij = −g with R half a
// body's size, along the contact normal and at the contact point (so that it turns the body).
// Both need a parameter set for each case (the thesis's criticism, 6.1); soft_sphere.hpp sets
// its spring from a restitution coefficient instead. The laws' parameters and forces,
// collision::Repulsion and collision::LennardJones, are in parameters.hpp.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "dfsi/collision/cell_list.hpp"
#include "dfsi/collision/contact.hpp"
#include "dfsi/collision/parameters.hpp"
#include "dfsi/coupling/coupled_step.hpp"
#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/particles/particle.hpp"

namespace dfsi::collision {

template <int dim, class Law, class Real = double>
class Potential {
 public:
  static constexpr bool active = true;
  using Particle = particles::Particle<dim, Real>;

  Potential() = default;
  explicit Potential(const Law& law) : law_(law) { law_.validate(); }
  const Law& law() const { return law_; }

  // The forces at the bodies' accepted states at t − dt, added to `forces` (explicit: every pass
  // of the step gets the same).
  void add_forces(const std::vector<Particle>& bodies, const std::vector<coupling::Loads<dim, Real>>& /*loads*/,
                  const grid::Grid<dim, Real>& g, const grid::BoundaryConditions<dim, Real>& walls, Real /*t*/, Real /*dt*/,
                  std::vector<coupling::BodyForce<dim, Real>>& forces) {
    placed_.clear(), centres_.clear(), radii_.clear();
    Real largest = 0;
    for (const Particle& p : bodies) {
      placed_.push_back({&p.shape(), p.state().position, p.state().orientation});
      centres_.push_back(p.state().position);
      radii_.push_back(placed_.back().bounding_radius());
      largest = std::max(largest, Real(geometry::size(p.shape())));
    }
    cells_.pairs(centres_, radii_, law_.reach(largest), pairs_);
    for (const auto& [i, j] : pairs_) {
      const Particle &a = bodies[std::size_t(i)], &b = bodies[std::size_t(j)];
      if (a.motion() == particles::Motion::Fixed && b.motion() == particles::Motion::Fixed) continue;
      const Contact<dim, Real> c = contact(placed_[std::size_t(i)], placed_[std::size_t(j)]);
      const Real sigma = (geometry::size(a.shape()) + geometry::size(b.shape())) / 2;
      const Real f = law_.force(c.gap, Real((a.state().position - b.state().position).norm()), sigma, false);
      if (f == 0) continue;
      push(forces[std::size_t(i)], a, c.point, Vec<dim, Real>(-f * c.normal));
      push(forces[std::size_t(j)], b, c.point, Vec<dim, Real>(f * c.normal));
    }
    // a wall: the body's mirror image behind it, at twice the gap and twice the distance
    for (std::size_t n = 0; n < bodies.size(); ++n) {
      if (bodies[n].motion() == particles::Motion::Fixed) continue;
      const Real size = geometry::size(bodies[n].shape());
      for (int face = 0; face < 2 * dim; ++face) {
        if (!walls.wall(face / 2, face % 2)) continue;
        const Real plane = face % 2 ? g.upper(face / 2) : g.lower(face / 2);
        const Real distance = std::abs(centres_[n][face / 2] - plane);
        if (distance > radii_[n] + law_.reach(size)) continue;
        const Contact<dim, Real> c = wall_contact(placed_[n], face / 2, face % 2, plane);
        const Real f = law_.force(2 * c.gap, 2 * distance, size, true);
        if (f != 0) push(forces[n], bodies[n], c.point, Vec<dim, Real>(-f * c.normal));
      }
    }
  }
  void accept() {}
  template <class Archive>
  void checkpoint(Archive&) {}  // nothing kept from step to step

 private:
  static void push(coupling::BodyForce<dim, Real>& to, const Particle& p, const Vec<dim, Real>& x, const Vec<dim, Real>& f) {
    to.force += f;
    to.torque += geometry::moment(Vec<dim, Real>(x - p.state().position), f);
  }

  Law law_;
  CellList<dim, Real> cells_;
  std::vector<Placed<dim, Real>> placed_;
  std::vector<Vec<dim, Real>> centres_;
  std::vector<Real> radii_;
  std::vector<std::pair<int, int>> pairs_;
};

template <int dim, class Real = double>
using GlowinskiRepulsion = Potential<dim, Repulsion, Real>;
template <int dim, class Real = double>
using LennardJonesRepulsion = Potential<dim, LennardJones, Real>;

}  // namespace dfsi::collision
