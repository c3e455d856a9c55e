#pragma once
// The Galilean check of a moving body: in a box periodic every way (8 × 4, or 8 × 4 × 4), a
// cylinder or a sphere (D = 1) moving at V = 1 through fluid at rest is the fixed body in fluid
// moving at −V, seen from a moving frame, so the two drag histories must agree to the
// discretisation error of a moving interface. The difference measures what a body crossing
// cells adds: the spurious force of nodes changing type (fresh, hybrid, ghost, solid), at so
// many cells crossed a step.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::moving_frame {

using namespace dfsi;

struct Case {
  int dimension = 2;  // 2: a cylinder, 3: a sphere
  int cells_per_diameter = 16;
  double cells_per_step = 0.25;  // V Δt / Δx
  double reynolds = 100;
  double end_time = 2;  // in D / V
  methods::Method method{methods::Interface::Sim};
  sim::PressureGhost pressure_ghost = sim::PressureGhost::WallMomentum;
  double hybrid_cells_a_step = sim::GhostFluid<2>::Options{}.hybrid_cells_a_step;  // 0: the thesis's blend
  sim::LoadsFrom sim_loads = sim::Parameters<2>{}.loads;                           // SIM: tractions or momentum balance
};

struct Result {
  std::vector<double> moving, fixed;  // C_D after each step
  double mean_difference = 0;         // of moving − fixed over the last three quarters of the run
  double median_difference = 0;       // ... its median: a bias, where the mean may be spikes'
  double spurious_rms = 0;            // RMS of moving − fixed about that mean
  double largest_difference = 0;
  // the mean of moving − fixed of the rate at which the whole fluid gains momentum along the
  // motion (sim::fluid_momentum), as C_D: what a Galilean flow gives the same in both frames
  double fluid_momentum_difference = NAN;
  double wall_seconds = 0;
  // false when the moving run blew up (the difference exceeds any drag of an impulsive start)
  bool ran() const { return largest_difference < 1e4; }
  double fixed_at_end() const { return fixed.empty() ? NAN : fixed.back(); }
};

// One run: the body moving (true) or fixed in the moving stream; C_D after every step, up to the
// step where the run blew up, if it did.
// The fluid's momentum along the motion after each step goes to `momentum`, as C_D · t.
template <int dim>
std::vector<double> drag_history_in(const Case& c, bool moving, double& seconds, std::vector<double>& momentum) {
  const double V = 1, h = 1.0 / c.cells_per_diameter;
  std::array<int, dim> cells;
  cells.fill(4 * c.cells_per_diameter);
  cells[0] = 8 * c.cells_per_diameter;
  Vec<dim> upper = Vec<dim>::Constant(4);
  upper[0] = 8;
  grid::Grid<dim> g(cells, Vec<dim>::Zero(), upper);
  grid::BoundaryConditions<dim> bc;
  for (int axis = 0; axis < dim; ++axis) bc.set_axis(axis, grid::BoundaryCondition<dim>::periodic());
  const Vec<dim> stream = -V * Vec<dim>::UnitX();
  const double area = dim == 2 ? 1.0 : M_PI / 4;  // the body's frontal area (D = 1)
  methods::Settings<dim> settings;
  settings.reynolds = c.reynolds;
  settings.cfl = c.cells_per_step;
  settings.sim.ghost.pressure_ghost = c.pressure_ghost;
  settings.sim.ghost.hybrid_cells_a_step = c.hybrid_cells_a_step;
  settings.sim.loads = c.sim_loads;
  return methods::with_solver(c.method, g, bc, V / c.reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    solver.flow().set_initial([&](const Vec<dim>&) { return moving ? Vec<dim>::Zero() : stream; });
    rigid::State<dim> start;
    start.position = Vec<dim>::Constant(2);
    if (moving)
      solver.add(particles::Particle<dim>(0, geometry::Sphere<dim>{0.5}, 1.0, [start, stream](double t) {
        auto s = start;
        s.velocity = -stream;
        s.position -= stream * t;
        return s;
      }));
    else solver.add(particles::Particle<dim>(0, geometry::Sphere<dim>{0.5}, 1.0, start, particles::Motion::Fixed));
    const double dt = c.cells_per_step * h / V;
    std::vector<double> cd;
    RunSettings<Solver> run;
    run.end_time = double(long(c.end_time / dt + 0.5)) * dt;
    run.step = [dt](const Solver&) { return dt; };
    run.progress_seconds = 1e9;
    run.observe = [&](const Solver& s) {
      // the drag opposes the motion relative to the fluid: −x
      if (s.flow().steps() == 0) return;
      cd.push_back(-2 * s.interface().loads()[0].force[0] / area);
      momentum.push_back(2 * sim::fluid_momentum(s.flow().grid(), s.flow().velocity(), s.particles())[0] / area);
    };
    try {
      seconds += dfsi::run(solver, run).wall_seconds;
    } catch (const dfsi::Error&) {
      if (cd.empty()) throw;  // not a blow-up: it never ran
    }
    return cd;
  });
}

inline std::vector<double> drag_history(const Case& c, bool moving, double& seconds, std::vector<double>& momentum) {
  if (c.dimension != 2 && c.dimension != 3) fail("moving frame: the dimension is 2 or 3, not {}", c.dimension);
  return c.dimension == 2 ? drag_history_in<2>(c, moving, seconds, momentum) : drag_history_in<3>(c, moving, seconds, momentum);
}

inline Result run(const Case& c) {
  Result r;
  std::vector<double> moving_momentum, fixed_momentum;
  r.moving = drag_history(c, true, r.wall_seconds, moving_momentum);
  r.fixed = drag_history(c, false, r.wall_seconds, fixed_momentum);
  const std::size_t n = r.fixed.size(), first = n / 4;
  if (r.moving.size() < n) {  // the moving run blew up
    r.mean_difference = r.median_difference = r.spurious_rms = r.largest_difference = INFINITY;
    return r;
  }
  double sum = 0, squares = 0;
  std::vector<double> differences;
  for (std::size_t i = first; i < n; ++i) {
    const double d = r.moving[i] - r.fixed[i];
    sum += d;
    squares += d * d;
    r.largest_difference = std::max(r.largest_difference, std::abs(d));
    differences.push_back(d);
  }
  auto middle = differences.begin() + std::ptrdiff_t(differences.size() / 2);
  std::nth_element(differences.begin(), middle, differences.end());
  r.median_difference = *middle;
  const double count = double(n - first);
  r.mean_difference = sum / count;
  r.spurious_rms = std::sqrt(std::max(0.0, squares / count - r.mean_difference * r.mean_difference));
  // the same window's change of the momentum over its duration
  const double dt = c.cells_per_step / c.cells_per_diameter;  // V = 1
  if (first > 0)
    r.fluid_momentum_difference =
        ((moving_momentum[n - 1] - moving_momentum[first - 1]) - (fixed_momentum[n - 1] - fixed_momentum[first - 1])) /
        (count * dt);
  return r;
}

}  // namespace dfsi::cases::moving_frame
