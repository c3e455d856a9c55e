#pragma once
// Time loop with CFL step control, a progress line, periodic output and loud failure: a NaN
// or a CFL above the limit stops the run with the step it happened at, after the last good
// output was written (outputs are written atomically, so that file is complete).
#include <algorithm>
#include <cmath>
#include <functional>

#include "dfsi/core/box.hpp"
#include "dfsi/core/error.hpp"
#include "dfsi/core/progress.hpp"
#include "dfsi/flow/step_size.hpp"

namespace dfsi::flow {

struct RunOptions {
  double end_time = 1;
  double cfl = 0.5;       // target CFL of the adaptive step
  double dt_initial = 0;  // 0: from the CFL of the initial field (or dt_max)
  double dt_max = 1e30;
  double max_step_growth = 1.2;  // keeps the variable-step BDF2 ratio well inside its stability
  bool fixed_dt = false;         // keep dt_initial (convergence studies)
  double cfl_limit = 2.0;        // above this the run is diverging
  double output_interval = 0;    // 0: no periodic output
  double progress_seconds = 2.0;
  bool quiet = false;
  double steady_tolerance = 0;   // > 0: stop once max |Δu| / Δt over a check interval is below
  double steady_interval = 1.0;  // time between steadiness checks
};

struct RunSummary {
  long steps = 0;
  double time = 0;
  double max_cfl = 0;
  int outputs = 0;
  bool steady = false;
  double last_change_rate = 0;  // max |Δu| / Δt at the last steadiness check
};

// Solver is a flow (FractionalStep): step(dt), time(), steps(), last_iterations(), velocity(),
// grid() and decomposition().
template <class Solver>
RunSummary run(Solver& solver, const RunOptions& o, const std::function<void(const Solver&, int frame)>& output = {}) {
  RunSummary summary;
  Progress progress(o.end_time, o.progress_seconds);
  progress.set_start_time(solver.time());
  const double eps = 1e-12 * std::max(1.0, std::abs(o.end_time));
  double dt = o.dt_initial;
  if (dt <= 0) {
    const double s = speed_over_spacing(solver);
    dt = s > 0 ? o.cfl / s : o.dt_max;
  }
  dt = std::min(dt, o.dt_max);
  if (!(dt > 0) || !std::isfinite(dt)) fail("run: no usable initial time step (got {})", dt);
  double next_output = solver.time() + o.output_interval;
  auto previous = solver.velocity();
  double next_check = solver.time() + o.steady_interval, last_check = solver.time();
  if (output) output(solver, summary.outputs++);
  for (bool last = !(solver.time() < o.end_time - eps); !last;) {
    const double remaining = o.end_time - solver.time(), step_dt = step_to_end(dt, remaining);
    last = reaches_end(step_dt, remaining);
    solver.step(step_dt);
    const double s = speed_over_spacing(solver);
    const double cfl = s * step_dt;
    if (!std::isfinite(s))
      fail(
          "run: the velocity became NaN or infinite at step {} (t = {:.6g}); the last good "
          "output is kept",
          solver.steps(), solver.time());
    if (cfl > o.cfl_limit)
      fail(
          "run: CFL {:.3g} exceeds the limit {:.3g} at step {} (t = {:.6g}): the run is "
          "diverging; reduce the time step or the CFL target; the last good output is kept",
          cfl, o.cfl_limit, solver.steps(), solver.time());
    summary.max_cfl = std::max(summary.max_cfl, cfl);
    if (!o.fixed_dt && s > 0) dt = std::min(held_step(dt, o.cfl / s, o.max_step_growth), o.dt_max);
    if (output && o.output_interval > 0 && solver.time() >= next_output - eps) {
      output(solver, summary.outputs++);
      next_output += o.output_interval;
    }
    if (!o.quiet) progress.update(solver.steps(), solver.time(), step_dt, cfl, solver.last_iterations());
    if (o.steady_tolerance > 0 && solver.time() >= next_check - eps) {
      double change = 0;
      const auto& u = solver.velocity();
      for (std::size_t c = 0; c < u.size(); ++c)
        for_each_cell(solver.grid().box(),
                      [&](int i, int j, int k) { change = std::max(change, std::abs(u[c](i, j, k) - previous[c](i, j, k))); });
      summary.last_change_rate = change / (solver.time() - last_check);
      previous = u;
      last_check = solver.time();
      next_check += o.steady_interval;
      if (summary.last_change_rate < o.steady_tolerance) {
        summary.steady = true;
        break;
      }
    }
  }
  if (!o.quiet)
    progress.update(solver.steps(), solver.time(), dt, dt * speed_over_spacing(solver), solver.last_iterations(), true);
  summary.steps = solver.steps();
  summary.time = solver.time();
  return summary;
}

}  // namespace dfsi::flow
