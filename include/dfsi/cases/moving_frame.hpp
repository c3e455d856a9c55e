#pragma once
// The Galilean check of a moving body: in a box periodic both ways, a cylinder (D = 1) moving at
// V = 1 through fluid at rest is the fixed cylinder in fluid moving at −V, seen from a moving
// frame, so the two drag histories must agree to the discretisation error of a moving
// interface. The difference measures what a body crossing cells adds: the spurious force of
// nodes changing type (fresh, hybrid, ghost, solid), at so many cells crossed a step.
#include <cmath>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::moving_frame {

using namespace dfsi;

struct Case {
  int cells_per_diameter = 16;
  double cells_per_step = 0.25;  // V Δt / Δx
  double reynolds = 100;
  double end_time = 2;  // in D / V
  methods::Method method{methods::Interface::Sim};
  sim::PressureGhost pressure_ghost = sim::PressureGhost::WallMomentum;
  double hybrid_cells_a_step = sim::GhostFluid<2>::Options{}.hybrid_cells_a_step;  // 0: the thesis's blend
};

struct Result {
  std::vector<double> moving, fixed;  // C_D after each step
  double mean_difference = 0;         // of moving − fixed over the last three quarters of the run
  double spurious_rms = 0;            // RMS of moving − fixed about that mean
  double largest_difference = 0;
  double wall_seconds = 0;
  // false when the moving run blew up (the difference exceeds any drag of an impulsive start)
  bool ran() const { return largest_difference < 1e4; }
  double fixed_at_end() const { return fixed.empty() ? NAN : fixed.back(); }
};

// One run: the body moving (true) or fixed in the moving stream; C_D after every step, up to the
// step where the run blew up, if it did.
inline std::vector<double> drag_history(const Case& c, bool moving, double& seconds) {
  const double V = 1, h = 1.0 / c.cells_per_diameter;
  grid::Grid<2> g({8 * c.cells_per_diameter, 4 * c.cells_per_diameter}, Vec<2>(0, 0), Vec<2>(8, 4));
  grid::BoundaryConditions<2> bc;
  bc.set_axis(0, grid::BoundaryCondition<2>::periodic()).set_axis(1, grid::BoundaryCondition<2>::periodic());
  methods::Settings<2> settings;
  settings.reynolds = c.reynolds;
  settings.cfl = c.cells_per_step;
  settings.sim.ghost.pressure_ghost = c.pressure_ghost;
  settings.sim.ghost.hybrid_cells_a_step = c.hybrid_cells_a_step;
  return methods::with_solver(c.method, g, bc, V / c.reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    solver.flow().set_initial([&](const Vec<2>&) { return moving ? Vec<2>(0, 0) : Vec<2>(-V, 0); });
    rigid::State<2> start;
    start.position = Vec<2>(2, 2);
    if (moving)
      solver.add(particles::Particle<2>(0, geometry::Sphere<2>{0.5}, 1.0, [start, V](double t) {
        auto s = start;
        s.position[0] += V * t;
        s.velocity = Vec<2>(V, 0);
        return s;
      }));
    else solver.add(particles::Particle<2>(0, geometry::Sphere<2>{0.5}, 1.0, start, particles::Motion::Fixed));
    const double dt = c.cells_per_step * h / V;
    std::vector<double> cd;
    RunSettings<Solver> run;
    run.end_time = double(long(c.end_time / dt + 0.5)) * dt;
    run.step = [dt](const Solver&) { return dt; };
    run.progress_seconds = 1e9;
    run.observe = [&](const Solver& s) {
      // the drag opposes the motion relative to the fluid: −x
      if (s.flow().steps() > 0) cd.push_back(-2 * s.interface().loads()[0].force[0]);
    };
    try {
      seconds += dfsi::run(solver, run).wall_seconds;
    } catch (const dfsi::Error&) {
      if (cd.empty()) throw;  // not a blow-up: it never ran
    }
    return cd;
  });
}

inline Result run(const Case& c) {
  Result r;
  r.moving = drag_history(c, true, r.wall_seconds);
  r.fixed = drag_history(c, false, r.wall_seconds);
  const std::size_t n = r.fixed.size(), first = n / 4;
  if (r.moving.size() < n) {  // the moving run blew up
    r.mean_difference = r.spurious_rms = r.largest_difference = INFINITY;
    return r;
  }
  double sum = 0, squares = 0;
  for (std::size_t i = first; i < n; ++i) {
    const double d = r.moving[i] - r.fixed[i];
    sum += d;
    squares += d * d;
    r.largest_difference = std::max(r.largest_difference, std::abs(d));
  }
  const double count = double(n - first);
  r.mean_difference = sum / count;
  r.spurious_rms = std::sqrt(std::max(0.0, squares / count - r.mean_difference * r.mean_difference));
  return r;
}

}  // namespace dfsi::cases::moving_frame
