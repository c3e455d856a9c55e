#pragma once
// The collision policy of dfsi::Solver when bodies do not touch (the default): a law joins phase
// 3 of the step (coupling/coupled_step.hpp) as a type with
//   static constexpr bool active = true;
//   void add_forces(const std::vector<particles::Particle<dim>>& bodies, const grid::Grid<dim>&,
//                   const grid::BoundaryConditions<dim>&, double t,
//                   std::vector<coupling::BodyForce<dim>>& forces)
// that adds each body's contact force and torque from the bodies' trial states at t. None has
// active = false, and the solver compiles the call away.
namespace dfsi::collision {

template <int dim>
struct None {
  static constexpr bool active = false;
};

}  // namespace dfsi::collision
