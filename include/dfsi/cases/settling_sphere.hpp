#pragma once
// A sphere (d = 1, ρs/ρf = 10) settling from rest in a closed box of fluid (thesis section
// 3.2.3.1): gravity is set so that the drag law (3-28) balances the net weight at U = 1,
// Re = 30 (g = ¾ C_D(30) U² / ((ρs/ρf − 1) d), Froude number U²/(g d) = 5.63 as in the thesis),
// so the terminal velocity should come out as 1. The same for a disk (2D) in a closed channel,
// at any Re and density ratio, given the C_D that balances its net weight: that of the fixed
// disk in the disk's frame (the stream U = 1 between walls moving with it, bluff_body with the
// channel's half width), so that a disk that moves as the fixed one feels it ends at U = 1.
#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/diagnostics/drag_law.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::settling_sphere {

using namespace dfsi;
struct Case {
  int dimension = 3;  // 2: a disk in a channel
  double reynolds = 30, density_ratio = 10;
  // C_D at U = 1 that the net weight balances; 0: (3-28)'s at Re, the sphere's in an unbounded
  // stream. A disk needs one.
  double drag_coefficient = 0;
  int cells_per_diameter = 6;
  methods::Method method;  // SPM 2P with ξ from (3-29) unless set
  coupling::Method coupling = coupling::Method::Explicit;
  double width = 15, height = 40;  // the sphere starts 8 d below the lid and stops 4 d above the floor
  double end_time = 40, cfl = 0.2;
  // SPM: the forcing measured over the step of this CFL number at U = 1, whatever the step
  // (spm::Parameters::forcing_time = forcing_cfl Δx / U); 0: each step's own, the thesis's.
  double forcing_cfl = 0;
  double hybrid_cells_a_step = sim::GhostFluid<3>::Options{}.hybrid_cells_a_step;  // SIM's blend C_H
  sim::LoadsFrom sim_loads = sim::Parameters<3>{}.loads;                           // SIM: tractions or momentum balance
  // The fall history (t, z, fall speed, distance off the axis), written row by row so that a run that dies keeps it. Empty: none.
  std::filesystem::path csv;
  Checkpoints checkpoint;  // none unless given a path; a rerun goes on from the one it finds
};

struct Sample {
  double t, z, w;   // z: the height (y in 2D), w: the fall speed, −dz/dt
  double off_axis;  // the centre's distance from the box's vertical axis, where it starts
};

struct Result {
  std::vector<Sample> history;
  long steps = 0;
  double subiterations_a_step = 0;
  double wall_seconds = 0;
};

// The terminal velocity of a fall: the speed at the end, or its time mean over the last
// `average` (trapezoidal over the steps), and how fast the speed still changed over the last 2
// time units (NaN with too short a history).
struct Terminal {
  double speed, change;
};
inline Terminal terminal_velocity(const std::vector<Sample>& history, double average = 0) {
  if (history.empty()) fail("settling body: no fall to take a terminal velocity from");
  const Sample& last = history.back();
  auto first_within = [&](double span) {  // the first sample no earlier than span before the last
    std::size_t i = history.size() - 1;
    while (i > 0 && history[i - 1].t >= last.t - span) --i;
    return i;
  };
  const std::size_t before = first_within(2);
  Terminal v{last.w, before + 1 < history.size() ? (last.w - history[before].w) / (last.t - history[before].t) : NAN};
  if (average > 0) {
    const std::size_t first = first_within(average);
    double area = 0;
    for (std::size_t i = first + 1; i < history.size(); ++i)
      area += 0.5 * (history[i].w + history[i - 1].w) * (history[i].t - history[i - 1].t);
    if (last.t > history[first].t) v.speed = area / (last.t - history[first].t);
  }
  return v;
}

// What a checkpoint must match: everything of the case but its end, which a restarted run may
// move, and where its files go.
inline std::string checkpoint_key(const Case& c) {
  return fmt::format(
      "settling {}D, Re {:g}, density ratio {:g}, C_D {:g}, d/dx {}, {}, coupling {}, box {:g} x {:g}, "
      "CFL {:g}, C_H {:g}, forcing CFL {:g}, SIM loads {}",
      c.dimension, c.reynolds, c.density_ratio, c.drag_coefficient, c.cells_per_diameter, methods::name(c.method),
      int(c.coupling), c.width, c.height, c.cfl, c.hybrid_cells_a_step, c.forcing_cfl, int(c.sim_loads));
}

// The fall from rest in dimension dim; on_step(t) is called after every step of this process (a
// run resumed from a checkpoint calls it for the steps after it only).
template <int dim, class OnStep>
Result run_in(const Case& c, OnStep&& on_step) {
  if (!(c.density_ratio > 1)) fail("settling body: the density ratio must exceed 1, got {}", c.density_ratio);
  if (dim == 2 && !(c.drag_coefficient > 0)) fail("settling disk: give the C_D that balances its net weight");
  const double h = 1.0 / c.cells_per_diameter,
               cd = c.drag_coefficient > 0 ? c.drag_coefficient : diagnostics::sphere_drag_coefficient(c.reynolds),
               // (ρs/ρf − 1) V g = ½ C_D A U² with U = d = 1: V/A = 2/3 (sphere), π/4 (disk)
      gravity = dim == 3 ? 0.75 * cd / (c.density_ratio - 1) : 2 * cd / (M_PI * (c.density_ratio - 1));
  std::array<int, dim> cells;
  cells.fill(int(c.width * c.cells_per_diameter));
  cells[dim - 1] = int(c.height * c.cells_per_diameter);
  Vec<dim> upper = Vec<dim>::Constant(c.width);
  upper[dim - 1] = c.height;
  grid::Grid<dim> g(cells, Vec<dim>::Zero(), upper);
  methods::Settings<dim> settings;
  settings.reynolds = c.reynolds;
  settings.cfl = c.forcing_cfl > 0 ? c.forcing_cfl : c.cfl;  // (3-29)'s: that of the step the forcing is measured over
  settings.sim.ghost.hybrid_cells_a_step = c.hybrid_cells_a_step;
  settings.sim.loads = c.sim_loads;
  settings.spm.gravity = settings.sim.gravity = -gravity * Vec<dim>::Unit(dim - 1);
  settings.spm.forcing_time = c.forcing_cfl * h;
  // walls all round, the fluid at rest
  return methods::with_solver(c.method, g, grid::BoundaryConditions<dim>{}, 1.0 / c.reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    rigid::State<dim> start;
    start.position = upper / 2;
    start.position[dim - 1] = c.height - 8;  // 8 diameters below the lid, as in the thesis
    solver.add(particles::Particle<dim>(0, geometry::Sphere<dim>{0.5}, c.density_ratio, start, particles::Motion::Free,
                                        rigid::Scheme::Bdf3));
    coupling::Options& options = solver.options();
    options.method = c.coupling;
    options.converge_fluid = false;

    Result r;
    std::optional<io::CsvWriter> csv;
    RunSettings<Solver> run;
    run.end_time = c.end_time;
    run.progress_seconds = 10;
    // the CFL number of the fluid, at least that of U = 1, held while it may (SIM's columns are per Δt)
    run.step = [h, &c](const Solver& s) {
      return flow::held_step(s.last_step(), std::min(c.cfl / std::max(1.0 / h, flow::speed_over_spacing(s.flow())),
                                                     double(s.interface().max_time_step(s.flow()))));
    };
    run.stop = [](const Solver& s) { return s.particles()[0].state().position[dim - 1] <= 4; };  // 4 d above the floor
    run.resume_from(c.checkpoint, checkpoint_key(c));
    run.keep([&](auto& archive) { io::checkpoint_vector(archive, "run.history", r.history); });
    run.observe = [&](const Solver& s) {
      const auto& st = s.particles()[0].state();
      const Vec<dim> from_centre = st.position - upper / 2;
      const Sample& now = r.history.emplace_back(
          Sample{s.time(), st.position[dim - 1], -st.velocity[dim - 1], from_centre.template head<dim - 1>().norm()});
      if (!c.csv.empty() && !csv) {  // the rows of a resumed run's checkpoint are written again
        csv.emplace(c.csv, std::vector<std::string>{"t", "z", "fall_speed", "off_axis"});
        for (const auto& [t, z, w, off_axis] : r.history) csv->row({t, z, w, off_axis});
      } else if (csv) {
        csv->row({now.t, now.z, now.w, now.off_axis});
      }
      if (s.flow().steps() > 0) on_step(s.time());
    };
    const RunSummary summary = dfsi::run(solver, run);
    r.steps = summary.steps;
    r.subiterations_a_step = summary.mean_subiterations;
    r.wall_seconds = summary.wall_seconds;
    return r;
  });
}

// The fall from rest of c's body (a sphere, or a disk with c.dimension 2).
template <class OnStep = NoObserver>
Result run(const Case& c, OnStep&& on_step = {}) {
  if (c.dimension == 2) return run_in<2>(c, on_step);
  if (c.dimension == 3) return run_in<3>(c, on_step);
  fail("settling body: the dimension is 2 or 3, got {}", c.dimension);
}

}  // namespace dfsi::cases::settling_sphere
