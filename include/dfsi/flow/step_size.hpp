#pragma once
// The time step for a CFL target, changed only when it must: the previous step is kept while the
// CFL it gives stays within [0.7, 1] × the target, so that what was factored for one step size is
// reused — the momentum operator's solver, and SIM's capacitance columns, which belong to one Δt
// (a settling sphere whose step followed the flow's speed each step rebuilt them each step and
// spent its time in BiCGSTAB instead). A step that must shrink goes to 0.9 of the target's, so
// that a flow that speeds up keeps the new step until it is 11% faster.
#include <algorithm>
#include <cmath>
#include <limits>

#include "dfsi/core/box.hpp"

namespace dfsi::flow {

// max over the flow's cells of Σ_d |u_d| / h_d: the CFL number is Δt times this (NaN if u is),
// reduced over the ranks of its decomposition.
template <class Flow>
double speed_over_spacing(const Flow& flow) {
  constexpr int dim = Flow::dimension;
  double worst = 0;
  bool finite = true;
  for_each_cell(flow.decomposition().local_box(), [&](int i, int j, int k) {
    double s = 0;
    for (int d = 0; d < dim; ++d) s += std::abs(flow.velocity(d)(i, j, k)) / flow.grid().spacing(d);
    finite = finite && std::isfinite(s);
    worst = std::max(worst, s);
  });
  worst = flow.decomposition().maximum(finite ? worst : std::numeric_limits<double>::infinity());
  return std::isfinite(worst) ? worst : std::numeric_limits<double>::quiet_NaN();
}

// previous: the last step (≤ 0: none yet); target: the step at the target CFL now; a new step
// grows at most by max_growth over the previous one (the variable-step BDF2 ratio).
inline double held_step(double previous, double target, double max_growth = std::numeric_limits<double>::infinity()) {
  if (!(previous > 0)) return target;
  if (previous > target) return 0.9 * target;
  if (previous >= 0.7 * target) return previous;
  return std::min(target, max_growth * previous);
}

// The step dt cut to land on the end `remaining` away without a sliver: where one step would
// overshoot but two would not reach it, the two last steps share what is left, so none is under
// half a step (a sliver's convergence test (4-27) can be beyond round-off, and variable-step BDF
// loses accuracy at large step ratios). A step within round-off of what is left is kept as it is
// (a fixed-step run keeps its one step size, and what was factored for it). The comparisons
// allow for round-off, so that the same run in other units takes the same steps.
namespace detail {
constexpr double end_slack = 1e-9;
}
inline bool reaches_end(double dt, double remaining) { return remaining <= dt * (1 + detail::end_slack); }
inline double step_to_end(double dt, double remaining) {
  if (reaches_end(dt, remaining)) return remaining >= dt * (1 - detail::end_slack) ? dt : remaining;
  if (remaining < 2 * dt * (1 - detail::end_slack)) return remaining / 2;
  return dt;
}

}  // namespace dfsi::flow
