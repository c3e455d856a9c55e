#pragma once
// The Smoothed Profile Method with two projections (the original method, (3-19)–(3-25)),
// explicitly coupled: after the particle-free flow step gives u*, the hydrodynamic force and
// torque come from the volume integrals (3-22)/(3-23) with the indicator and particle velocity
// of the old time level, the bodies are advanced, and the blended velocity
// u* + φ (u_p^{n+1} − u*) is projected again. Every particle works on its own cell box.
#include <vector>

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

  // One time step of flow and particles.
  template <class Flow>
  void step(Flow& flow, std::vector<Particle>& particles, Real dt) {
    flow.step(dt);
    const Real a = flow.implicit_coefficient();
    loads_.resize(particles.size());
    profiles_.resize(particles.size());
    for (std::size_t n = 0; n < particles.size(); ++n) {
      Particle& p = particles[n];
      check_inside(p, flow.time());
      profiles_[n].evaluate(grid_, p, parameters_.interface_thickness);  // φ^n
      loads_[n] = hydrodynamic_loads(flow, p, profiles_[n], a);
      if (p.motion() == particles::Motion::Free) {
        const Real mass = p.body().mass().mass;
        p.body().solve(dt, loads_[n].force + mass * parameters_.gravity, loads_[n].torque);
        p.body().accept(dt);
      }
    }
    // (3-24): u^{n+1} = u* + φ (u_p^{n+1} − u*) − ∇p_p Δt/ρ, summed over particles (3-16)/(3-17)
    for (std::size_t n = 0; n < particles.size(); ++n) {
      profiles_[n].evaluate(grid_, particles[n], parameters_.interface_thickness);  // φ^{n+1}
      add_forcing(flow, particles[n], profiles_[n]);
    }
    flow.add_and_project(delta_);
    for (const auto& prof : profiles_)
      for (int c = 0; c < dim; ++c) for_each_cell(prof.box, [&](int i, int j, int k) { delta_[c](i, j, k) = 0; });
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

  // (3-22)/(3-23): F = a ρ ∫ φ_i (u* − u_p) dV − ∫ φ_i ρ g dV, with a = α/Δt (the force that
  // the BDF momentum equation associates with the velocity change) and T likewise about X_i.
  template <class Flow>
  Loads<dim, Real> hydrodynamic_loads(const Flow& flow, const Particle& p, const ParticleProfile<dim, Real>& prof,
                                      Real a) const {
    Loads<dim, Real> l;
    Real phi_volume = 0;
    std::size_t m = 0;
    const Vec<dim, Real> centre = p.state().position;
    for_each_cell(prof.box, [&](int i, int j, int k) {
      const Real phi = prof.phi[m++];
      if (phi < Real(1e-12)) return;
      const Vec<dim, Real> x = grid_.cell_centre(i, j, k);
      Vec<dim, Real> du;
      for (int c = 0; c < dim; ++c) du[c] = flow.velocity(c)(i, j, k);
      du -= p.velocity_at(x);
      const Vec<dim, Real> f = phi * du;
      l.force += f;
      l.torque += geometry::moment(Vec<dim, Real>(x - centre), f);
      phi_volume += phi;
    });
    const Real dv = grid_.cell_volume(), rho = parameters_.fluid_density;
    l.force = a * rho * dv * l.force - rho * phi_volume * dv * parameters_.gravity;
    l.torque = a * rho * dv * l.torque;  // buoyancy acts through the centre of a uniform body
    return l;
  }

  template <class Flow>
  void add_forcing(const Flow& flow, const Particle& p, const ParticleProfile<dim, Real>& prof) {
    std::size_t m = 0;
    for_each_cell(prof.box, [&](int i, int j, int k) {
      const Real phi = prof.phi[m++];
      if (phi < Real(1e-12)) return;
      const Vec<dim, Real> up = p.velocity_at(grid_.cell_centre(i, j, k));
      for (int c = 0; c < dim; ++c) delta_[c](i, j, k) += phi * (up[c] - flow.velocity(c)(i, j, k));
    });
  }

  grid::Grid<dim, Real> grid_;
  Parameters<dim, Real> parameters_;
  grid::VectorField<dim, Real> delta_;
  std::vector<ParticleProfile<dim, Real>> profiles_;
  std::vector<Loads<dim, Real>> loads_;
};

}  // namespace dfsi::spm
