#pragma once
// A body force as a collision policy of dfsi::Solver (collision/none.hpp says what one has): a
// spring of constant stiffness between each moving body's bounding sphere and each wall of the
// domain (not periodic faces), active within a range of the wall. The whole of what a new law
// needs; a test bundles it with one line.
#include <vector>

#include "dfsi/coupling/coupled_step.hpp"
#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/particles/particle.hpp"

template <int dim>
struct WallSpring {
  static constexpr bool active = true;
  double stiffness = 0;  // force per unit of overlap with the range
  double range = 0;      // the gap below which the spring pushes

  void add_forces(const std::vector<dfsi::particles::Particle<dim>>& bodies, const std::vector<dfsi::coupling::Loads<dim>>&,
                  const dfsi::grid::Grid<dim>& g, const dfsi::grid::BoundaryConditions<dim>& walls, double, double,
                  std::vector<dfsi::coupling::BodyForce<dim>>& forces) const {
    for (std::size_t n = 0; n < bodies.size(); ++n) {
      if (bodies[n].motion() != dfsi::particles::Motion::Free) continue;
      const auto& x = bodies[n].body().trial().position;
      const double radius = dfsi::geometry::size(bodies[n].shape()) / 2;
      for (int d = 0; d < dim; ++d) {
        if (walls.periodic(d)) continue;
        const double below = range - (x[d] - radius - g.lower(d)), above = range - (g.upper(d) - x[d] - radius);
        if (below > 0) forces[n].force[d] += stiffness * below;
        if (above > 0) forces[n].force[d] -= stiffness * above;
      }
    }
  }
  void accept() {}  // keeps nothing from step to step
  template <class Archive>
  void checkpoint(Archive&) {}
};
