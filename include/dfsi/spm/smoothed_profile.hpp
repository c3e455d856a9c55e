#pragma once
// What both forms of the Smoothed Profile Method share: the indicator of each particle on its
// own cell box (DESIGN decision 5), the loop of sub-iterations of a time step with relaxation
// of the particles' velocities and the convergence test (4-25)–(4-27), and the particles'
// update. The forms (TwoProjection, OneProjection) supply one sub-iteration each.
#include <type_traits>
#include <vector>

#include "dfsi/core/stopwatch.hpp"
#include "dfsi/coupling/relaxation.hpp"
#include "dfsi/grid/field.hpp"
#include "dfsi/particles/particle.hpp"
#include "dfsi/spm/indicator.hpp"

namespace dfsi::spm {

template <int dim, class Real = double>
struct Parameters {
  Real interface_thickness = 0;  // ξ of (3-15)/(3-27), in length units
  Real fluid_density = 1;
  Vec<dim, Real> gravity = Vec<dim, Real>::Zero();
  // One projection only: the forcing's strength η in η φ (u_p − u*) / Δt. The thesis's (5-3)
  // has η = 1, which moves the fluid inside a particle only φ/(α + φ) of the way to u_p in a
  // step (40% with BDF2); a larger η enforces the rigid motion more tightly.
  Real penalty = 1;
  // Solve each body's equations with the loads' dependence on its own velocity where the form
  // estimates it (rigid::Damping; one projection): sub-iterations then converge for bodies far
  // lighter than the fluid. The converged step is unchanged; an explicitly coupled step becomes
  // semi-implicit in the added mass. false: the thesis's scheme.
  bool linearised_loads = true;
};

// Wall time spent on the particle terms, by phase: the indicators on the particles' boxes, the
// loads (and the rigid-body update), and the forcing written into the flow's fields.
struct ParticleTimes {
  double profiles = 0, loads = 0, forcing = 0;
  double total() const { return profiles + loads + forcing; }
};

template <int dim, class Real = double>
struct Loads {
  Vec<dim, Real> force = Vec<dim, Real>::Zero();                                       // hydrodynamic + buoyancy, world frame
  geometry::AngularVector<dim, Real> torque = geometry::AngularVector<dim, Real>::Zero();  // about the centre, world frame
  rigid::Damping<dim, Real> damping;  // their dependence on the body's trial velocity, where the form gives it
};

// The indicator of one particle on its box, (3-27) from the analytic surface function.
template <int dim, class Real>
struct ParticleProfile {
  Box<dim> box;
  std::vector<Real> phi;  // in for_each_cell order over box
  Real kept_xi = 0;  // > 0: φ is that of fixed particle kept_id, kept between steps
  int kept_id = -1;

  void evaluate(const grid::Grid<dim, Real>& g, const particles::Particle<dim, Real>& p, Real xi) {
    const bool fixed = p.motion() == particles::Motion::Fixed;
    if (fixed && xi == kept_xi && p.id() == kept_id) return;  // a fixed body's φ never changes
    kept_xi = fixed ? xi : Real(0);
    kept_id = p.id();
    const auto& s = p.state();
    box = grid::cells_near(g, s.position, p.world_half_extent(), band_width(xi));
    phi.resize(std::size_t(box.count()));  // reuses its capacity: no allocation in steady use
    std::visit(
        [&](const auto& shape) {
          std::size_t m = 0;
          for_each_cell(box, [&](int i, int j, int k) {
            const Vec<dim, Real> body = s.orientation.to_body(Vec<dim, Real>(g.cell_centre(i, j, k) - s.position));
            phi[m++] = profile(shape.surface(body), xi);
          });
        },
        p.shape());
  }
};

template <int dim, class Real, class Derived>
class SmoothedProfile {
 public:
  using Particle = particles::Particle<dim, Real>;

  SmoothedProfile(const grid::Grid<dim, Real>& g, const Parameters<dim, Real>& parameters)
      : grid_(g), parameters_(parameters) {
    if (!(parameters.interface_thickness > 0))
      fail("spm: the interface thickness must be positive, got {}", parameters.interface_thickness);
  }

  // One time step of flow and particles, explicitly coupled (one pass) or by sub-iterations
  // until (4-27) holds; each pass is the form's sub_iteration(). Returns the number of passes.
  template <class Flow>
  int step(Flow& flow, std::vector<Particle>& particles, Real dt,
           const coupling::Options& options = {coupling::Method::Explicit}) {
    for (const Particle& p : particles)
      if (p.motion() != particles::Motion::Fixed) check_inside(p, flow.time());  // a fixed body may reach past a wall
    loads_.resize(particles.size());
    profiles_.resize(particles.size());
    relaxation_.resize(particles.size(), coupling::Relaxation(options));
    for (auto& r : relaxation_) r.reset(options);  // keeps last step's storage
    flow.begin_step(dt);
    // φ^n for the first loads; later sub-iterations use the φ^k of their forcing
    {
      ScopedTimer timer(times_.profiles);
      for (std::size_t n = 0; n < particles.size(); ++n)
        profiles_[n].evaluate(grid_, particles[n], parameters_.interface_thickness);
    }
    const int max_k = options.method == coupling::Method::Explicit ? 1 : options.max_subiterations;
    const Real tolerance = Real(options.velocity_tolerance(dt));
    int k = 0;
    bool converged = options.method == coupling::Method::Explicit;
    while (k < max_k && !(k > 1 && converged)) {
      if (k > 0 && options.converge_fluid) remember_iterate(flow);  // only the fluid test needs it
      const Real body_change = static_cast<Derived&>(*this).sub_iteration(flow, particles, dt);
      ++k;
      if (k > 1) converged = body_change < tolerance && (!options.converge_fluid || flow_converged(flow, options, dt));
    }
    if (!converged)
      fail("spm: the coupling did not converge in {} sub-iterations at t = {:.6g} (velocity tolerance {:.3e}); "
           "raise max_subiterations or epsilon, or lower the time step", max_k, flow.time(), tolerance);
    flow.accept();
    for (Particle& p : particles)
      if (p.motion() != particles::Motion::Fixed) p.body().accept(dt);
    return k;
  }

  const std::vector<Loads<dim, Real>>& loads() const { return loads_; }
  const Parameters<dim, Real>& parameters() const { return parameters_; }
  const ParticleTimes& particle_times() const { return times_; }

  // Volume of the indicator of a particle (∫ φ_i dV); it approaches the shape's volume as Δx, ξ → 0.
  static Real indicator_volume(const grid::Grid<dim, Real>& g, const Particle& p, Real xi) {
    ParticleProfile<dim, Real> prof;
    prof.evaluate(g, p, xi);
    Real v = 0;
    for (Real f : prof.phi) v += f;
    return v * g.cell_volume();
  }

 protected:
  void check_inside(const Particle& p, Real t) const {
    const Vec<dim, Real>& x = p.state().position;
    for (int d = 0; d < dim; ++d)
      if (!(x[d] > grid_.lower(d) && x[d] < grid_.upper(d)))
        fail("spm: particle {} is outside the domain at t = {:.6g} (centre coordinate {} = {:.6g}, domain "
             "[{:.6g}, {:.6g}]); the coupling diverged or the particle left through a boundary",
             p.id(), t, "xyz"[d], x[d], grid_.lower(d), grid_.upper(d));
  }

  // Advances a free body for the loads (with gravity) and relaxes its velocities; returns the
  // change of velocity and angular velocity from the previous sub-iterate.
  Real advance(Particle& p, coupling::Relaxation& relaxation, Real dt, const Loads<dim, Real>& l, Real t_new) {
    auto& body = p.body();
    if (p.motion() == particles::Motion::Prescribed) {
      body.set_trial(p.prescribed_state(t_new));
      return 0;
    }
    const auto previous = body.trial();
    const bool translates = p.motion() == particles::Motion::Free;
    const bool rotates = !p.rotation_held(t_new);
    rigid::Damping<dim, Real> damping;
    if (parameters_.linearised_loads) {
      if (translates) damping.translation = l.damping.translation;
      if (rotates) damping.rotation = l.damping.rotation;
    }
    body.solve(dt, translates ? Vec<dim, Real>(l.force + body.mass().mass * parameters_.gravity) : Vec<dim, Real>::Zero(),
               rotates ? l.torque : geometry::AngularVector<dim, Real>::Zero(), damping);
    constexpr int nv = dim, nw = geometry::rotational_dofs<dim>;
    Eigen::VectorXd old(nv + nw), fresh(nv + nw);
    old << previous.velocity.template cast<double>(), previous.angular_velocity.template cast<double>();
    fresh << body.trial().velocity.template cast<double>(), body.trial().angular_velocity.template cast<double>();
    const Eigen::VectorXd relaxed = relaxation.relax(old, fresh);
    body.move(dt, relaxed.head(nv).template cast<Real>(), relaxed.tail(nw).template cast<Real>());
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
  bool flow_converged(const Flow& flow, const coupling::Options& o, Real dt) const {
    Real du = 0, dp = 0;
    for_each_cell(grid_.box(), [&](int i, int j, int k) {
      for (int c = 0; c < dim; ++c) du = std::max(du, std::abs(flow.trial_velocity(c)(i, j, k) - previous_u_[c](i, j, k)));
      dp = std::max(dp, std::abs(flow.trial_pressure()(i, j, k) - previous_p_(i, j, k)));
    });
    return du < Real(o.velocity_tolerance(dt)) && dp < Real(o.pressure_tolerance(dt));
  }

  // F = ρ ∫ φ_i f dV − ∫ φ_i ρ g dV (3-22) and T = ρ ∫ r × φ_i f dV (3-23) over the particle's
  // box, for the form's force density f(i, j, k, x) per unit mass. A form that knows how φ_i f
  // falls as the particle's velocity rises (−d(φ) per unit volume and time, d(φ) ≥ 0) gives
  // d too, for the loads' damping: D = ρ ∫ d dV, D_ω = ρ ∫ d (|r|² 1 − r rᵀ) dV.
  struct Undamped {
    Real operator()(Real) const { return 0; }
  };
  template <class ForceDensity, class DampingDensity = Undamped>
  Loads<dim, Real> integrate_loads(const Particle& p, const ParticleProfile<dim, Real>& prof,
                                   ForceDensity&& force_density, DampingDensity damping_density = {}) const {
    constexpr bool damped = !std::is_same_v<DampingDensity, Undamped>;
    Loads<dim, Real> l;
    Real phi_sum = 0;
    std::size_t m = 0;
    const Vec<dim, Real> centre = p.body().current().position;
    for_each_cell(prof.box, [&](int i, int j, int k) {
      const Real phi = prof.phi[m++];
      if (phi < Real(1e-12)) return;
      const Vec<dim, Real> x = grid_.cell_centre(i, j, k);
      const Vec<dim, Real> r = x - centre;
      const Vec<dim, Real> f = phi * force_density(i, j, k, x);
      l.force += f;
      l.torque += geometry::moment(r, f);
      phi_sum += phi;
      if constexpr (damped) {
        const Real d = damping_density(phi);
        l.damping.translation += d;
        l.damping.rotation += d * geometry::point_inertia(r);
      }
    });
    const Real dv = grid_.cell_volume(), rho = parameters_.fluid_density;
    l.force = rho * dv * l.force - rho * phi_sum * dv * parameters_.gravity;
    l.torque = rho * dv * l.torque;  // buoyancy acts through the centre of a uniform body
    l.damping.translation *= rho * dv;
    l.damping.rotation *= rho * dv;
    return l;
  }

  grid::Grid<dim, Real> grid_;
  Parameters<dim, Real> parameters_;
  std::vector<ParticleProfile<dim, Real>> profiles_;
  std::vector<Loads<dim, Real>> loads_;
  std::vector<coupling::Relaxation> relaxation_;
  ParticleTimes times_;
  grid::VectorField<dim, Real> previous_u_;
  grid::Field<dim, Real> previous_p_;
};

}  // namespace dfsi::spm
