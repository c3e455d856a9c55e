#pragma once
// The boundary data of the fractional-step solver (flow/fractional_step.hpp): the velocity b(t)
// on each boundary face per component, with the ghost rules of velocity, pressure and pressure
// increment that the boundary conditions give, and what the solver's steps do with them: the
// convective outflow (3-4) with its mass correction, the Dirichlet lifting of the implicit
// viscous term, the prescribed normal face velocities.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/linalg/grid_operator.hpp"
#include "dfsi/parallel/serial.hpp"

namespace dfsi::flow {

template <int dim, class Real = double>
class BoundaryValues {
 public:
  using Point = Vec<dim, Real>;
  using BoundaryConditions = grid::BoundaryConditions<dim, Real>;

  BoundaryValues(const grid::Grid<dim, Real>& g, const BoundaryConditions& bcs) : grid_(g), bcs_(bcs) {
    bcs_.validate();
    for (int d = 0; d < dim; ++d)
      for (int s = 0; s < 2; ++s) {
        const int f = face(d, s);
        const std::ptrdiff_t n = grid_.box().slab(d, 0).count();
        for (int comp = 0; comp < dim; ++comp) {
          values_[f][comp].assign(n, Real(0));
          velocity_rules_[comp].rule[f] = bcs_.velocity_ghost(d, s, comp);
        }
        pressure_rules_.rule[f] = bcs_.pressure_ghost(d, s);
        increment_rules_.rule[f] = bcs_.pressure_increment_ghost(d, s);
      }
  }

  // Ghost rules of one velocity component with its boundary values (built on use, so that a
  // moved solver points at its own storage), and of the pressure and its increment.
  parallel::GhostRules<dim, Real> velocity_rules(int comp) const {
    parallel::GhostRules<dim, Real> r = velocity_rules_[comp];
    for (int f = 0; f < 2 * dim; ++f) r.value[f] = &values_[f][comp];
    return r;
  }
  const parallel::GhostRules<dim, Real>& pressure_rules() const { return pressure_rules_; }
  const parallel::GhostRules<dim, Real>& increment_rules() const { return increment_rules_; }
  // The linear solvers' face conditions of a velocity component and of the increment.
  std::array<linalg::Side, 2 * dim> velocity_sides(int comp) const { return sides(velocity_rules_[comp]); }
  std::array<linalg::Side, 2 * dim> increment_sides() const { return sides(increment_rules_); }

  // Convective outflows start from the initial velocity at their faces.
  void set_initial_outflow(const std::function<Point(const Point&)>& velocity) {
    for (int d = 0; d < dim; ++d)
      for (int s = 0; s < 2; ++s) {
        if (bcs_.kind(d, s) != grid::BcKind::ConvectiveOutflow) continue;
        for_each_boundary_cell(d, s, [&](std::ptrdiff_t t, int i, int j, int k) {
          const Point u = velocity(face_centre(d, s, i, j, k));
          for (int comp = 0; comp < dim; ++comp) values_[face(d, s)][comp][t] = u[comp];
        });
      }
  }

  // Boundary velocities b(t): functions of the faces at t, (3-4) on convective outflows from
  // the cell velocities u (implicit upwind, so any Δt is stable), followed by the uniform mass
  // correction.
  void update(Real t, Real dt, const grid::VectorField<dim, Real>& u) {
    Real inflow = 0, outflow_area = 0, outflow = 0;
    for (int d = 0; d < dim; ++d) {
      const Real area = grid_.cell_volume() / grid_.spacing(d);
      for (int s = 0; s < 2; ++s) {
        const auto& bc = bcs_.face(d, s);
        auto& v = values_[face(d, s)];
        const Real sign = s == 0 ? -1 : 1;  // outward normal
        switch (bc.kind) {
          case grid::BcKind::Dirichlet:
          case grid::BcKind::MovingWall:
            for_each_boundary_cell(d, s, [&](std::ptrdiff_t m, int i, int j, int k) {
              const Point b = bc.velocity(face_centre(d, s, i, j, k), t);
              for (int comp = 0; comp < dim; ++comp) v[comp][m] = b[comp];
              inflow -= sign * b[d] * area;
            });
            break;
          case grid::BcKind::ConvectiveOutflow: {
            Real bulk = 0;
            for (Real b : v[d]) bulk += sign * b;
            bulk = std::max(Real(0), bulk / Real(v[d].size()));
            const Real courant = dt > 0 ? bulk * dt / (Real(0.5) * grid_.spacing(d)) : Real(0);
            for_each_boundary_cell(d, s, [&](std::ptrdiff_t m, int i, int j, int k) {
              for (int comp = 0; comp < dim; ++comp) v[comp][m] = (v[comp][m] + courant * u[comp](i, j, k)) / (1 + courant);
              outflow += sign * v[d][m] * area;
              outflow_area += area;
            });
            break;
          }
          default: break;
        }
      }
    }
    if (outflow_area == 0) return;
    const Real correction = (inflow - outflow) / outflow_area;
    for (int d = 0; d < dim; ++d)
      for (int s = 0; s < 2; ++s)
        if (bcs_.kind(d, s) == grid::BcKind::ConvectiveOutflow)
          for (Real& b : values_[face(d, s)][d]) b += (s == 0 ? -1 : 1) * correction;
  }

  // Dirichlet data of the implicit viscous term ν∇² moved to the right-hand side (cells without
  // ghosts): the ghost 2b − u0 contributes ν 2b/h² to the boundary cell.
  void add_dirichlet_lifting(int comp, Real viscosity, Real* rhs) const {
    const Box<dim>& box = grid_.box();
    for (int d = 0; d < dim; ++d) {
      const Real w = 2 * viscosity / (grid_.spacing(d) * grid_.spacing(d));
      for (int s = 0; s < 2; ++s) {
        if (velocity_rules_[comp].rule[face(d, s)] != grid::Ghost::Dirichlet) continue;
        const auto& v = values_[face(d, s)][comp];
        for_each_boundary_cell(d, s, [&](std::ptrdiff_t m, int i, int j, int k) {
          const std::ptrdiff_t cell =
              (i - box.lo[0]) + std::ptrdiff_t(box.size(0)) * ((j - box.lo[1]) + std::ptrdiff_t(box.size(1)) * (k - box.lo[2]));
          rhs[cell] += w * v[m];
        });
      }
    }
  }

  // The boundary value itself on the faces of axis d where the boundary prescribes the normal
  // velocity (those of the faces' box: the local part of the boundary).
  void restore_prescribed_faces(grid::FaceField<dim, Real>& faces, int d) const {
    const Box<dim>& box = faces[d].box();
    for (int s = 0; s < 2; ++s) {
      if (!bcs_.normal_velocity_prescribed(d, s)) continue;
      const int index = s == 0 ? 0 : grid_.cells(d);
      if (index < box.lo[d] || index >= box.hi[d]) continue;
      const auto& v = values_[face(d, s)][d];
      const Box<dim> boundary = grid_.box().faces(d).slab(d, index);  // in the order of the value arrays
      for_each_cell(box.slab(d, index), [&](int i, int j, int k) { faces[d](i, j, k) = v[boundary.index(i, j, k)]; });
    }
  }

  bool has_outflow() const {
    for (int f = 0; f < 2 * dim; ++f)
      if (bcs_.kind(f / 2, f % 2) == grid::BcKind::ConvectiveOutflow) return true;
    return false;
  }

  // The largest speed the boundary prescribes now (inflow and moving walls).
  Real speed() const {
    Real worst = 0;
    for (int d = 0; d < dim; ++d)
      for (int s = 0; s < 2; ++s) {
        const grid::BcKind kind = bcs_.kind(d, s);
        if (kind != grid::BcKind::Dirichlet && kind != grid::BcKind::MovingWall) continue;
        const auto& v = values_[face(d, s)];
        for (std::size_t m = 0; m < v[0].size(); ++m) {
          Real squared = 0;
          for (int c = 0; c < dim; ++c) squared += v[c][m] * v[c][m];
          worst = std::max(worst, squared);
        }
      }
    return std::sqrt(worst);
  }

  // The values, visited with an archive (io/checkpoint.hpp): the outflows' carry history.
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix) {
    for (int f = 0; f < 2 * dim; ++f)
      for (int c = 0; c < dim; ++c)
        archive.array(prefix + "boundary" + std::to_string(f) + "." + std::to_string(c), values_[f][c].data(),
                      values_[f][c].size());
  }

 private:
  static int face(int axis, int side) { return 2 * axis + side; }
  static std::array<linalg::Side, 2 * dim> sides(const parallel::GhostRules<dim, Real>& rules) {
    std::array<linalg::Side, 2 * dim> s;
    for (int f = 0; f < 2 * dim; ++f)
      s[f] = rules.rule[f] == grid::Ghost::Periodic    ? linalg::Side::Periodic
             : rules.rule[f] == grid::Ghost::Dirichlet ? linalg::Side::Dirichlet
                                                       : linalg::Side::Neumann;
    return s;
  }

  // The cells just inside face (axis, side), in the order of the boundary value arrays.
  template <class F>
  void for_each_boundary_cell(int axis, int side, F&& f) const {
    const int index = side == 0 ? 0 : grid_.cells(axis) - 1;
    std::ptrdiff_t t = 0;
    for_each_cell(grid_.box().slab(axis, index), [&](int i, int j, int k) { f(t++, i, j, k); });
  }
  Point face_centre(int axis, int side, int i, int j, int k) const {
    Point x = grid_.cell_centre(i, j, k);
    x[axis] += (side == 0 ? Real(-0.5) : Real(0.5)) * grid_.spacing(axis);
    return x;
  }

  grid::Grid<dim, Real> grid_;
  BoundaryConditions bcs_;
  std::array<std::array<std::vector<Real>, dim>, 2 * dim> values_;
  std::array<parallel::GhostRules<dim, Real>, dim> velocity_rules_;
  parallel::GhostRules<dim, Real> pressure_rules_, increment_rules_;
};

}  // namespace dfsi::flow
