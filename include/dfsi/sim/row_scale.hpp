#pragma once
// The scale of a replaced row of the sharp-interface method (ghost_fluid.hpp): c (1 − α_H) on
// the grid's row and c α_H S on the extrapolation (GhostFluidOptions::hybrid_cells_a_step).
// Ghost and fresh rows (α_H = 1) are the extrapolation alone with S the grid row's diagonal D.
// The factor c = D / ((1 − α_H) D + α_H S), which leaves the solution alone, gives every row the
// grid's diagonal, so that the grid's solver stays a good preconditioner where S is far below D
// (docs/sim.md, Components).
#include <vector>

#include "dfsi/linalg/grid_operator.hpp"

namespace dfsi::sim {

template <int dim, class Real = double>
struct RowScale {
  Real diagonal = 0, spatial = 0;
  const std::vector<Real>* crossing_rate = nullptr;  // r per body
  RowScale(const linalg::GridOperator<dim, Real>& op, const std::vector<Real>& rates) : crossing_rate(&rates) {
    for (int d = 0; d < dim; ++d) spatial += 2 * op.laplacian / (op.spacing[d] * op.spacing[d]);
    diagonal = op.diagonal + spatial;
  }
  // S of a row with blend α_H of body b: the spatial diagonal + a min(1, (r/a)²), a the time
  // derivative's part of the diagonal and r its part at the step Δt_H of body b
  // (GhostFluidOptions::hybrid_cells_a_step): the thesis's a at steps of Δt_H or more, falling
  // as Δt below, so that a moving body tends to the fixed body's blend as the step shrinks.
  Real strength(Real alpha, int body) const {
    if (alpha == 1) return diagonal;
    const Real a = diagonal - spatial, r = (*crossing_rate)[std::size_t(body)];
    return spatial + (a <= r ? a : r * r / a);
  }
  struct Weights {
    Real grid, extrapolation;
  };
  Weights weights(Real alpha, int body) const {
    const Real S = strength(alpha, body), c = diagonal / ((1 - alpha) * diagonal + alpha * S);
    return {c * (1 - alpha), c * alpha * S};
  }
};

}  // namespace dfsi::sim
