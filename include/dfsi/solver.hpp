#pragma once
// A solver is a composition of components named once, in a policy bundle (DESIGN): the
// interface method, the coupling, the collision law, the domain decomposition and the flow's
// linear-solver backend. A user overrides it alias by alias:
//
//   struct Mine : dfsi::DefaultPolicies {
//     template <int d> using interface = dfsi::spm::TwoProjection<d>;
//     template <int d> using collision = MyContactLaw<d>;  // collision/none.hpp says what it has
//     using coupling = dfsi::coupling::QuasiNewton;
//   };
//   dfsi::Solver<2, Mine> solver(grid, boundaries, viscosity, spm_parameters);
//   solver.add(particle);
//   while (solver.time() < end) solver.step(solver.time_step(0.5));
//
// Runtime choices (a scene naming its method) are made once, at the edge, by instantiating
// the Solver a scene names (src/scene).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "dfsi/collision/none.hpp"
#include "dfsi/coupling/relaxation.hpp"
#include "dfsi/flow/fractional_step.hpp"
#include "dfsi/flow/step_size.hpp"
#include "dfsi/linalg/fft.hpp"
#include "dfsi/parallel/serial.hpp"
#include "dfsi/particles/particle.hpp"
#include "dfsi/particles/placement.hpp"
#include "dfsi/spm/one_projection.hpp"

namespace dfsi {

namespace coupling {
// The coupling policies: each names the Method its sub-iterations use by default.
struct Explicit {
  static constexpr Method method = Method::Explicit;
};
struct ConstantRelaxation {
  static constexpr Method method = Method::Constant;
};
struct Aitken {
  static constexpr Method method = Method::Aitken;
};
struct QuasiNewton {
  static constexpr Method method = Method::QuasiNewton;
};
}  // namespace coupling

// SPM with one projection, Aitken sub-iterations, no collisions, one rank (serial), the FFT
// backend (uniform grids).
struct DefaultPolicies {
  template <int d>
  using interface = spm::OneProjection<d>;
  template <int d>
  using collision = collision::None<d>;
  using coupling = dfsi::coupling::Aitken;
  template <int d>
  using decomposition = parallel::Serial<d>;
  using backend = linalg::Fft;
};

namespace detail {
template <class Interface, class Flow, class Particles, class = void>
struct steps_particles : std::false_type {};
template <class Interface, class Flow, class Particles>
struct steps_particles<Interface, Flow, Particles,
                       std::void_t<decltype(std::declval<Interface&>().step(std::declval<Flow&>(), std::declval<Particles&>(),
                                                                            0.0, std::declval<const coupling::Options&>()))>>
    : std::true_type {};

template <class Collision, class Particles, class Loads, class Grid, class Boundaries, class Forces, class = void>
struct adds_forces : std::false_type {};
template <class Collision, class Particles, class Loads, class Grid, class Boundaries, class Forces>
struct adds_forces<
    Collision, Particles, Loads, Grid, Boundaries, Forces,
    std::void_t<decltype(std::declval<Collision&>().add_forces(std::declval<const Particles&>(), std::declval<const Loads&>(),
                                                               std::declval<const Grid&>(), std::declval<const Boundaries&>(),
                                                               0.0, 0.0, std::declval<Forces&>())),
                decltype(std::declval<Collision&>().accept())>> : std::true_type {};
}  // namespace detail

template <int dim, class Policies = DefaultPolicies>
class Solver {
  static_assert(dim == 2 || dim == 3, "dfsi::Solver: dim is 2 or 3");

 public:
  static constexpr int dimension = dim;
  using Flow = flow::FractionalStep<dim, typename Policies::backend, double, typename Policies::template decomposition<dim>>;
  using Interface = typename Policies::template interface<dim>;
  using Particle = particles::Particle<dim>;
  using Collision = typename Policies::template collision<dim>;
  using BodyForces = std::vector<coupling::BodyForce<dim>>;
  // A force on the bodies besides the fluid's, gravity and contacts: adds to each body's entry
  // from the bodies' trial states at t.
  using UserForce = std::function<void(const std::vector<Particle>& bodies, double t, BodyForces& forces)>;
  static_assert(detail::steps_particles<Interface, Flow, std::vector<Particle>>::value,
                "dfsi::Solver: Policies::interface<dim> must have step(flow, particles, dt, coupling::Options), as "
                "spm::OneProjection and spm::TwoProjection do");
  static_assert(std::is_same<std::remove_cv_t<decltype(Policies::coupling::method)>, coupling::Method>::value,
                "dfsi::Solver: Policies::coupling must name a coupling::Method, as coupling::Aitken does");
  static_assert(!Collision::active || detail::adds_forces<Collision, std::vector<Particle>, std::vector<coupling::Loads<dim>>,
                                                          grid::Grid<dim>, grid::BoundaryConditions<dim>, BodyForces>::value,
                "dfsi::Solver: an active Policies::collision<dim> must have add_forces(bodies, loads, grid, boundaries, t, "
                "dt, forces) and accept(), as collision/none.hpp describes");

  template <class Parameters>
  Solver(const grid::Grid<dim>& g, const grid::BoundaryConditions<dim>& boundaries, double viscosity,
         const Parameters& interface_parameters)
      : flow_(g, boundaries, viscosity), interface_(g, interface_parameters) {
    options_.method = Policies::coupling::method;
    flow_.set_initial([](const Vec<dim>&) { return Vec<dim>::Zero(); });
  }

  // Particles may be added and removed between steps; their ids must stay unique. A body that
  // moves must lie inside the domain, and bodies may not overlap unless the collision law lets
  // them touch (particles/placement.hpp).
  Particle& add(Particle p) {
    for (const Particle& q : particles_)
      if (q.id() == p.id()) fail("solver: a particle with id {} is already there", p.id());
    particles::check_placement(p, particles_, flow_.grid(), Collision::active);
    particles_.push_back(std::move(p));
    return particles_.back();
  }
  void remove(int id) {
    const auto it = std::find_if(particles_.begin(), particles_.end(), [id](const Particle& p) { return p.id() == id; });
    if (it == particles_.end()) fail("solver: no particle with id {} to remove", id);
    particles_.erase(it);
  }

  // One time step of flow and particles under the bundle's coupling; returns the sub-iterations.
  // Its phases (coupling/coupled_step.hpp): 1. predict the bodies; then each pass 2. the
  // interface method's fluid pass and loads, 3. body forces (gravity, the collision law, the
  // user's forces), 4. body solve and relaxation; until converged; 5. accept.
  int step(double dt) {
    const int k = interface_.step(flow_, particles_, dt, options_,
                                  [this, dt](const std::vector<Particle>& bodies, double t, BodyForces& forces) {
                                    for (const UserForce& f : user_forces_) f(bodies, t, forces);
                                    if constexpr (Collision::active)  // last: it holds the other forces through its sub-steps
                                      collision_.add_forces(bodies, interface_.loads(), flow_.grid(), flow_.boundary_conditions(),
                                                            t, dt, forces);
                                  });
    if constexpr (Collision::active) collision_.accept();
    last_step_ = dt;
    if (!std::isfinite(flow::speed_over_spacing(flow_)))
      fail("solver: the flow became NaN at step {} (t = {:.6g})", flow_.steps(), flow_.time());
    subiterations_ += k;
    return k;
  }
  // A force of the user's, in phase 3 of every pass from now on.
  void add_force(UserForce f) { user_forces_.push_back(std::move(f)); }

  // Δt for a CFL number from the fastest of the fluid, the particles and the boundary, and the
  // speed a body starting from rest reaches under gravity in that step (which bounds Δt when
  // everything starts at rest): all in the run's own scales, so the same scene in other units
  // takes the same steps. The last step is kept while it stays within [0.7, 1] × that
  // (flow/step_size.hpp), and no longer than the interface allows (SPM's calibrated thickness).
  // Infinite when nothing moves or drives a motion and the interface sets no bound.
  double time_step(double cfl) const {
    const double h = flow_.grid().min_spacing();
    double speed = std::max(flow::speed_over_spacing(flow_) * h, flow_.boundary_speed());
    for (const Particle& p : particles_) speed = std::max(speed, double(p.state().velocity.norm()));
    // a body accelerated by a from rest reaches the CFL number cfl (a Δt · Δt / h) at Δt = √(cfl h / a)
    speed = std::max(speed, std::sqrt(cfl * h * gravity_acceleration()));
    const double target =
        std::min(speed > 0 ? cfl * h / speed : std::numeric_limits<double>::infinity(), double(interface_.max_time_step(flow_)));
    return flow::held_step(last_step_, target);
  }
  // The largest acceleration gravity gives a free body at rest: its net weight over its mass and
  // the added mass of a sphere, |g| |ρs − ρf| / (ρs + ρf/2), at most 2|g| for the lightest.
  double gravity_acceleration() const {
    const auto& prm = interface_.parameters();
    const double g = double(prm.gravity.norm()), rho = double(prm.fluid_density);
    double a = 0;
    for (const Particle& p : particles_)
      if (p.motion() == particles::Motion::Free)
        a = std::max(a, g * std::abs(double(p.density()) - rho) / (double(p.density()) + rho / 2));
    return a;
  }

  // The run's state between steps, visited with an archive (io/checkpoint.hpp): the flow's, the
  // particles' and the interface's, into a solver built alike with the same particles added.
  template <class Archive>
  void checkpoint(Archive& archive) {
    flow_.checkpoint(archive);
    interface_.checkpoint(archive, particles_);
    if constexpr (Collision::active) collision_.checkpoint(archive);
    archive.value("solver.subiterations", subiterations_);
    archive.value("solver.last_step", last_step_);
  }

  double time() const { return flow_.time(); }
  double last_step() const { return last_step_; }  // 0 before the first
  double mean_subiterations() const { return flow_.steps() ? double(subiterations_) / double(flow_.steps()) : 0; }
  Flow& flow() { return flow_; }
  const Flow& flow() const { return flow_; }
  Interface& interface() { return interface_; }
  const Interface& interface() const { return interface_; }
  Collision& collision() { return collision_; }
  std::vector<Particle>& particles() { return particles_; }
  const std::vector<Particle>& particles() const { return particles_; }
  coupling::Options& options() { return options_; }

 private:
  Flow flow_;
  Interface interface_;
  Collision collision_;
  std::vector<UserForce> user_forces_;
  std::vector<Particle> particles_;
  coupling::Options options_;
  long subiterations_ = 0;
  double last_step_ = 0;
};

}  // namespace dfsi
