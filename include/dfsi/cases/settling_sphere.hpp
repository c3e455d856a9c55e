#pragma once
// A sphere (d = 1, ρs/ρf = 10) settling from rest in a closed box of fluid (thesis section
// 3.2.3.1): gravity is set so that the drag law (3-28) balances the net weight at U = 1,
// Re = 30 (g = ¾ C_D(30) U² / ((ρs/ρf − 1) d), Froude number U²/(g d) = 5.63 as in the thesis),
// so the terminal velocity should come out as 1.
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
constexpr double reynolds = 30, density_ratio = 10;

struct Case {
  int cells_per_diameter = 6;
  methods::Method method;  // SPM 2P with ξ from (3-29) unless set
  coupling::Method coupling = coupling::Method::Explicit;
  double width = 15, height = 40;  // the sphere starts 8 d below the lid and stops 4 d above the floor
  double end_time = 40, cfl = 0.2;
  // SPM: the forcing measured over the step of this CFL number at U = 1, whatever the step
  // (spm::Parameters::forcing_time = forcing_cfl Δx / U); 0: each step's own, the thesis's.
  double forcing_cfl = 0;
  double hybrid_cells_a_step = sim::GhostFluid<3>::Options{}.hybrid_cells_a_step;  // SIM's blend C_H
  // The fall history (t, z, fall speed), written row by row so that a run that dies keeps it. Empty: none.
  std::filesystem::path csv;
  Checkpoints checkpoint;  // none unless given a path; a rerun goes on from the one it finds
};

struct Sample {
  double t, z, w;  // w: the fall speed, −dz/dt
};

struct Result {
  std::vector<Sample> history;
  long steps = 0;
  double subiterations_a_step = 0;
  double wall_seconds = 0;
};

// What a checkpoint must match: everything of the case but its end, which a restarted run may
// move, and where its files go.
inline std::string checkpoint_key(const Case& c) {
  return fmt::format("settling sphere, d/dx {}, {}, coupling {}, box {:g} x {:g}, CFL {:g}, C_H {:g}, forcing CFL {:g}",
                     c.cells_per_diameter, methods::name(c.method), int(c.coupling), c.width, c.height, c.cfl,
                     c.hybrid_cells_a_step, c.forcing_cfl);
}

// The fall from rest; on_step(t) is called after every step of this process (a run resumed from
// a checkpoint calls it for the steps after it only).
template <class OnStep = NoObserver>
Result run(const Case& c, OnStep&& on_step = {}) {
  const double h = 1.0 / c.cells_per_diameter,
               gravity = 0.75 * diagnostics::sphere_drag_coefficient(reynolds) / (density_ratio - 1);
  grid::Grid<3> g({int(c.width * c.cells_per_diameter), int(c.width * c.cells_per_diameter),
                   int(c.height * c.cells_per_diameter)},
                  Vec<3>(0, 0, 0), Vec<3>(c.width, c.width, c.height));
  methods::Settings<3> settings;
  settings.reynolds = reynolds;
  settings.cfl = c.forcing_cfl > 0 ? c.forcing_cfl : c.cfl;  // (3-29)'s: that of the step the forcing is measured over
  settings.sim.ghost.hybrid_cells_a_step = c.hybrid_cells_a_step;
  settings.spm.gravity = settings.sim.gravity = Vec<3>(0, 0, -gravity);
  settings.spm.forcing_time = c.forcing_cfl * h;
  // six walls, the fluid at rest
  return methods::with_solver(c.method, g, grid::BoundaryConditions<3>{}, 1.0 / reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    rigid::State<3> start;
    start.position = Vec<3>(c.width / 2, c.width / 2, c.height - 8);  // 8 diameters below the lid, as in the thesis
    solver.add(
        particles::Particle<3>(0, geometry::Sphere<3>{0.5}, density_ratio, start, particles::Motion::Free, rigid::Scheme::Bdf3));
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
    run.stop = [](const Solver& s) { return s.particles()[0].state().position[2] <= 4; };  // 4 d above the floor
    run.resume_from(c.checkpoint, checkpoint_key(c));
    run.keep([&](auto& archive) { io::checkpoint_vector(archive, "run.history", r.history); });
    run.observe = [&](const Solver& s) {
      const auto& st = s.particles()[0].state();
      const Sample& now = r.history.emplace_back(Sample{s.time(), st.position[2], -st.velocity[2]});
      if (!c.csv.empty() && !csv) {  // the rows of a resumed run's checkpoint are written again
        csv.emplace(c.csv, std::vector<std::string>{"t", "z", "fall_speed"});
        for (const auto& [t, z, w] : r.history) csv->row({t, z, w});
      } else if (csv) {
        csv->row({now.t, now.z, now.w});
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

}  // namespace dfsi::cases::settling_sphere
