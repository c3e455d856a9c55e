#pragma once
// The Smoothed Profile Method with two projections (the original method, (3-19)–(3-25)),
// coupled explicitly or by sub-iterations (chapter 4): after the particle-free flow step gives
// u*, the hydrodynamic force and torque come from the volume integrals (3-22)/(3-23), the
// bodies are advanced, and the blended velocity u* + φ (u_p − u*) is projected again. Every
// particle works on its own cell box.
#include <vector>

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
};

template <int dim, class Real = double>
struct Loads {
  Vec<dim, Real> force = Vec<dim, Real>::Zero();                                       // hydrodynamic + buoyancy, world frame
  geometry::AngularVector<dim, Real> torque = geometry::AngularVector<dim, Real>::Zero();  // about the centre, world frame
};

// The indicator of one particle on its box, (3-27) from the analytic surface function.
template <int dim, class Real>
struct ParticleProfile {
  Box<dim> box;
  std::vector<Real> phi;  // in for_each_cell order over box

  void evaluate(const grid::Grid<dim, Real>& g, const particles::Particle<dim, Real>& p, Real xi) {
    const auto& s = p.state();
    box = cells_near(g, s.position, p.world_half_extent(), band_width(xi));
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

template <int dim, class Real = double>
class TwoProjection {
 public:
  using Particle = particles::Particle<dim, Real>;

  TwoProjection(const grid::Grid<dim, Real>& g, const Parameters<dim, Real>& parameters)
      : grid_(g), parameters_(parameters) {
    if (!(parameters.interface_thickness > 0))
      fail("spm: the interface thickness must be positive, got {}", parameters.interface_thickness);
    for (int c = 0; c < dim; ++c) delta_[c] = grid::Field<dim, Real>(g.box(), 0);
  }

  // One time step of flow and particles, explicitly coupled or by sub-iterations: each
  // sub-iteration runs the particle-free flow step (4-1), takes the loads from its velocity
  // u*, advances the bodies (relaxed), and projects the blended velocity again. Returns the
  // number of sub-iterations.
  template <class Flow>
  int step(Flow& flow, std::vector<Particle>& particles, Real dt,
           const coupling::Options& options = {coupling::Method::Explicit}) {
    for (const Particle& p : particles) check_inside(p, flow.time());
    loads_.resize(particles.size());
    profiles_.resize(particles.size());
    relaxation_.assign(particles.size(), coupling::Relaxation(options));
    for (auto& r : relaxation_) r.reset();
    flow.begin_step(dt);
    // φ^n for the first loads; later sub-iterations use the φ^k of their forcing
    for (std::size_t n = 0; n < particles.size(); ++n)
      profiles_[n].evaluate(grid_, particles[n], parameters_.interface_thickness);
    const int max_k = options.method == coupling::Method::Explicit ? 1 : options.max_subiterations;
    const Real tolerance = Real(options.velocity_tolerance(dt));
    int k = 0;
    for (; k < max_k; ++k) {
      if (k > 0) remember_iterate(flow, particles);
      flow.iterate();
      Real body_change = 0;
      for (std::size_t n = 0; n < particles.size(); ++n) {
        Particle& p = particles[n];
        loads_[n] = hydrodynamic_loads(flow, p, profiles_[n]);
        if (p.motion() != particles::Motion::Free) continue;
        body_change = std::max(body_change, advance(p, relaxation_[n], dt, loads_[n]));
      }
      // (3-24): u = u* + φ (u_p − u*) − ∇p_p Δt/ρ, summed over particles (3-16)/(3-17)
      for (std::size_t n = 0; n < particles.size(); ++n) {
        profiles_[n].evaluate(grid_, particles[n], parameters_.interface_thickness);
        add_forcing(flow, particles[n], profiles_[n]);
      }
      flow.add_and_project(delta_);
      clear_forcing();
      if (k > 0 && body_change < tolerance && (!options.converge_fluid || flow_converged(flow, options, dt))) {
        ++k;
        break;
      }
    }
    if (options.method != coupling::Method::Explicit && k >= max_k)
      fail("spm: the coupling did not converge in {} sub-iterations at t = {:.6g} (velocity tolerance {:.3e}); "
           "raise max_subiterations or epsilon, or lower the time step", max_k, flow.time(), tolerance);
    flow.accept();
    for (Particle& p : particles)
      if (p.motion() == particles::Motion::Free) p.body().accept(dt);
    return k;
  }

  const std::vector<Loads<dim, Real>>& loads() const { return loads_; }
  const Parameters<dim, Real>& parameters() const { return parameters_; }

  // Volume of the indicator of a particle (∫ φ_i dV); it approaches the shape's volume as Δx, ξ → 0.
  static Real indicator_volume(const grid::Grid<dim, Real>& g, const Particle& p, Real xi) {
    ParticleProfile<dim, Real> prof;
    prof.evaluate(g, p, xi);
    Real v = 0;
    for (Real f : prof.phi) v += f;
    return v * g.cell_volume();
  }

 private:
  void check_inside(const Particle& p, Real t) const {
    const Vec<dim, Real>& x = p.state().position;
    for (int d = 0; d < dim; ++d)
      if (!(x[d] > grid_.lower(d) && x[d] < grid_.upper(d)))
        fail("spm: particle {} is outside the domain at t = {:.6g} (centre coordinate {} = {:.6g}, domain "
             "[{:.6g}, {:.6g}]); the coupling diverged or the particle left through a boundary",
             p.id(), t, "xyz"[d], x[d], grid_.lower(d), grid_.upper(d));
  }

  // (3-22)/(3-23): F = ρ ∫ φ_i (a u* + Σ_{j≥1} c_j u_p^{n+1−j}) dV − ∫ φ_i ρ g dV, the
  // momentum the particle-free step (BDF coefficients c_j, a = c_0 = α/Δt) gives the fluid in
  // the particle's cells, measured against the particle's own velocity history. With BDF1
  // this is the thesis's (1/Δt) ρ ∫ φ_i (u* − u_p^n) dV; with BDF2 it keeps the force right
  // while the particle accelerates. Measuring against u_p rather than the fluid's history
  // there keeps the pressure impulse of the second projection, which carries the added mass.
  // T likewise about X_i.
  template <class Flow>
  Loads<dim, Real> hydrodynamic_loads(const Flow& flow, const Particle& p, const ParticleProfile<dim, Real>& prof) const {
    Loads<dim, Real> l;
    Real phi_volume = 0;
    std::size_t m = 0;
    const auto& c = flow.bdf_coefficients();
    const int order = flow.bdf_order();
    const Vec<dim, Real> centre = p.body().current().position;
    for_each_cell(prof.box, [&](int i, int j, int k) {
      const Real phi = prof.phi[m++];
      if (phi < Real(1e-12)) return;
      const Vec<dim, Real> x = grid_.cell_centre(i, j, k);
      Vec<dim, Real> f;
      for (int d = 0; d < dim; ++d) f[d] = c[0] * flow.trial_velocity(d)(i, j, k);
      for (int level = 1; level <= order; ++level) f += c[level] * p.past_velocity_at(level - 1, x);
      f *= phi;
      l.force += f;
      l.torque += geometry::moment(Vec<dim, Real>(x - centre), f);
      phi_volume += phi;
    });
    const Real dv = grid_.cell_volume(), rho = parameters_.fluid_density;
    l.force = rho * dv * l.force - rho * phi_volume * dv * parameters_.gravity;
    l.torque = rho * dv * l.torque;  // buoyancy acts through the centre of a uniform body
    return l;
  }

  // Advances a free body for the loads (with gravity) and relaxes its velocities; returns the
  // change of velocity and angular velocity from the previous sub-iterate.
  Real advance(Particle& p, coupling::Relaxation& relaxation, Real dt, const Loads<dim, Real>& l) {
    auto& body = p.body();
    const auto previous = body.trial();
    body.solve(dt, l.force + body.mass().mass * parameters_.gravity, l.torque);
    constexpr int nv = dim, nw = geometry::rotational_dofs<dim>;
    Eigen::VectorXd old(nv + nw), fresh(nv + nw);
    old << previous.velocity.template cast<double>(), previous.angular_velocity.template cast<double>();
    fresh << body.trial().velocity.template cast<double>(), body.trial().angular_velocity.template cast<double>();
    const Eigen::VectorXd relaxed = relaxation.relax(old, fresh);
    body.move(dt, relaxed.head(nv).template cast<Real>(), relaxed.tail(nw).template cast<Real>());
    return Real((relaxed - old).cwiseAbs().maxCoeff());
  }

  template <class Flow>
  void remember_iterate(const Flow& flow, const std::vector<Particle>&) {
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

  void clear_forcing() {
    for (const auto& prof : profiles_)
      for (int c = 0; c < dim; ++c) for_each_cell(prof.box, [&](int i, int j, int k) { delta_[c](i, j, k) = 0; });
  }

  template <class Flow>
  void add_forcing(const Flow& flow, const Particle& p, const ParticleProfile<dim, Real>& prof) {
    std::size_t m = 0;
    for_each_cell(prof.box, [&](int i, int j, int k) {
      const Real phi = prof.phi[m++];
      if (phi < Real(1e-12)) return;
      const Vec<dim, Real> up = p.trial_velocity_at(grid_.cell_centre(i, j, k));
      for (int c = 0; c < dim; ++c) delta_[c](i, j, k) += phi * (up[c] - flow.trial_velocity(c)(i, j, k));
    });
  }

  grid::Grid<dim, Real> grid_;
  Parameters<dim, Real> parameters_;
  grid::VectorField<dim, Real> delta_;
  std::vector<ParticleProfile<dim, Real>> profiles_;
  std::vector<Loads<dim, Real>> loads_;
  std::vector<coupling::Relaxation> relaxation_;
  grid::VectorField<dim, Real> previous_u_;
  grid::Field<dim, Real> previous_p_;
};

}  // namespace dfsi::spm
