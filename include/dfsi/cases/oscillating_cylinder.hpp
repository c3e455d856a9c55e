#pragma once
// In-line oscillating cylinder in fluid at rest (thesis section 3.2.3.3; Dütsch et al. 1998):
// D = 1 at the centre of a 20 × 20 box, x(t) = x0 − U/(2πf) (1 − cos 2πft), u(t) = −U sin 2πft
// ((3-30)/(3-31)), U = 1, f = 0.2: Re = 100, KC = 5. The in-line force of the last cycle is
// compared with Dütsch et al.'s Fig. 10, and the spurious oscillation of the force is measured
// as the RMS of C_D minus its running mean over T/20.
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::oscillating_cylinder {

using namespace dfsi;
constexpr double U = 1, f = 0.2, period = 1 / f;

struct Case {
  int cells_per_diameter = 16;
  double cfl = 0.1;
  int cycles = 4;
  methods::Method method;     // SPM 2P with ξ from (3-29) unless set
  bool green_columns = true;  // SIM: the capacitance columns from the FFT's Green's function, or solved for
  Checkpoints checkpoint;     // none unless given a path; a rerun goes on from the one it finds
};

struct Result {
  std::vector<std::array<double, 3>> history;  // (t, Dütsch's phase t/T of the last cycle, C_D)
  double spurious_rms = 0;                     // RMS of C_D about its running mean over T/20, last cycle
  double max_deviation = 0;                    // largest |C_D − C_D,Dütsch| over the last cycle
  int reference_points = 0;
  double wall_seconds = 0;
};

// The last cycle's force against Dütsch et al. (C_D = 2 × their column) and its spurious
// oscillation.
inline void measure(Result& r) {
  std::vector<double> phase, value;
  for (const auto& [t, ph, c] : r.history)
    if (ph >= 0 && ph < 1) {
      phase.push_back(ph);
      value.push_back(c);
    }
  const std::size_t w = std::max<std::size_t>(1, phase.size() / 40);
  double rms = 0;
  int count = 0;
  for (std::size_t i = w; i + w < value.size(); ++i) {
    double mean = 0;
    for (std::size_t j = i - w; j <= i + w; ++j) mean += value[j];
    mean /= double(2 * w + 1);
    rms += (value[i] - mean) * (value[i] - mean);
    ++count;
  }
  r.spurious_rms = std::sqrt(rms / std::max(1, count));
  for (const auto& row : io::read_table(data_file("08-oscillating-cylinder/dutsch1998_fig10_Re100_KC5_inline_force.csv"))) {
    const double ph = row[0], ref = 2 * row[1];
    if (ph < 0 || ph >= 1 || phase.size() < 2) continue;
    std::size_t i = 1;
    while (i < phase.size() && phase[i] < ph) ++i;
    if (i >= phase.size()) continue;
    const double a = (ph - phase[i - 1]) / (phase[i] - phase[i - 1]);
    r.max_deviation = std::max(r.max_deviation, std::abs((1 - a) * value[i - 1] + a * value[i] - ref));
    ++r.reference_points;
  }
}

// What a checkpoint must match: everything of the case but the checkpoint's own settings.
inline std::string checkpoint_key(const Case& c) {
  return fmt::format("oscillating cylinder, D/dx {}, CFL {:g}, {} cycles, {}, Green's columns {}", c.cells_per_diameter, c.cfl,
                     c.cycles, methods::name(c.method), c.green_columns);
}

// The run from rest, in fixed steps; on_step(t) is called after every step of this process (a run
// resumed from a checkpoint calls it for the steps after it only).
template <class OnStep = NoObserver>
Result run(const Case& c, OnStep&& on_step = {}) {
  const double h = 1.0 / c.cells_per_diameter;
  grid::Grid<2> g({20 * c.cells_per_diameter, 20 * c.cells_per_diameter}, Vec<2>(0, 0), Vec<2>(20, 20));
  methods::Settings<2> settings;
  settings.reynolds = 100;
  settings.cfl = c.cfl;
  settings.sim.ghost.solver.green_columns = c.green_columns;
  // a closed box, the fluid at rest
  return methods::with_solver(c.method, g, grid::BoundaryConditions<2>{}, U * 1.0 / 100, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    rigid::State<2> centre;
    centre.position = Vec<2>(10, 10);
    solver.add(particles::Particle<2>(0, geometry::Sphere<2>{0.5}, 1.0, particles::inline_oscillation(centre, 0, U, f)));
    const double dt = c.cfl * h / U;
    const long steps = long((c.cycles + 0.25) * period / dt + 0.5);  // ends with a full cycle in Dütsch's phase
    // Dütsch's phase: t/T = 0 when the cylinder passes x0 moving at −U, i.e. f t − 1/4 here.
    const double t_last = (c.cycles - 0.75) * period;  // start of the last full cycle in Dütsch's phase
    Result r;
    RunSettings<Solver> run;
    run.end_time = double(steps) * dt;
    run.step = [dt](const Solver&) { return dt; };
    run.progress_seconds = 10;
    run.resume_from(c.checkpoint, checkpoint_key(c));
    run.keep([&](auto& archive) { io::checkpoint_vector(archive, "run.history", r.history); });
    run.observe = [&](const Solver& s) {
      if (s.flow().steps() == 0) return;  // the start: no loads yet
      r.history.push_back({s.time(), (s.time() - t_last) / period, 2 * s.interface().loads()[0].force[0]});
      on_step(s.time());
    };
    r.wall_seconds = dfsi::run(solver, run).wall_seconds;
    measure(r);
    return r;
  });
}

// The run's C_D(t) as CSV in folder, named by its method, grid and CFL number.
inline std::filesystem::path write_history(const Case& c, const Result& r, const std::filesystem::path& folder) {
  io::CsvWriter csv(folder / fmt::format("oscillating_cylinder_{}_dx{}_cfl{:g}.csv", methods::name(c.method),
                                         c.cells_per_diameter, c.cfl),
                    {"t", "phase", "cd"});
  for (const auto& [t, phase, cd] : r.history) csv.row({t, phase, cd});
  return csv.path();
}

// One line: the last cycle's deviation from Dütsch et al. and the spurious oscillation.
inline std::string summary(const Case& c, const Result& r) {
  return fmt::format(
      "oscillating cylinder {}, D/dx = {}, CFL {:g}: last cycle max |C_D - C_D,Dutsch| = {:.3f} over {} points "
      "(C_D range ±3.3), spurious oscillation RMS {:.4f}; {:.0f} s",
      methods::label(c.method), c.cells_per_diameter, c.cfl, r.max_deviation, r.reference_points, r.spurious_rms, r.wall_seconds);
}

}  // namespace dfsi::cases::oscillating_cylinder
