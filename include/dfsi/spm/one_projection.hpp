#pragma once
// The Smoothed Profile Method with one projection, the thesis's own form (section 5.2,
// (5-3)/(5-4)): the forcing φ (u_p − u*) / Δt enters the implicit momentum step, with the
// particle velocity field of the latest sub-iterate, so that a single projection per
// sub-iteration suffices. The loads are the reaction of that forcing.
#include "dfsi/flow/fractional_step.hpp"
#include "dfsi/spm/smoothed_profile.hpp"

namespace dfsi::spm {

template <int dim, class Real = double>
class OneProjection : public SmoothedProfile<dim, Real, OneProjection<dim, Real>> {
  using Base = SmoothedProfile<dim, Real, OneProjection<dim, Real>>;
  friend Base;
  friend coupling::CoupledStep<dim, Real, OneProjection<dim, Real>>;

 public:
  using Particle = particles::Particle<dim, Real>;
  // Its calibrated thickness (indicator.hpp): ξ/Δx = c0 + c1 σ^p / (1 + Re/Re_c).
  static constexpr CalibratedThickness calibrated_thickness{0.17, 2.24, 0.77};
  // The multiple of the correlation (3-29) this form takes for ξ when (3-29) is asked for.
  static constexpr double thickness_factor = one_projection_thickness_factor;

  OneProjection(const grid::Grid<dim, Real>& g, const Parameters<dim, Real>& parameters) : Base(g, parameters) {
    coefficient_ = grid::Field<dim, Real>(g.box(), 0);
    for (int c = 0; c < dim; ++c) forcing_[c] = grid::Field<dim, Real>(g.box(), 0);
  }

 private:
  using Base::grid_;
  using Base::loads_;
  using Base::parameters_;
  using Base::profiles_;
  using Base::times_;

  template <class Flow>
  Real sub_iteration(Flow& flow, std::vector<Particle>& particles, Real dt) {
    // (5-4): χ = η φ^k / Δt on the diagonal, χ u_p^k on the right-hand side
    {
      ScopedTimer timer(times_.forcing);
      for (std::size_t n = 0; n < particles.size(); ++n) {
        std::size_t m = 0;
        for_each_cell(profiles_[n].box, [&](int i, int j, int k) {
          const Real chi = parameters_.penalty * profiles_[n].phi[m++] / dt;
          if (chi == 0) return;
          const Vec<dim, Real> up = particles[n].trial_velocity_at(grid_.cell_centre(i, j, k));
          coefficient_(i, j, k) += chi;
          for (int c = 0; c < dim; ++c) forcing_[c](i, j, k) += chi * up[c];
        });
      }
    }
    const flow::Penalty<dim, Real> penalty{&coefficient_, &forcing_};
    flow.iterate(&penalty);
    Real body_change = 0;
    {
      ScopedTimer timer(times_.loads);
      for (std::size_t n = 0; n < particles.size(); ++n) {
        Particle& p = particles[n];
        loads_[n] = hydrodynamic_loads(flow, p, profiles_[n], dt);
        if (p.motion() != particles::Motion::Fixed)
          body_change = std::max(body_change, this->advance(p, n, dt, flow.time() + dt));
      }
    }
    {
      ScopedTimer timer(times_.forcing);
      for (auto& prof : profiles_)
        for_each_cell(prof.box, [&](int i, int j, int k) {
          coefficient_(i, j, k) = 0;
          for (int c = 0; c < dim; ++c) forcing_[c](i, j, k) = 0;
        });
    }
    ScopedTimer timer(times_.profiles);
    for (std::size_t n = 0; n < particles.size(); ++n)
      profiles_[n].evaluate(grid_, particles[n], this->xi_);  // φ^{k+1}
    return body_change;
  }

  // The reaction of the forcing (5-2): F = ρ ∫ η φ_i (u* − u_p^k) / Δt dV − ∫ φ_i ρ g dV, with
  // u* the penalised provisional velocity; T likewise about X_i. Its damping: inside the body
  // (a rigid motion has no Laplacian) u* ≈ (b + χ u_p)/(a + χ) with χ = η φ/Δt and a = α/Δt the
  // implicit coefficient, so the force density φ f falls by χ a/(a + χ) per unit of u_p.
  template <class Flow>
  Loads<dim, Real> hydrodynamic_loads(const Flow& flow, const Particle& p, const ParticleProfile<dim, Real>& prof,
                                      Real dt) const {
    const Real a = flow.implicit_coefficient(), eta = parameters_.penalty;
    return this->integrate_loads(
        p, prof,
        [&](int i, int j, int k, const Vec<dim, Real>& x) {
          Vec<dim, Real> f;
          for (int c = 0; c < dim; ++c) f[c] = flow.provisional_velocity(c)(i, j, k);
          return Vec<dim, Real>(eta * (f - p.trial_velocity_at(x)) / dt);
        },
        [&](Real phi) {
          const Real chi = eta * phi / dt;
          return chi * a / (a + chi);
        });
  }

  grid::Field<dim, Real> coefficient_;
  grid::VectorField<dim, Real> forcing_;
};

}  // namespace dfsi::spm
