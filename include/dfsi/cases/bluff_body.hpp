#pragma once
// A fixed cylinder (2D) or sphere (3D) of diameter D = 1 in a uniform stream U = 1,
// Re = U D / ν, resolved with the Smoothed Profile Method in either form or with the
// sharp-interface method (with or without hybrid nodes): inflow and lateral boundaries carry
// the free stream, the outflow is convective (the set-up of thesis section 3.2.1). One
// template for both dimensions and all methods.
#include <cmath>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/diagnostics/drag_law.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::bluff_body {

using namespace dfsi;

struct Case {
  double reynolds = 20;
  int cells_per_diameter = 16;
  double cfl = 0.5;
  // SPM: the forcing measured over the step of this CFL number whatever the step
  // (spm::Parameters::forcing_time = forcing_cfl Δx / U); 0: each step's own, the thesis's
  double forcing_cfl = 0;
  methods::Method method;                                                          // SPM 2P with ξ from (3-29) unless set
  sim::PressureGhost pressure_ghost = sim::PressureGhost::ByMotion;                // SIM
  double hybrid_cells_a_step = sim::GhostFluid<2>::Options{}.hybrid_cells_a_step;  // SIM; 0: the thesis's blend
  sim::LoadsFrom sim_loads = sim::Parameters<2>{}.loads;                           // SIM: tractions or momentum balance
  double upstream = 8, downstream = 24, half_height = 8;
  double end_time = 40;
  Checkpoints checkpoint;  // none unless given a path; a rerun goes on from the one it finds
};

struct Result {
  double cd = 0, cl = 0, xi_over_dx = 0, wall_seconds = 0;
  double cd_pressure = NAN, cd_viscous = NAN;  // SIM's tractions' parts of C_D; SPM's volume integral has none
  double drift = NAN;                          // the change of C_D over the last unit of time: how far from steady the run ended
  double cd_mean = NAN;                        // over the last quarter of the run: a shedding wake's mean
  long steps = 0;
};

// The loads of the body now, as coefficients on the frontal area (ρ = U = 1, D = 1).
template <int dim, class Interface>
Result loads_now(const Interface& interface) {
  Result r;
  const double area = dim == 2 ? 1.0 : M_PI / 4;
  r.cd = 2 * interface.loads()[0].force[0] / area;
  r.cl = 2 * interface.loads()[0].force[1] / area;
  if constexpr (methods::is_sharp_policy<Interface>) {
    r.cd_pressure = 2 * interface.surface_loads()[0].pressure_force[0] / area;
    r.cd_viscous = 2 * interface.surface_loads()[0].viscous_force[0] / area;
  }
  return r;
}

// What a checkpoint must match: everything of the case but its end, which a restarted run may move.
inline std::string checkpoint_key(int dim, const Case& c) {
  return fmt::format(
      "bluff body {}D, Re {:g}, D/dx {}, CFL {:g}, forcing CFL {:g}, {}, pressure ghost {}, C_H {:g}, SIM loads {}, box {:g} "
      "{:g} "
      "{:g}",
      dim, c.reynolds, c.cells_per_diameter, c.cfl, c.forcing_cfl, methods::name(c.method), int(c.pressure_ghost),
      c.hybrid_cells_a_step, int(c.sim_loads), c.upstream, c.downstream, c.half_height);
}

// The run from the stream started impulsively (u = U everywhere at t = 0) to c.end_time, in
// fixed steps; on_step(t, loads) sees the loads after every step (of this process: a run resumed
// from a checkpoint shows it only the steps after), on_end(flow) the flow at the end.
template <int dim = 2, class OnStep = NoObserver, class OnEnd = NoObserver>
Result run(const Case& c, OnStep&& on_step = {}, OnEnd&& on_end = {}) {
  const double h = 1.0 / c.cells_per_diameter;
  std::array<int, dim> cells;
  cells.fill(int(2 * c.half_height * c.cells_per_diameter + 0.5));
  cells[0] = int((c.upstream + c.downstream) * c.cells_per_diameter + 0.5);
  Vec<dim> lower = Vec<dim>::Constant(-c.half_height), upper = Vec<dim>::Constant(c.half_height);
  lower[0] = -c.upstream;
  upper[0] = c.downstream;
  grid::Grid<dim> g(cells, lower, upper);
  const Vec<dim> U = Vec<dim>::UnitX();
  const grid::BoundaryConditions<dim> bc = stream_through(U);

  methods::Settings<dim> settings;
  settings.reynolds = c.reynolds;
  settings.cfl = c.forcing_cfl > 0 ? c.forcing_cfl : c.cfl;  // (3-29)'s: that of the step the forcing is measured over
  settings.spm.forcing_time = c.forcing_cfl * h;             // U = 1
  settings.sim.ghost.pressure_ghost = c.pressure_ghost;
  settings.sim.ghost.hybrid_cells_a_step = c.hybrid_cells_a_step;
  settings.sim.loads = c.sim_loads;
  return methods::with_solver(c.method, g, bc, 1.0 / c.reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    solver.flow().set_initial([U](const Vec<dim>&) { return U; });
    solver.add(particles::Particle<dim>(0, geometry::Sphere<dim>{0.5}, 1.0, rigid::State<dim>{}, particles::Motion::Fixed));
    const double dt = std::min(c.cfl * h, double(solver.interface().max_time_step(solver.flow())));  // U = 1
    const long steps = long(c.end_time / dt + 0.5), steps_a_unit = long(1 / dt + 0.5);
    std::vector<double> cd_history;  // after each step, for the drift

    RunSettings<Solver> run;
    run.end_time = double(steps) * dt;
    run.step = [dt](const Solver&) { return dt; };
    run.progress_seconds = 5;
    run.resume_from(c.checkpoint, checkpoint_key(dim, c));
    run.keep([&](auto& archive) { io::checkpoint_vector(archive, "run.cd", cd_history); });
    run.observe = [&](const Solver& s) {
      if (s.flow().steps() == 0) return;  // the start: no loads yet
      const Result now = loads_now<dim>(s.interface());
      cd_history.push_back(now.cd);
      on_step(s.time(), now);
    };
    const RunSummary summary = dfsi::run(solver, run);
    on_end(solver.flow());
    Result r = loads_now<dim>(solver.interface());
    if constexpr (!methods::is_sharp_policy<typename Solver::Interface>)
      r.xi_over_dx = solver.interface().interface_thickness() / h;
    if (long(cd_history.size()) > steps_a_unit) r.drift = r.cd - cd_history[cd_history.size() - 1 - steps_a_unit];
    if (cd_history.size() >= 4) {
      const std::size_t quarter = cd_history.size() / 4;
      double sum = 0;
      for (std::size_t i = cd_history.size() - quarter; i < cd_history.size(); ++i) sum += cd_history[i];
      r.cd_mean = sum / double(quarter);
    }
    r.wall_seconds = summary.wall_seconds;
    r.steps = steps;
    return r;
  });
}

// The sphere of thesis section 3.2.1: D = 1 at 6 D from the inflow of a 24 × 10 × 10 box.
inline Case sphere_case(double reynolds, int cells_per_diameter, double cfl, methods::Method method, double end_time) {
  Case c;
  c.reynolds = reynolds;
  c.cells_per_diameter = cells_per_diameter;
  c.cfl = cfl;
  c.method = method;
  c.end_time = end_time;
  c.upstream = 6;
  c.downstream = 18;
  c.half_height = 5;
  return c;
}

// Johnson & Patel's (1999) sphere C_D at Re, from the table in examples/07-sphere; 0 where
// they give none.
inline double johnson_patel_cd(double reynolds) {
  for (const auto& row : io::read_table(data_file("07-sphere/johnson_patel_1999_sphere_cd.csv")))
    if (row[0] == reynolds) return row[1];
  return 0;
}

// C_D of Dennis & Chang (1970) at Re 20 or 40, from the table beside this file; NaN at other Re.
inline double reference_cd(double reynolds) {
  for (const auto& row : io::read_table(data_file("04-cylinder/cylinder_drag_references.csv")))
    if (row[0] == reynolds) return row[1];
  return NAN;
}

// One line on a sphere's run: C_D against (3-28) and Johnson & Patel, SIM's parts, the drift.
inline std::string sphere_summary(const Case& c, const Result& r) {
  const double re = c.reynolds, correlation = diagnostics::sphere_drag_coefficient(re), jp = johnson_patel_cd(re);
  std::string s =
      fmt::format("sphere Re {:g}, D/dx = {}, CFL {:g}, {}", re, c.cells_per_diameter, c.cfl, methods::label(c.method));
  if (c.forcing_cfl > 0) s += fmt::format(" (forcing CFL {:g})", c.forcing_cfl);
  if (c.method.interface == methods::Interface::Sim) s += fmt::format(" (hybrid blend C_H {:g})", c.hybrid_cells_a_step);
  if (methods::is_sharp(c.method.interface) && c.sim_loads == sim::LoadsFrom::Tractions) s += " (loads from the tractions)";
  if (r.xi_over_dx > 0) s += fmt::format(" (xi/dx {:.3f})", r.xi_over_dx);
  s += fmt::format(": C_D = {:.4f}; (3-28) {:.4f} ({:+.1f}%)", r.cd, correlation, 100 * (r.cd / correlation - 1));
  if (!std::isnan(r.cd_pressure))
    s += fmt::format(" (tractions {:.4f}: pressure {:.4f}, viscous {:.4f})", r.cd_pressure + r.cd_viscous, r.cd_pressure,
                     r.cd_viscous);
  if (jp > 0) s += fmt::format("; Johnson & Patel {:.4f} ({:+.1f}%)", jp, 100 * (r.cd / jp - 1));
  return s + fmt::format("; drift {:+.1e}; {} steps in {:.0f} s", r.drift, r.steps, r.wall_seconds);
}

}  // namespace dfsi::cases::bluff_body
