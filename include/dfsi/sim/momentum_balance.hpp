#pragma once
// The loads on each body as the momentum its fluid loses: over a region R of cells that holds
// the body and the rows the method replaced around it, held through the step,
//   F / ρ = −∮_∂R Π n dS − d/dt ∫_{R∖body} u dV + f (|R| − V),
//   Π = u u + p I − ν (∇u + ∇uᵀ),
// and the torque about the body's centre X the same with r × (r = x − X). The fluid's
// momentum near the wall is counted with χ(ψ), 0 in the body and rising to 1 a cell off the
// wall (ψ the body's level), and as the body's rigid motion for the rest, less the body's own:
//   ∫_{R∖body} u ≈ Σ_R (χ u + (1 − χ) u_b) ΔV − V U   (angular: less J ω),
// so that a node changing type (ghost, fresh, fluid) does so where χ is 0 and the loads do not
// jump as the body crosses cells. d/dt is the flow's BDF over the trial level and the two
// before it, each with the body where it was then. The tractions at the wall
// (GhostFluid::surface_loads) read the fit's wall gradients, which on a coarse grid miss what
// the hybrid rows take from the fluid (docs/sim.md, Findings).
#include <array>
#include <cmath>
#include <variant>
#include <vector>

#include "dfsi/coupling/coupled_step.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/grid/sampling.hpp"  // grid::detail::NotDeduced
#include "dfsi/particles/particle.hpp"
#include "dfsi/rigid/body.hpp"
#include "dfsi/sim/level_set.hpp"
#include "dfsi/sim/node_map.hpp"

namespace dfsi::sim {

// The angular momentum of a body's rigid motion per unit density of the body, world frame.
template <class Real>
geometry::AngularVector<2, Real> specific_angular_momentum(const particles::Particle<2, Real>& p,
                                                           const rigid::State<2, Real>& s) {
  return p.body().mass().inertia.cwiseProduct(s.angular_velocity) / p.density();
}
template <class Real>
Vec<3, Real> specific_angular_momentum(const particles::Particle<3, Real>& p, const rigid::State<3, Real>& s) {
  return rigid::angular_momentum(p.body().mass(), s) / p.density();
}

// The share χ of a cell at level ψ counted as its own fluid velocity.
template <class Real>
Real fluid_share(Real psi, Real h) {
  if (psi <= 0) return 0;
  if (psi >= h) return 1;
  const Real s = std::sin(Real(M_PI) / 2 * psi / h);
  return s * s;
}

// The loads (force and torque per body, into loads[b]) of the bodies at their trial states
// from the flow's iterate of the open step. R is body b's cells (nodes.owner) with level below
// `reach`: cells of a nearer body and outside the grid are outside it, so where two bodies'
// regions meet, the face between them is counted for both; reach must keep ∂R's cells and
// their neighbours in the fluid rows (beyond the hybrid band).
template <int dim, class Real, class Flow>
void momentum_balance_loads(const NodeMap<dim, Real>& nodes, const std::vector<particles::Particle<dim, Real>>& bodies,
                            const Flow& flow, Real reach, Real density, std::vector<coupling::Loads<dim, Real>>& loads) {
  using Point = Vec<dim, Real>;
  using Angular = geometry::AngularVector<dim, Real>;
  const auto& g = flow.grid();
  const Real h = g.min_spacing(), nu = flow.viscosity(), cell = g.cell_volume();
  const auto& c = flow.bdf_coefficients();
  const int levels = flow.bdf_order() + 1;
  const std::array<const grid::VectorField<dim, Real>*, 3> velocity{&flow.trial_velocity(), &flow.velocity(),
                                                                    &flow.previous_velocity()};
  const auto& u = flow.trial_velocity();
  const auto& p = flow.trial_pressure();
  loads.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const particles::Particle<dim, Real>& body = bodies[b];
    const std::array<rigid::State<dim, Real>, 3> state{body.body().trial(), body.body().past(0), body.body().past(1)};
    const Point centre = state[0].position;
    const Box<dim>& box = nodes.box(b);
    auto in_region = [&](const std::array<int, 3>& n) {
      if (!box.contains(n[0], n[1], n[2])) return false;
      const std::ptrdiff_t m = nodes.index(n[0], n[1], n[2]);
      return nodes.owner(m) == int(b) && nodes.level(m) < reach;
    };
    // the body's rigid velocity at x at level n (0 the trial state, then the accepted ones)
    auto rigid_at = [&](int n, const Point& x) { return n == 0 ? body.trial_velocity_at(x) : body.past_velocity_at(n - 1, x); };
    auto at = [&](int comp, const std::array<int, 3>& n) { return u[std::size_t(comp)](n[0], n[1], n[2]); };
    Point force = Point::Zero();
    Angular torque = Angular::Zero();
    std::array<Point, 3> momentum{};  // Σ_R (χ u + (1 − χ) u_b) ΔV at each level
    std::array<Angular, 3> angular{};
    for (int j = 0; j < 3; ++j) {
      momentum[std::size_t(j)] = Point::Zero();
      angular[std::size_t(j)] = Angular::Zero();
    }
    Real region_volume = 0;
    std::visit(
        [&](const auto& shape) {
          for_each_cell(box, [&](int i, int j, int k) {
            const std::array<int, 3> P{i, j, k};
            if (!in_region(P)) return;
            region_volume += cell;
            const Point x = g.cell_centre(i, j, k), r = x - centre;
            for (int n = 0; n < levels; ++n) {
              const auto& s = state[std::size_t(n)];
              const Real chi = fluid_share(level(shape, s, x), h);
              Point m = (1 - chi) * rigid_at(n, x);
              const auto& v = *velocity[std::size_t(n)];
              if (chi > 0)
                for (int a = 0; a < dim; ++a) m[a] += chi * v[std::size_t(a)](i, j, k);
              momentum[std::size_t(n)] += cell * m;
              angular[std::size_t(n)] += cell * geometry::moment(r, m);
            }
            for (int a = 0; a < dim; ++a)
              for (int s : {-1, 1}) {
                std::array<int, 3> Q = P;
                Q[std::size_t(a)] += s;
                if (in_region(Q)) continue;
                const Real step = g.spacing(a), area = cell / step;
                const Real p_face = g.box().contains(Q[0], Q[1], Q[2]) ? (p(i, j, k) + p(Q[0], Q[1], Q[2])) / 2 : p(i, j, k);
                const Real u_normal = (at(a, P) + at(a, Q)) / 2;
                Point flux;  // Π n, n = s e_a
                for (int comp = 0; comp < dim; ++comp) {
                  const Real du_dn = (at(comp, Q) - at(comp, P)) / step;  // s ∂u_comp/∂x_a
                  Real dun_dx = s * du_dn;                                // ∂u_a/∂x_comp
                  if (comp != a) {
                    std::array<int, 3> Pp = P, Pm = P, Qp = Q, Qm = Q;
                    ++Pp[std::size_t(comp)];
                    --Pm[std::size_t(comp)];
                    ++Qp[std::size_t(comp)];
                    --Qm[std::size_t(comp)];
                    dun_dx = (at(a, Pp) - at(a, Pm) + at(a, Qp) - at(a, Qm)) / (4 * g.spacing(comp));
                  }
                  flux[comp] = (at(comp, P) + at(comp, Q)) / 2 * u_normal * s - nu * (du_dn + s * dun_dx);
                }
                flux[a] += p_face * s;
                Point face = x;
                face[a] += s * step / 2;
                force -= density * area * flux;
                torque -= density * area * geometry::moment(Point(face - centre), flux);
              }
          });
        },
        body.shape());
    // less the body's own motion (V U; J ω + (X − X_trial) × V U about the trial centre), then d/dt
    const Real volume = geometry::volume(body.shape());
    for (int n = 0; n < levels; ++n) {
      const auto& s = state[std::size_t(n)];
      const Point own = volume * s.velocity;
      force -= density * c[std::size_t(n)] * (momentum[std::size_t(n)] - own);
      torque -= density * c[std::size_t(n)] *
                (angular[std::size_t(n)] - Angular(specific_angular_momentum(body, s)) -
                 geometry::moment(Point(s.position - centre), own));
    }
    force += density * flow.body_force() * (region_volume - volume);
    loads[b].force = force;
    loads[b].torque = torque;
  }
}

// The momentum of all the fluid per unit density, counted as momentum_balance_loads counts it:
// each cell's velocity, near and in each body (its accepted state) with the share χ and the
// body's rigid motion for the rest, less the bodies' own V U. In a periodic box its rate is
// minus the sum of the loads; for bodies more than two cells apart.
template <int dim, class Real>
Vec<dim, Real> fluid_momentum(const grid::Grid<dim, Real>& g,
                              const typename grid::detail::NotDeduced<grid::VectorField<dim, Real>>::type& u,
                              const std::vector<particles::Particle<dim, Real>>& bodies) {
  using Point = Vec<dim, Real>;
  const Real h = g.min_spacing();
  Point momentum = Point::Zero();
  for_each_cell(g.box(), [&](int i, int j, int k) {
    for (int a = 0; a < dim; ++a) momentum[a] += u[std::size_t(a)](i, j, k);
  });
  for (const auto& body : bodies) {
    const auto& s = body.state();
    std::visit(
        [&](const auto& shape) {
          for_each_cell(grid::cells_near(g, s.position, body.world_half_extent(), 2 * h), [&](int i, int j, int k) {
            const Point x = g.cell_centre(i, j, k);
            const Real rest = 1 - fluid_share(level(shape, s, x), h);
            if (rest == 0) return;
            const Point rigid = body.velocity_at(x);
            for (int a = 0; a < dim; ++a) momentum[a] += rest * (rigid[a] - u[std::size_t(a)](i, j, k));
          });
        },
        body.shape());
    momentum -= s.velocity * (geometry::volume(body.shape()) / g.cell_volume());
  }
  return momentum * g.cell_volume();
}

}  // namespace dfsi::sim
