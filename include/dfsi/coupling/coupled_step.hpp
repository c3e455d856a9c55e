#pragma once
// The time step of flow and bodies that every interface method shares (both SPM forms and SIM),
// as a list of phases (DESIGN, "Components"):
//   1. predict: the flow opens its step, the method places the bodies for it;
//   2. fluid pass: from the accepted pressure pⁿ each time (FractionalStep::restart_pressure),
//      so that a pass is a function of the bodies' velocities alone, the method imposes the
//      bodies on the flow and measures their loads (fluid and buoyancy only). Carried from
//      pass to pass, the pressure iterate also iterated the splitting of velocity and pressure,
//      a memory that Aitken's single factor could not follow (docs/spm.md, docs/sim.md);
//   3. body forces: gravity, and whatever the caller adds (a collision law, user forces);
//   4. body solve and relaxation (4-25)/(4-26), then the rest of the method's pass;
//   5. 2–4 again until the bodies' velocities change by less than ε Δt² (4-27), or once for
//      explicit coupling or when no body is free or rotating (nothing to couple); then accept.
// The method supplies, by CRTP,
//   void begin_coupled_step(Flow&, std::vector<Particle>&, Real dt)  phase 1: what the first pass needs
//   void fluid_pass(Flow&, std::vector<Particle>&, Real dt)          phase 2: fills loads_
//   void after_bodies(Flow&, std::vector<Particle>&, Real dt)        the pass after the body solve
//   Vec gravity() const                                              phase 3's weight
//   void end_coupled_step()                                           after the step is accepted
//   void checkpoint_method(Archive&, std::vector<Particle>&,         what it keeps from one step
//                          const std::string& prefix)                to the next
#include <algorithm>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "dfsi/coupling/relaxation.hpp"
#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/particles/particle.hpp"

namespace dfsi::coupling {

// The loads the interface method measures on one body, world frame, torque about its centre.
template <int dim, class Real = double>
struct Loads {
  Vec<dim, Real> force = Vec<dim, Real>::Zero();  // hydrodynamic + buoyancy
  geometry::AngularVector<dim, Real> torque = geometry::AngularVector<dim, Real>::Zero();
  rigid::Damping<dim, Real>
      damping;  // their dependence on the body's trial velocity, where the method gives it (the body solve takes it)
};

// A force and torque on a body besides the fluid's (phase 3), world frame, torque about its centre.
template <int dim, class Real = double>
struct BodyForce {
  Vec<dim, Real> force = Vec<dim, Real>::Zero();
  geometry::AngularVector<dim, Real> torque = geometry::AngularVector<dim, Real>::Zero();
  // The force holds an impulse (a contact) that jumps the velocity within the step: the body's
  // integrator starts again from its current state (BDF1), so that the step gives the whole jump
  // and the next steps' history does not carry it on as an acceleration.
  bool restart = false;
  // With a restart: where the body's path within the step ends, less where its velocity at the
  // end would have taken it over the step (BDF1's path): the timing of the jump within the step.
  Vec<dim, Real> displacement = Vec<dim, Real>::Zero();
};

// Phase 3's forces besides gravity: a callable
//   void(const std::vector<Particle>& particles, Real t, std::vector<BodyForce<dim, Real>>& forces)
// that adds to each body's entry, from the bodies' trial states at t = t^{n+1}; none by default.
struct NoBodyForces {
  template <class Particles, class Real, class Forces>
  void operator()(const Particles&, Real, Forces&) const {}
};

template <int dim, class Real, class Derived>
class CoupledStep {
 public:
  using Particle = particles::Particle<dim, Real>;

  explicit CoupledStep(const grid::Grid<dim, Real>& g) : grid_(g) {}

  // One time step of flow and bodies, the phases above; body_forces as NoBodyForces describes.
  // Returns the number of passes.
  template <class Flow, class BodyForces = NoBodyForces>
  int step(Flow& flow, std::vector<Particle>& particles, Real dt, const Options& options = {Method::Explicit},
           BodyForces&& body_forces = {}) {
    for (const Particle& p : particles)
      if (p.motion() != particles::Motion::Fixed) check_inside(p, flow.time());  // a fixed body may reach past a wall
    loads_.resize(particles.size());
    forces_.resize(particles.size());
    relaxation_.resize(particles.size(), Relaxation(options));
    for (auto& r : relaxation_) r.reset(options);  // keeps last step's storage
    const Real t_new = flow.time() + dt;
    flow.begin_step(dt);
    derived().begin_coupled_step(flow, particles, dt);  // 1
    // Without a body the fluid moves (free, or rotating under its torque) nothing is coupled: one
    // pass, unless the fluid itself is to converge.
    const bool couples = options.converge_fluid || std::any_of(particles.begin(), particles.end(), [](const Particle& p) {
                           return p.motion() == particles::Motion::Free || p.motion() == particles::Motion::Rotating;
                         });
    const bool one_pass = options.method == Method::Explicit || !couples;
    const int max_k = one_pass ? 1 : options.max_subiterations;
    const Real tolerance = Real(options.velocity_tolerance(dt));
    int k = 0;
    bool converged = one_pass;
    while (k < max_k && !(k > 1 && converged)) {
      if (k > 0 && options.converge_fluid) remember_iterate(flow);  // only the fluid test needs it
      if (k > 0) flow.restart_pressure();                           // the first pass starts from pⁿ (begin_step)
      derived().fluid_pass(flow, particles, dt);                    // 2
      add_body_forces(particles, t_new, body_forces);               // 3
      const Real body_change = solve_bodies(particles, dt, t_new);  // 4
      derived().after_bodies(flow, particles, dt);
      ++k;
      if (k > 1) converged = body_change < tolerance && (!options.converge_fluid || flow_converged(flow, options, dt));
    }
    if (!converged)
      fail(
          "coupling: no convergence in {} sub-iterations at t = {:.6g} (velocity tolerance {:.3e}); raise "
          "max_subiterations or epsilon, or lower the time step",
          max_k, flow.time(), tolerance);
    flow.accept();
    for (Particle& p : particles)
      if (p.motion() != particles::Motion::Fixed) p.body().accept(dt);
    derived().end_coupled_step();
    return k;
  }

  const std::vector<Loads<dim, Real>>& loads() const { return loads_; }
  // The longest step the method allows: none here (SPM's calibrated thickness has one).
  template <class Flow>
  Real max_time_step(const Flow&) const {
    return std::numeric_limits<Real>::infinity();
  }

  // The bodies' and the method's state between steps, visited with an archive
  // (io/checkpoint.hpp); with the flow's (FractionalStep::checkpoint) it is all a restored run
  // needs to take the steps this one would. The bodies are the run's own, set up as before.
  template <class Archive>
  void checkpoint(Archive& archive, std::vector<Particle>& particles, const std::string& prefix = "bodies.") {
    archive.same(prefix + "count", particles.size());
    for (Particle& p : particles) p.checkpoint(archive, prefix + std::to_string(p.id()) + ".");
    derived().checkpoint_method(archive, particles, prefix);
  }

 protected:
  Derived& derived() { return static_cast<Derived&>(*this); }

  void check_inside(const Particle& p, Real t) const {
    const Vec<dim, Real>& x = p.state().position;
    for (int d = 0; d < dim; ++d)
      if (!(x[d] > grid_.lower(d) && x[d] < grid_.upper(d)))
        fail(
            "coupling: particle {} is outside the domain at t = {:.6g} (centre coordinate {} = {:.6g}, domain "
            "[{:.6g}, {:.6g}]); the coupling diverged or the particle left through a boundary",
            p.id(), t, "xyz"[d], x[d], grid_.lower(d), grid_.upper(d));
  }

  // Phase 3: each body's weight, where it translates freely, and the caller's forces.
  template <class BodyForces>
  void add_body_forces(const std::vector<Particle>& particles, Real t_new, BodyForces& body_forces) {
    const Vec<dim, Real> g = derived().gravity();
    for (std::size_t n = 0; n < particles.size(); ++n) {
      const Particle& p = particles[n];
      forces_[n] = {};
      if (p.motion() == particles::Motion::Free) forces_[n].force = p.body().mass().mass * g;
    }
    if constexpr (!std::is_same_v<std::decay_t<BodyForces>, NoBodyForces>) body_forces(particles, t_new, forces_);
  }

  // Phase 4: each moving body advanced for its loads (with their damping) and forces and its
  // velocities relaxed; returns the largest change of velocity or angular
  // velocity from the previous iterate.
  Real solve_bodies(std::vector<Particle>& particles, Real dt, Real t_new) {
    Real change = 0;
    for (std::size_t n = 0; n < particles.size(); ++n)
      if (particles[n].motion() != particles::Motion::Fixed) change = std::max(change, advance(particles[n], n, dt, t_new));
    return change;
  }
  Real advance(Particle& p, std::size_t n, Real dt, Real t_new) {
    const Loads<dim, Real>& l = loads_[n];
    auto& body = p.body();
    if (p.motion() == particles::Motion::Prescribed) {
      body.set_trial(p.prescribed_state(t_new));
      return 0;
    }
    if (forces_[n].restart) body.restart();
    const auto previous = body.trial();
    const bool translates = p.motion() == particles::Motion::Free && !p.translation_held(t_new);
    const bool rotates = !p.rotation_held(t_new);
    rigid::Damping<dim, Real> damping;
    if (translates) damping.translation = l.damping.translation;
    if (rotates) damping.rotation = l.damping.rotation;
    body.solve(dt, translates ? Vec<dim, Real>(l.force + forces_[n].force) : Vec<dim, Real>::Zero(),
               rotates ? geometry::AngularVector<dim, Real>(l.torque + forces_[n].torque)
                       : geometry::AngularVector<dim, Real>::Zero(),
               damping);
    constexpr int nv = dim, nw = geometry::rotational_dofs<dim>;
    Eigen::VectorXd old(nv + nw), fresh(nv + nw);
    old << previous.velocity.template cast<double>(), previous.angular_velocity.template cast<double>();
    fresh << body.trial().velocity.template cast<double>(), body.trial().angular_velocity.template cast<double>();
    const Eigen::VectorXd relaxed = relaxation_[n].relax(old, fresh);
    body.move(dt, relaxed.head(nv).template cast<Real>(), relaxed.tail(nw).template cast<Real>());
    if (forces_[n].restart && translates) body.shift(forces_[n].displacement);
    return Real((relaxed - old).cwiseAbs().maxCoeff());
  }

  template <class Flow>
  void remember_iterate(const Flow& flow) {
    previous_u_ = flow.trial_velocity();
    previous_p_ = flow.trial_pressure();
  }
  // (4-27) for the fluid: the largest changes of velocity and pressure since the previous
  // sub-iterate, against their tolerances.
  template <class Flow>
  bool flow_converged(const Flow& flow, const Options& o, Real dt) const {
    Real du = 0, dp = 0;
    for_each_cell(grid_.box(), [&](int i, int j, int k) {
      for (int c = 0; c < dim; ++c) du = std::max(du, std::abs(flow.trial_velocity(c)(i, j, k) - previous_u_[c](i, j, k)));
      dp = std::max(dp, std::abs(flow.trial_pressure()(i, j, k) - previous_p_(i, j, k)));
    });
    return du < Real(o.velocity_tolerance(dt)) && dp < Real(o.pressure_tolerance(dt));
  }

  grid::Grid<dim, Real> grid_;
  std::vector<Loads<dim, Real>> loads_;
  std::vector<BodyForce<dim, Real>> forces_;
  std::vector<Relaxation> relaxation_;
  grid::VectorField<dim, Real> previous_u_;
  grid::Field<dim, Real> previous_p_;
};

}  // namespace dfsi::coupling
