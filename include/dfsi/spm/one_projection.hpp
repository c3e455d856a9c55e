#pragma once
// The Smoothed Profile Method with one projection, the thesis's own form (section 5.2,
// (5-3)/(5-4)): the forcing φ (u_p − u*) / Δt enters the momentum step, with the particle
// velocity field of the latest sub-iterate, so that a single projection per sub-iteration
// suffices. By default the penalty follows the grid's solve pointwise
// (Parameters::split_penalty), so a sub-iteration costs one solve a component and one
// projection, against 2P's two projections. The loads are the reaction of that forcing plus
// the rate of change of the momentum of the fluid inside the profile, which stands in for the
// body (hydrodynamic_loads).
#include <string>
#include <vector>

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
  // Its calibrated thickness (indicator.hpp): ξ/Δx = c0 + c1 σ^p / (1 + Re/Re_c), fitted at
  // the default penalty η = 3 (Parameters::penalty).
  static constexpr CalibratedThickness calibrated_thickness{0.14, 1.16, 0.73};
  // The multiple of the correlation (3-29) this form takes for ξ when (3-29) is asked for.
  static constexpr double thickness_factor = one_projection_thickness_factor;
  // Its forcing is the penalty on φ itself, scaled by the forcing time (penalty_coefficient).
  static constexpr bool blends_profile = false;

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

  // The momentum of the fluid that stands in for a body at one time level: that of the body's
  // own volume of fluid moving with the rigid motion that fits the fluid inside the profile
  // best (φ-weighted least squares). Taken from the fit rather than as ρ ∫ φ u dV, it does not
  // change as the sampled profile's volume and centroid change from cell to cell: a body carried
  // by a uniform stream has a constant one.
  struct InnerMomentum {
    Vec<dim, Real> momentum = Vec<dim, Real>::Zero();
    geometry::AngularVector<dim, Real> moment = geometry::AngularVector<dim, Real>::Zero();  // about centre
    Vec<dim, Real> centre = Vec<dim, Real>::Zero();                                          // the body's, at that level
  };

  // u is the fluid's velocity at the level, the profile and the body's trial state the body's.
  InnerMomentum inner_momentum(const grid::VectorField<dim, Real>& u, const Particle& p,
                               const ParticleProfile<dim, Real>& prof) const {
    using Angular = geometry::AngularVector<dim, Real>;
    const auto& s = p.body().trial();
    Real weight = 0;
    Vec<dim, Real> first = Vec<dim, Real>::Zero(), momentum = Vec<dim, Real>::Zero();
    Angular moment = Angular::Zero();
    geometry::AngularMatrix<dim, Real> inertia = geometry::AngularMatrix<dim, Real>::Zero();
    std::size_t q = 0;
    for_each_cell(prof.box, [&](int i, int j, int k) {
      const Real phi = prof.phi[q++];
      if (phi < Real(1e-12)) return;
      const Vec<dim, Real> r = grid_.cell_centre(i, j, k) - s.position;
      Vec<dim, Real> v;
      for (int c = 0; c < dim; ++c) v[c] = u[c](i, j, k);
      weight += phi;
      first += phi * r;
      momentum += phi * v;
      moment += phi * geometry::moment(r, v);
      inertia += phi * geometry::point_inertia(r);
    });
    InnerMomentum m;
    m.centre = s.position;
    if (weight == 0) return m;
    // the fit about the profile's centroid r̄: mean velocity ū and ω̄ = I_c⁻¹ Σ φ (r − r̄) × u
    const Vec<dim, Real> centroid = first / weight, mean = momentum / weight;
    const Angular spin =
        (inertia - weight * geometry::point_inertia(centroid)).inverse() * Angular(moment - geometry::moment(centroid, momentum));
    const Real rho = parameters_.fluid_density;
    m.momentum = rho * geometry::volume(p.shape()) * Vec<dim, Real>(mean - geometry::cross(spin, centroid));
    const auto unit_inertia = geometry::principal_inertia(p.shape(), Real(1));
    m.moment = rho * s.orientation.to_world(Angular(unit_inertia.cwiseProduct(s.orientation.to_body(spin))));
    return m;
  }

  // Each body's inner momenta at t^n and t^{n−1}: those of the last passes of the two steps
  // before, measured on the profile their forcing acted on (taken afresh from u^n on the moved
  // profile instead, an explicitly coupled body is measured partly on fluid not yet forced, and
  // the rate drives it). A body new to the run takes its present one, from u^n and φ^n.
  template <class Flow>
  void begin_coupled_step(Flow& flow, std::vector<Particle>& particles, Real dt) {
    Base::begin_coupled_step(flow, particles, dt);
    ScopedTimer timer(times_.loads);
    now_.resize(particles.size());
    previous_.resize(particles.size());
    pass_.resize(particles.size());
    ids_.resize(particles.size());
    for (std::size_t n = 0; n < particles.size(); ++n) {
      ids_[n] = particles[n].id();
      const History* h = history(ids_[n]);
      if (h && !h->known) h = nullptr;
      now_[n] = h ? h->now : inner_momentum(flow.velocity(), particles[n], profiles_[n]);
      previous_[n] = h ? h->previous : now_[n];
    }
  }
  // The step is accepted: its last pass's inner momenta are those at t^{n+1}.
  void end_coupled_step() {
    history_.resize(now_.size());
    for (std::size_t n = 0; n < now_.size(); ++n) history_[n] = {ids_[n], true, pass_[n], now_[n]};
  }

  // The inner momenta at t^n and t^{n−1} that the next step takes.
  template <class Archive>
  void checkpoint_method(Archive& archive, std::vector<Particle>& particles, const std::string& prefix) {
    for (const Particle& p : particles) {
      if (!history(p.id())) history_.push_back({p.id(), false, {}, {}});  // none yet: taken afresh
      History& h = *history(p.id());
      const std::string name = prefix + std::to_string(h.id) + ".inner_";
      int known = h.known;
      archive.value(name + "known", known);
      h.known = known != 0;
      for (auto* level : {&h.now, &h.previous}) {
        const std::string at = name + (level == &h.now ? "now." : "previous.");
        archive.array(at + "momentum", level->momentum.data(), dim);
        archive.array(at + "moment", level->moment.data(), std::size_t(level->moment.size()));
        archive.array(at + "centre", level->centre.data(), dim);
      }
    }
  }

  struct History {
    int id = -1;
    bool known = true;            // false: to be taken afresh from u^n and φ^n
    InnerMomentum now, previous;  // t^n, t^{n−1}
  };
  History* history(int id) {
    for (History& h : history_)
      if (h.id == id) return &h;
    return nullptr;
  }

  // χ of (5-4), η φ/Δt, which moves the fluid inside a share s = η φ/(α + η φ) of the way to
  // u_p in a step (a = α/Δt the implicit coefficient). With a forcing time τ a step Δt moves it
  // 1 − (1 − s)^{Δt/τ} (Parameters::forcing_time): χ = a ((1 + η φ/α)^{Δt/τ} − 1).
  Real penalty_coefficient(Real phi, Real a, Real dt) const {
    const Real eta_phi = parameters_.penalty * phi, share = this->share_;
    return share == 1 ? eta_phi / dt : a * std::expm1(share * std::log1p(eta_phi / (a * dt)));
  }

  // (5-4): χ on the diagonal, χ u_p^k on the right-hand side, one projection, and the loads of
  // the penalised, projected iterate.
  template <class Flow>
  void fluid_pass(Flow& flow, std::vector<Particle>& particles, Real dt) {
    const Real a = flow.implicit_coefficient();
    {
      ScopedTimer timer(times_.forcing);
      for (std::size_t n = 0; n < particles.size(); ++n) {
        std::size_t m = 0;
        for_each_cell(profiles_[n].box, [&](int i, int j, int k) {
          const Real chi = penalty_coefficient(profiles_[n].phi[m++], a, dt);
          if (chi == 0) return;
          const Vec<dim, Real> up = particles[n].trial_velocity_at(grid_.cell_centre(i, j, k));
          coefficient_(i, j, k) += chi;
          for (int c = 0; c < dim; ++c) forcing_[c](i, j, k) += chi * up[c];
        });
      }
    }
    const flow::Penalty<dim, Real> penalty{&coefficient_, &forcing_, parameters_.split_penalty};
    flow.iterate(&penalty);
    ScopedTimer timer(times_.loads);
    for (std::size_t n = 0; n < particles.size(); ++n) {
      pass_[n] = inner_momentum(flow.trial_velocity(), particles[n], profiles_[n]);
      loads_[n] = hydrodynamic_loads(flow, particles[n], profiles_[n], n, dt);
    }
  }
  // The forcing cleared, and φ^{k+1} at the bodies' new trial positions.
  template <class Flow>
  void after_bodies(Flow&, std::vector<Particle>& particles, Real) {
    {
      ScopedTimer timer(times_.forcing);
      for (auto& prof : profiles_)
        for_each_cell(prof.box, [&](int i, int j, int k) {
          coefficient_(i, j, k) = 0;
          for (int c = 0; c < dim; ++c) forcing_[c](i, j, k) = 0;
        });
    }
    ScopedTimer timer(times_.profiles);
    for (std::size_t n = 0; n < particles.size(); ++n) profiles_[n].evaluate(grid_, particles[n], this->xi_);
  }

  // The loads on the body are those on the fluid that stands in for it, which gains momentum
  // from the fluid around it (the loads asked for) and from the forcing, whose reaction
  // ρ ∫ χ (u* − u_p^k) dV the body feels (χ = η φ_i/Δt, u* the penalised provisional velocity).
  // So the body takes the reaction plus the rate of change of the inner momentum P:
  //   F = ρ ∫ χ (u* − u_p^k) dV + dP/dt − ∫ φ_i ρ g dV,
  // the rate by the step's BDF, c_0 P^{k+1} + Σ_{j≥1} c_j P^{n+1−j}, with P^{k+1} from the
  // projected iterate (what the step accepts) and each level's own profile (InnerMomentum).
  // Without the rate the body carries the inner fluid's inertia as its own, ρ_f V too heavy.
  // T likewise, each level's moment shifted to X_i^n. A fixed body's steady loads are the
  // reaction alone. Each level's P is taken on its own profile, so that the moving profile's
  // momentum flux is not a load (docs/spm.md measures the alternatives).
  // The damping is an estimate for the sub-iterations only: inside the body (a rigid motion has
  // no Laplacian) u* ≈ (b + χ u_p)/(a + χ) with a = α/Δt the implicit coefficient, so the
  // reaction falls by χ a/(a + χ) per unit of u_p.
  template <class Flow>
  Loads<dim, Real> hydrodynamic_loads(const Flow& flow, const Particle& p, const ParticleProfile<dim, Real>& prof, std::size_t n,
                                      Real dt) const {
    const Real a = flow.implicit_coefficient();
    Loads<dim, Real> l = this->integrate_loads(
        p, prof,
        [&](int i, int j, int k, const Vec<dim, Real>& x, Real phi) {
          Vec<dim, Real> f;
          for (int d = 0; d < dim; ++d) f[d] = flow.provisional_velocity(d)(i, j, k);
          // integrate_loads weighs the density by φ: χ/φ per unit velocity difference
          return Vec<dim, Real>(penalty_coefficient(phi, a, dt) / phi * (f - p.trial_velocity_at(x)));
        },
        [&](Real phi) {
          const Real chi = penalty_coefficient(phi, a, dt);
          return chi * a / (a + chi);
        });
    const auto& c = flow.bdf_coefficients();
    const Vec<dim, Real> centre = p.state().position;  // integrate_loads' torque axis
    auto add = [&](Real coefficient, const InnerMomentum& m) {
      l.force += coefficient * m.momentum;
      l.torque += coefficient * (m.moment + geometry::moment(Vec<dim, Real>(m.centre - centre), m.momentum));
    };
    add(c[0], pass_[n]);
    add(c[1], now_[n]);
    if (flow.bdf_order() > 1) add(c[2], previous_[n]);
    return l;
  }

  std::vector<InnerMomentum> now_, previous_, pass_;  // t^n, t^{n−1} and the latest pass's, of the open step
  std::vector<int> ids_;                              // the bodies of pass_
  std::vector<History> history_;                      // between steps
  grid::Field<dim, Real> coefficient_;
  grid::VectorField<dim, Real> forcing_;
};

}  // namespace dfsi::spm
