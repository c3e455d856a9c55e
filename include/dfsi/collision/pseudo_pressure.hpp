#pragma once
// The Pseudo Pressure Collision Model (PPCM) of thesis 6.4: where a body's overlapping function
// ψ_i (6-4) lies inside another's field, the overlap dψ = ψ − ψ_i gives a distance
// η = (ξ/2) ln((1 + dψ) / (1 − dψ)) (6-30) and a repulsive pressure p_r = ε_P η² where η
// exceeds the threshold ρ (6-32). Added to the fluid's pressure, it acts on body i as the
// pressure does in the projection, −∫ ψ_i ∇p_r dV = ∫ p_r ∇ψ_i dV, and on its moment likewise;
// a wall has its own field, behind it. Normal forces only (no friction), and no contact
// history. Advanced in a fixed number of sub-steps per fluid step with the fluid's load held
// (collision/sub_stepped.hpp); the pairs come from its cell list, which sums the same integral as
// the field where no more than two fields overlap at a node (the assumption of 6.3.3).
#include <algorithm>
#include <cmath>
#include <vector>

#include "dfsi/collision/overlap.hpp"
#include "dfsi/collision/parameters.hpp"
#include "dfsi/collision/sub_stepped.hpp"

namespace dfsi::collision {

template <int dim, class Real = double>
class PseudoPressureLaw {
 public:
  using Moving = MovingBody<dim, Real>;
  struct Pair {
    int a = 0, b = 0;  // ids; b < 0: the wall on face −1 − b
    int touched = -1;
    static constexpr std::size_t fields = 0;
    void pack(std::vector<Real>&) const {}
    void unpack(const Real*) {}
  };

  PseudoPressureLaw() = default;
  explicit PseudoPressureLaw(const PseudoPressureParameters& p) : parameters_(p) { parameters_.validate(); }
  const PseudoPressureParameters& parameters() const { return parameters_; }

  Real margin(Real /*largest*/, const grid::Grid<dim, Real>& /*g*/) const { return 2 * reach(); }
  int substeps(Real, const std::vector<Moving>&, Real, const std::vector<Pair>&) const { return parameters_.substeps; }

  void touch(Moving& a, Moving* b, int face, Real plane, const grid::Grid<dim, Real>& g,
             const grid::BoundaryConditions<dim, Real>& /*walls*/, Real /*t*/, int substep, Real /*h*/, Pair& p) const {
    const Real xi = Real(parameters_.thickness), ra = reach();
    const Field fa{a.placed(), xi}, fb{b ? b->placed() : fa.body, xi};
    const Wall<Real> wall{face / 2, face % 2, plane};
    const Real ha = fa.body.bounding_radius() + ra;
    Vec<dim, Real> lo = a.position.array() - ha, hi = a.position.array() + ha;
    if (b) {
      const Real hb = fb.body.bounding_radius() + ra;
      lo = lo.cwiseMax(Vec<dim, Real>(b->position.array() - hb));
      hi = hi.cwiseMin(Vec<dim, Real>(b->position.array() + hb));
    } else if (wall.side) {
      lo[wall.axis] = std::max(lo[wall.axis], plane - ra);
    } else {
      hi[wall.axis] = std::min(hi[wall.axis], plane + ra);
    }
    Vec<dim, Real> force_a = Vec<dim, Real>::Zero(), force_b = Vec<dim, Real>::Zero();
    geometry::AngularVector<dim, Real> torque_a = geometry::AngularVector<dim, Real>::Zero(), torque_b = torque_a;
    const Real cell = g.cell_volume();
    for_each_node(g, lo, hi, [&](const Vec<dim, Real>& x) {
      const Real da = fa.body.signed_distance(x);
      const Real psi_a = fa.psi(da);
      if (psi_a < Real(parameters_.cutoff)) return;
      const Real db = b ? fb.body.signed_distance(x) : wall.behind(x);
      const Real psi_b = fb.psi(db);
      if (psi_b < Real(parameters_.cutoff)) return;
      // on a: the pressure of b's overlap over a's field's gradient; on b the reverse
      const Vec<dim, Real> fa_node = cell * pressure(psi_b) * fa.gradient(x, da);
      force_a += fa_node;
      torque_a += geometry::moment(Vec<dim, Real>(x - a.position), fa_node);
      if (b) {
        const Vec<dim, Real> fb_node = cell * pressure(psi_a) * fb.gradient(x, db);
        force_b += fb_node;
        torque_b += geometry::moment(Vec<dim, Real>(x - b->position), fb_node);
      }
    });
    if (force_a.squaredNorm() == 0 && force_b.squaredNorm() == 0) return;
    renew(p, substep);
    a.touched = true;
    a.contact_force += force_a, a.contact_torque += torque_a;
    if (b) b->touched = true, b->contact_force += force_b, b->contact_torque += torque_b;
  }

 private:
  // A body's overlapping function (6-4) and its gradient.
  struct Field {
    Placed<dim, Real> body;
    Real thickness;
    Real psi(Real distance) const { return (std::tanh(distance / thickness) + 1) / 2; }
    Vec<dim, Real> gradient(const Vec<dim, Real>& x, Real distance) const {
      const Real sech = 1 / std::cosh(distance / thickness);
      return -sech * sech / (2 * thickness) * body.outward_normal(x);
    }
  };
  // How far outside a body its field exceeds the cut-off: ξ atanh(1 − 2ε).
  Real reach() const { return Real(parameters_.thickness) * std::atanh(1 - 2 * Real(parameters_.cutoff)); }
  // (6-30), (6-32): the pseudo pressure where the other field is dψ.
  Real pressure(Real overlap) const {
    const Real eta = Real(parameters_.thickness) * std::atanh(std::min(overlap, Real(1) - Real(1e-12)));
    return eta > Real(parameters_.threshold) ? Real(parameters_.stiffness) * eta * eta : Real(0);
  }

  PseudoPressureParameters parameters_;
};

// The PPCM collision policy of dfsi::Solver.
template <int dim, class Real = double>
class PseudoPressure : public SubSteppedContacts<dim, PseudoPressureLaw<dim, Real>, Real> {
 public:
  PseudoPressure() = default;
  explicit PseudoPressure(const PseudoPressureParameters& p)
      : SubSteppedContacts<dim, PseudoPressureLaw<dim, Real>, Real>(PseudoPressureLaw<dim, Real>(p)) {}
  const PseudoPressureParameters& parameters() const { return this->law().parameters(); }
};

}  // namespace dfsi::collision
