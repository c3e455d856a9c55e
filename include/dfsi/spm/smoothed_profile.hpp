#pragma once
// What both forms of the Smoothed Profile Method share: the indicator of each particle on its
// own cell box (DESIGN decision 5) and the volume integrals of the loads (3-22)/(3-23); the
// coupled time step is coupling::CoupledStep's. The forms (TwoProjection, OneProjection)
// supply one sub-iteration each.
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "dfsi/core/stopwatch.hpp"
#include "dfsi/coupling/coupled_step.hpp"
#include "dfsi/grid/field.hpp"
#include "dfsi/particles/particle.hpp"
#include "dfsi/spm/indicator.hpp"

namespace dfsi::spm {

template <int dim, class Real = double>
struct Parameters {
  // ξ of (3-15)/(3-27): the profile's width, a length (indicator.hpp); 0: the form's calibrated
  // thickness for each step's viscous Courant number (CalibratedThickness)
  Real interface_thickness = 0;
  // The particle Reynolds number the calibrated thickness is taken at; 0: Stokes flow.
  Real reynolds = 0;
  Real fluid_density = 1;
  Vec<dim, Real> gravity = Vec<dim, Real>::Zero();
  // One projection only: the forcing's strength η in η φ (u_p − u*) / Δt. The thesis's (5-3)
  // has η = 1, which moves the fluid inside a particle only ηφ/(α + ηφ) of the way to u_p in a
  // step (40% with BDF2), so that a moving body's inner fluid lags it; η = 3 moves it 67% of the
  // way, which the settling disk measured best (docs/spm.md). The calibrated thickness of
  // OneProjection is fitted at this η.
  Real penalty = 3;
  // Solve each body's equations with the loads' dependence on its own velocity where the form
  // estimates it (rigid::Damping; one projection): sub-iterations then converge for bodies far
  // lighter than the fluid. The converged step is unchanged; an explicitly coupled step becomes
  // semi-implicit in the added mass. false: the thesis's scheme.
  bool linearised_loads = true;
  // One projection only: the penalised momentum step split into the grid's constant-coefficient
  // solve and the penalty applied pointwise after it (flow::Penalty::split), one FFT solve a
  // component; false: (5-4) as written, by conjugate gradients preconditioned with that solve
  // (12–18 iterations at 512², docs/performance.md). The split step is what makes 1P cheaper
  // than 2P; its answers are the unsplit ones' within their discretisation error (docs/spm.md).
  bool split_penalty = true;
  // τ, the time the forcing is measured over. (3-24) and (5-3) force each step as a whole: 2P
  // blends a share φ of the way to u_p, 1P penalises by η φ / Δt, so the forcing's rate grows
  // as 1/Δt and the body widens into its profile as the step shrinks (by about ξ ln 2 / 2 a
  // halving, docs/spm.md): the answer does not converge in the step. τ > 0 makes the forcing a
  // rate, that of a step τ: where a step τ moves the fluid a share s of the way to u_p, a step
  // Δt moves it 1 − (1 − s)^{Δt/τ}. 2P blends by that share of φ (φ at Δt = τ, and the inside
  // kept rigid); 1P penalises so that it moves that share of s = η φ/(α + η φ). The calibrated
  // thickness is then taken at τ's viscous Courant number, fixed as the step varies. 0: the
  // thesis's, each step its own τ.
  Real forcing_time = 0;
};

// Wall time spent on the particle terms, by phase: the indicators on the particles' boxes, the
// loads (and the rigid-body update), and the forcing written into the flow's fields.
struct ParticleTimes {
  double profiles = 0, loads = 0, forcing = 0;
  double total() const { return profiles + loads + forcing; }
};

template <int dim, class Real = double>
using Loads = coupling::Loads<dim, Real>;

// The indicator of one particle on its box, (3-27) from the analytic surface function, where the
// body's trial state puts it: φ^k of (5-2) in a sub-iteration, φ^n between steps.
template <int dim, class Real>
struct ParticleProfile {
  Box<dim> box;
  std::vector<Real> phi;  // in for_each_cell order over box
  Real kept_xi = 0;       // > 0: φ is that of fixed particle kept_id, kept between steps
  Real kept_share = 1;    // and of that share
  int kept_id = -1;

  // share ≠ 1: each value is the blend weight 1 − (1 − φ)^share of a step that share of the
  // forcing time long (Parameters::forcing_time).
  void evaluate(const grid::Grid<dim, Real>& g, const particles::Particle<dim, Real>& p, Real xi, Real share = 1) {
    const bool fixed = p.motion() == particles::Motion::Fixed;
    if (fixed && xi == kept_xi && share == kept_share && p.id() == kept_id) return;  // a fixed body's φ never changes
    kept_xi = fixed ? xi : Real(0);
    kept_share = share;
    kept_id = p.id();
    const auto& s = p.body().trial();
    box = grid::cells_near(g, s.position, p.world_half_extent(), band_width(xi));
    phi.resize(std::size_t(box.count()));  // reuses its capacity: no allocation in steady use
    std::visit(
        [&](const auto& shape) {
          const Real length = shape.surface_length();
          std::size_t m = 0;
          for_each_cell(box, [&](int i, int j, int k) {
            const Vec<dim, Real> body = s.orientation.to_body(Vec<dim, Real>(g.cell_centre(i, j, k) - s.position));
            const Real value = profile(length * shape.surface(body), xi);
            phi[m++] = share == 1 ? value : -std::expm1(share * std::log1p(-value));
          });
        },
        p.shape());
  }
};

template <int dim, class Real, class Derived>
class SmoothedProfile : public coupling::CoupledStep<dim, Real, Derived> {
  using Step = coupling::CoupledStep<dim, Real, Derived>;
  friend Step;

 public:
  using Particle = particles::Particle<dim, Real>;

  SmoothedProfile(const grid::Grid<dim, Real>& g, const Parameters<dim, Real>& parameters) : Step(g), parameters_(parameters) {
    if (!(parameters.interface_thickness >= 0))
      fail("spm: the interface thickness must be positive (or 0 for the calibrated one), got {}", parameters.interface_thickness);
    if (!(parameters.reynolds >= 0))
      fail("spm: the Reynolds number of the calibrated thickness must be ≥ 0 (0: Stokes flow), got {}", parameters.reynolds);
    if (!(parameters.forcing_time >= 0))
      fail("spm: the forcing time must be positive (or 0 for each step's own), got {}", parameters.forcing_time);
  }

  const Parameters<dim, Real>& parameters() const { return parameters_; }
  // ξ of the current (or last) step.
  Real interface_thickness() const { return xi_; }
  // The longest step the interface allows: with the calibrated thickness, the step of the
  // largest viscous Courant number it was fitted for, forcing time or not (a longer step lets
  // the fluid diffuse into the body for longer than any profile was fitted for: at Re 1 a
  // settling disk fell 14% fast at ν Δt/Δx² = 3.2 with τ at 0.5, docs/spm.md).
  template <class Flow>
  Real max_time_step(const Flow& flow) const {
    if (parameters_.interface_thickness > 0) return std::numeric_limits<Real>::infinity();
    return CalibratedThickness::max_step(grid_.min_spacing(), Real(flow.viscosity()));
  }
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
  using Step::grid_;
  using Step::loads_;

  // φ^n for the first loads; later sub-iterations use the φ^k of their forcing.
  template <class Flow>
  void begin_coupled_step(Flow& flow, std::vector<Particle>& particles, Real dt) {
    const Real tau = parameters_.forcing_time;
    share_ = tau > 0 ? dt / tau : Real(1);
    const Real profile_share = Derived::blends_profile ? share_ : Real(1);
    if (parameters_.interface_thickness > 0) xi_ = parameters_.interface_thickness;
    else {
      const Real dx = grid_.min_spacing(), nu = Real(flow.viscosity());
      const Real longest = CalibratedThickness::max_step(dx, nu) * (1 + Real(1e-9));
      if (tau > longest || (tau > 0 && dt > longest))
        fail(
            "spm: the {} {} = {:.4g} gives ν {}/Δx² = {:.3g}, above the {} the calibrated thickness holds for; "
            "take it ≤ {:.4g} (max_time_step(), which dfsi::Solver::time_step keeps to), or give interface_thickness",
            tau > longest ? "forcing time" : "step", tau > longest ? "τ" : "Δt", std::max(tau, dt), tau > longest ? "τ" : "Δt",
            nu * std::max(tau, dt) / (dx * dx), CalibratedThickness::max_viscous_courant, CalibratedThickness::max_step(dx, nu));
      xi_ = Derived::calibrated_thickness(dx, nu, tau > 0 ? tau : dt, parameters_.reynolds);
    }
    profiles_.resize(particles.size());
    ScopedTimer timer(times_.profiles);
    for (std::size_t n = 0; n < particles.size(); ++n) profiles_[n].evaluate(grid_, particles[n], xi_, profile_share);
  }
  void end_coupled_step() {}
  // φ is evaluated afresh from the bodies each step: nothing of the method's to keep.
  template <class Archive>
  void checkpoint_method(Archive&, std::vector<Particle>&, const std::string&) {}

  // Phase 3 of the step (coupling/coupled_step.hpp): the bodies' weight.
  Vec<dim, Real> gravity() const { return parameters_.gravity; }

  // F = ρ ∫ φ_i f dV − ρ V g (3-22) and T = ρ ∫ r × φ_i f dV (3-23) over the particle's
  // box, for the form's force density f(i, j, k, x, φ_i) per unit mass. A form that knows how φ_i f
  // falls as the particle's velocity rises (−d(φ) per unit volume and time, d(φ) ≥ 0) gives
  // d too, for the loads' damping: D = ρ ∫ d dV, D_ω = ρ ∫ d (|r|² 1 − r rᵀ) dV.
  struct Undamped {
    Real operator()(Real) const { return 0; }
  };
  template <class ForceDensity, class DampingDensity = Undamped>
  Loads<dim, Real> integrate_loads(const Particle& p, const ParticleProfile<dim, Real>& prof, ForceDensity&& force_density,
                                   DampingDensity damping_density = {}) const {
    constexpr bool damped = !std::is_same_v<DampingDensity, Undamped>;
    Loads<dim, Real> l;
    std::size_t m = 0;
    const Vec<dim, Real> centre = p.body().current().position;
    for_each_cell(prof.box, [&](int i, int j, int k) {
      const Real phi = prof.phi[m++];
      if (phi < Real(1e-12)) return;
      const Vec<dim, Real> x = grid_.cell_centre(i, j, k);
      const Vec<dim, Real> r = x - centre;
      const Vec<dim, Real> f = phi * force_density(i, j, k, x, phi);
      l.force += f;
      l.torque += geometry::moment(r, f);
      if constexpr (damped) {
        const Real d = damping_density(phi);
        l.damping.translation += d;
        l.damping.rotation += d * geometry::point_inertia(r);
      }
    });
    const Real dv = grid_.cell_volume(), rho = parameters_.fluid_density;
    l.force = rho * dv * l.force - rho * geometry::volume(p.shape()) * parameters_.gravity;
    l.torque = rho * dv * l.torque;  // buoyancy acts through the centre of a uniform body
    // without linearised loads the body solve takes none, nor then do a contact's sub-steps
    const Real damping = parameters_.linearised_loads ? rho * dv : Real(0);
    l.damping.translation *= damping;
    l.damping.rotation *= damping;
    return l;
  }

  Parameters<dim, Real> parameters_;
  Real xi_ = 0;
  Real share_ = 1;  // Δt/τ, the share of the forcing time the step is (1 without one)
  std::vector<ParticleProfile<dim, Real>> profiles_;
  ParticleTimes times_;
};

}  // namespace dfsi::spm
