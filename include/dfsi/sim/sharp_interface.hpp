#pragma once
// The sharp-interface method as an interface policy of dfsi::Solver, beside spm::OneProjection
// and spm::TwoProjection: the coupled step of coupling::CoupledStep with the flow iterated
// through the ghost-fluid boundary (ghost_fluid.hpp) and the loads from the momentum balance of
// the fluid around each body (momentum_balance.hpp) or from the surface tractions.
// The nodes and extrapolation rows are placed once a step, for the bodies where they will be at
// its end (prescribed; free ones with their velocities held), and held through its
// sub-iterations, whose passes change only the walls' velocities: a body moving within the step
// would flip nodes between fluid and ghost from one pass to the next, and the loads would jump,
// so that sub-iterations could not converge (docs/sim.md). The geometry is then explicit for a
// free body, second order in the step; its velocity is not.
#include <string>
#include <vector>

#include "dfsi/coupling/coupled_step.hpp"
#include "dfsi/sim/ghost_fluid.hpp"
#include "dfsi/sim/momentum_balance.hpp"

namespace dfsi::sim {

// What the bodies' loads are read from: the momentum the fluid around each body loses
// (momentum_balance.hpp), or the tractions at its surface (GhostFluid::surface_loads). The
// balance is what the flow does; on coarse grids the tractions miss what the hybrid rows take
// from the fluid, and a free disk falls 5–6% fast by them on 8 cells per diameter where by the
// balance it is within 1.6% (docs/sim.md, Findings).
enum class LoadsFrom { Tractions, MomentumBalance };

template <int dim, class Real = double>
struct Parameters {
  typename GhostFluid<dim, Real>::Options ghost;  // hybridisation, basis, cloud radius, solver tolerance
  LoadsFrom loads = LoadsFrom::MomentumBalance;
  Real fluid_density = 1;
  Vec<dim, Real> gravity = Vec<dim, Real>::Zero();
};

template <int dim, class Real = double>
class SharpInterface : public coupling::CoupledStep<dim, Real, SharpInterface<dim, Real>> {
  using Step = coupling::CoupledStep<dim, Real, SharpInterface<dim, Real>>;
  friend Step;

 public:
  using Particle = particles::Particle<dim, Real>;
  using SurfaceLoads = typename GhostFluid<dim, Real>::SurfaceLoads;

  SharpInterface(const grid::Grid<dim, Real>& g, const Parameters<dim, Real>& parameters)
      : Step(g), parameters_(parameters), ghost_(g, parameters.ghost) {}

  const Parameters<dim, Real>& parameters() const { return parameters_; }
  const GhostFluid<dim, Real>& ghost_fluid() const { return ghost_; }
  // The last pass's tractions per body, pressure and viscous parts apart.
  const std::vector<SurfaceLoads>& surface_loads() const { return surface_; }

 private:
  using Step::loads_;

  static bool moves(const Particle& p) { return p.motion() != particles::Motion::Fixed; }

  template <class Flow>
  void begin_coupled_step(Flow& flow, std::vector<Particle>& particles, Real dt) {
    flow.embed(&ghost_);
    bool moved = ids(particles) != built_for_;
    for (Particle& p : particles)
      if (p.motion() == particles::Motion::Prescribed) {
        p.body().set_trial(p.prescribed_state(flow.time() + dt));  // the wall where the flow's new level sees it
        moved = true;
      } else if (moves(p)) {
        // placed where it will be with its velocity held over the step (the BDF kinematics), so
        // that the held placement lags the converged one by O(Δt²), not by V Δt
        const auto& now = p.state();
        p.body().move(dt, now.velocity, now.angular_velocity);
        moved = true;
      }
    if (moved) rebuild(particles, dt);
  }

  // The flow through the ghost-fluid boundary and the loads of Parameters::loads; the
  // tractions are measured either way (their pressure and viscous parts).
  template <class Flow>
  void fluid_pass(Flow& flow, std::vector<Particle>& particles, Real) {
    flow.iterate();
    const Real rho = parameters_.fluid_density;
    surface_ = ghost_.surface_loads(particles, flow.trial_velocity(), flow.trial_pressure(), flow.viscosity(), rho);
    if (parameters_.loads == LoadsFrom::MomentumBalance) {
      // ∂R's cells and their neighbours beyond the hybrid band (or a cell off the wall without one)
      const Real h = flow.grid().min_spacing();
      momentum_balance_loads(ghost_.node_map(), particles, flow, std::max(ghost_.threshold(), h) + h, rho, loads_);
    } else {
      for (std::size_t n = 0; n < particles.size(); ++n) {
        loads_[n].force = surface_[n].force();
        loads_[n].torque = surface_[n].torque();
      }
    }
    for (std::size_t n = 0; n < particles.size(); ++n)
      loads_[n].force -= rho * geometry::volume(particles[n].shape()) * parameters_.gravity;  // buoyancy
  }
  // The next pass's wall velocities, at the held placement.
  template <class Flow>
  void after_bodies(Flow&, std::vector<Particle>& particles, Real dt) {
    for (const Particle& p : particles)
      if (moves(p)) {
        ghost_.update_wall(particles, dt);
        return;
      }
  }
  Vec<dim, Real> gravity() const { return parameters_.gravity; }

  void end_coupled_step() { ghost_.accept(); }

  // The accepted levels (for the next step's fresh nodes); the rows are rebuilt at the next step.
  template <class Archive>
  void checkpoint_method(Archive& archive, std::vector<Particle>&, const std::string& prefix) {
    ghost_.checkpoint(archive, prefix + "sim.");
    built_for_ = {-1};
  }

  static std::vector<int> ids(const std::vector<Particle>& particles) {
    std::vector<int> v;
    for (const Particle& p : particles) v.push_back(p.id());
    return v;
  }
  void rebuild(const std::vector<Particle>& particles, Real dt) {
    ghost_.update(particles, dt);
    built_for_ = ids(particles);
  }

  Parameters<dim, Real> parameters_;
  GhostFluid<dim, Real> ghost_;
  std::vector<SurfaceLoads> surface_;
  std::vector<int> built_for_{-1};  // the ids of the bodies the rows are for
};

}  // namespace dfsi::sim
