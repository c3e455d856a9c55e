#pragma once
// The collision policy of dfsi::Solver when bodies do not touch (the default): a law joins phase
// 3 of the step (coupling/coupled_step.hpp) as a type with
//   static constexpr bool active = true;
//   void add_forces(const std::vector<particles::Particle<dim>>& bodies,
//                   const std::vector<coupling::Loads<dim>>& loads, const grid::Grid<dim>&,
//                   const grid::BoundaryConditions<dim>&, double t, double dt,
//                   std::vector<coupling::BodyForce<dim>>& forces)
// that adds each body's contact force and torque over the step from t − dt to t (forces holds
// the weight and the user's forces, loads the fluid's, of this pass); void accept(), called once
// the step is accepted; and checkpoint(archive) for what it keeps from step to step
// (io/checkpoint.hpp). collision/soft_sphere.hpp is one. None has active = false, and the solver
// compiles the calls away.
namespace dfsi::collision {

template <int dim>
struct None {
  static constexpr bool active = false;
};

}  // namespace dfsi::collision
