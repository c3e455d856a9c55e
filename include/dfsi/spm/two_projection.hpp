#pragma once
// The Smoothed Profile Method with two projections (the original method, (3-19)–(3-25)): each
// sub-iteration runs the particle-free flow step (4-1), takes the particles' loads from its
// velocity u* by the volume integrals (3-22)/(3-23), advances the particles, and projects the
// blended velocity u* + φ (u_p − u*) a second time.
#include "dfsi/spm/smoothed_profile.hpp"

namespace dfsi::spm {

template <int dim, class Real = double>
class TwoProjection : public SmoothedProfile<dim, Real, TwoProjection<dim, Real>> {
  using Base = SmoothedProfile<dim, Real, TwoProjection<dim, Real>>;
  friend Base;
  friend coupling::CoupledStep<dim, Real, TwoProjection<dim, Real>>;

 public:
  using Particle = particles::Particle<dim, Real>;
  // Its calibrated thickness (indicator.hpp): ξ/Δx = c0 + c1 σ^p / (1 + Re/Re_c).
  static constexpr CalibratedThickness calibrated_thickness{0.17, 1.5, 0.75};
  // The multiple of the correlation (3-29) this form takes for ξ when (3-29) is asked for.
  static constexpr double thickness_factor = 1.0;
  // Its forcing is the blend by φ, so a forcing time scales the profile (Parameters::forcing_time).
  static constexpr bool blends_profile = true;

  TwoProjection(const grid::Grid<dim, Real>& g, const Parameters<dim, Real>& parameters) : Base(g, parameters) {
    for (int c = 0; c < dim; ++c) delta_[c] = grid::Field<dim, Real>(g.box(), 0);
  }

 private:
  using Base::grid_;
  using Base::loads_;
  using Base::parameters_;
  using Base::profiles_;
  using Base::times_;

  // The first projection (the particle-free step) and the loads it gives.
  template <class Flow>
  void fluid_pass(Flow& flow, std::vector<Particle>& particles, Real) {
    flow.iterate();
    ScopedTimer timer(times_.loads);
    for (std::size_t n = 0; n < particles.size(); ++n) loads_[n] = hydrodynamic_loads(flow, particles[n], profiles_[n]);
  }
  // (3-24): u = u* + φ (u_p − u*) − ∇p_p Δt/ρ, summed over particles (3-16)/(3-17), with the
  // bodies' new velocities, on the profile the loads were measured on, so that the momentum the
  // forcing gives the fluid a moving profile sweeps into is measured by the loads of the next
  // pass (docs/spm.md); then φ^{k+1}.
  template <class Flow>
  void after_bodies(Flow& flow, std::vector<Particle>& particles, Real) {
    {
      ScopedTimer timer(times_.forcing);
      for (std::size_t n = 0; n < particles.size(); ++n) add_forcing(flow, particles[n], profiles_[n]);
    }
    flow.add_and_project(delta_);
    {
      ScopedTimer timer(times_.forcing);
      for (const auto& prof : profiles_)
        for (int c = 0; c < dim; ++c) for_each_cell(prof.box, [&](int i, int j, int k) { delta_[c](i, j, k) = 0; });
    }
    ScopedTimer timer(times_.profiles);
    for (std::size_t n = 0; n < particles.size(); ++n) profiles_[n].evaluate(grid_, particles[n], this->xi_, this->share_);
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
    const auto& c = flow.bdf_coefficients();
    const int order = flow.bdf_order();
    return this->integrate_loads(p, prof, [&](int i, int j, int k, const Vec<dim, Real>& x, Real) {
      Vec<dim, Real> f;
      for (int d = 0; d < dim; ++d) f[d] = c[0] * flow.trial_velocity(d)(i, j, k);
      for (int level = 1; level <= order; ++level) f += c[level] * p.past_velocity_at(level - 1, x);
      return f;
    });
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

  grid::VectorField<dim, Real> delta_;
};

}  // namespace dfsi::spm
