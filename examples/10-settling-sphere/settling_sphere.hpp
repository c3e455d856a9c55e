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

#include "interface_method.hpp"

namespace settling_sphere {

using namespace dfsi;
constexpr double reynolds = 30, density_ratio = 10;

inline double drag_law(double re) {  // (3-28)
  return 24 / re * std::pow(1 + 0.27 * re, 0.43) + 0.47 * (1 - std::exp(-0.04 * std::pow(re, 0.38)));
}

struct Case {
  int cells_per_diameter = 6;
  examples::Interface interface = examples::Interface::Spm2P;
  bool calibrated = false;  // SPM: the form's calibrated thickness instead of (3-29)
  double xi_over_dx = 0;    // SPM: > 0, ξ/Δx fixed instead
  coupling::Method coupling = coupling::Method::Explicit;
  double width = 15, height = 40;  // the sphere starts 8 d below the lid and stops 4 d above the floor
  double end_time = 40, cfl = 0.2;
  double hybrid_cells_a_step = sim::GhostFluid<3>::Options{}.hybrid_cells_a_step;  // SIM's blend C_H
  // The fall history (t, z, fall speed), written row by row so that a run that dies keeps it. Empty: none.
  std::filesystem::path csv;
  // Checkpoints (dfsi/io/checkpoint.hpp): written to this path every checkpoint_seconds of wall
  // time; a run that finds one there goes on from it, and removes it when it ends. Empty: none.
  std::filesystem::path checkpoint;
  double checkpoint_seconds = 600;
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
  return fmt::format("settling sphere, d/dx {}, {}, coupling {}, box {:g} x {:g}, CFL {:g}, C_H {:g}", c.cells_per_diameter,
                     examples::name(examples::Method{c.interface, c.calibrated, c.xi_over_dx}), int(c.coupling), c.width, c.height, c.cfl, c.hybrid_cells_a_step);
}

// The fall from rest; on_step(t) is called after every step of this process (a run resumed from
// a checkpoint calls it for the steps after it only).
template <class OnStep = examples::NoObserver>
Result run(const Case& c, OnStep&& on_step = {}) {
  const double h = 1.0 / c.cells_per_diameter, gravity = 0.75 * drag_law(reynolds) / (density_ratio - 1);
  grid::Grid<3> g({int(c.width * c.cells_per_diameter), int(c.width * c.cells_per_diameter), int(c.height * c.cells_per_diameter)},
                  Vec<3>(0, 0, 0), Vec<3>(c.width, c.width, c.height));
  flow::FractionalStep<3> flow(g, grid::BoundaryConditions<3>{}, 1.0 / reynolds);  // six walls
  flow.set_initial([](const Vec<3>&) { return Vec<3>(0, 0, 0); });
  rigid::State<3> s;
  s.position = Vec<3>(c.width / 2, c.width / 2, c.height - 8);  // 8 diameters below the lid, as in the thesis
  std::vector<particles::Particle<3>> sphere;
  sphere.emplace_back(0, geometry::Sphere<3>{0.5}, density_ratio, s, particles::Motion::Free, rigid::Scheme::Bdf3);
  examples::InterfaceSettings<3> settings;
  settings.reynolds = reynolds;
  settings.cfl = c.cfl;
  settings.calibrated = c.calibrated;
  settings.xi_over_dx = c.xi_over_dx;
  settings.sim.ghost.hybrid_cells_a_step = c.hybrid_cells_a_step;
  settings.spm.gravity = settings.sim.gravity = Vec<3>(0, 0, -gravity);
  return examples::with_interface(c.interface, g, settings, [&](auto& coupling) {
    coupling::Options options;
    options.method = c.coupling;
    options.converge_fluid = false;

    Result r;
    r.history = {{0, s.position[2], 0}};
    long subiterations = 0;
    double dt = 0;
    io::CheckpointFile file(c.checkpoint, c.checkpoint_seconds);
    const auto visit = [&](auto& archive) {
      archive.same("run.case", checkpoint_key(c));
      flow.checkpoint(archive);
      coupling.checkpoint(archive, sphere);
      archive.value("run.subiterations", subiterations);
      archive.value("run.step", dt);  // held_step holds it
      io::checkpoint_vector(archive, "run.history", r.history);
    };
    if (file.restore(visit))
      fmt::print(stderr, "resumed from {} at t = {:g}, step {}\n", c.checkpoint.string(), flow.time(), flow.steps());
    std::optional<io::CsvWriter> csv;
    if (!c.csv.empty()) {
      csv.emplace(c.csv, std::vector<std::string>{"t", "z", "fall_speed"});
      for (const auto& [t, z, w] : r.history) csv->row({t, z, w});
    }
    Progress progress(c.end_time, 10.0);
    progress.set_start_time(flow.time());
    while (flow.time() < c.end_time - 1e-12 && sphere[0].state().position[2] > 4) {  // stop 4 d above the floor
      dt = flow::held_step(dt, std::min(c.cfl / std::max(1.0 / h, flow.speed_over_spacing()),  // SIM's columns are per Δt
                                        double(coupling.max_time_step(flow))));
      subiterations += coupling.step(flow, sphere, dt, options);
      const auto& st = sphere[0].state();
      const Sample& now = r.history.emplace_back(Sample{flow.time(), st.position[2], -st.velocity[2]});
      if (csv) csv->row({now.t, now.z, now.w});
      on_step(flow.time());
      progress.update(flow.steps(), flow.time(), dt, flow.cfl(dt), int(subiterations / flow.steps()));
      file.save_if_due(visit, progress.elapsed());
    }
    r.steps = flow.steps();
    r.subiterations_a_step = double(subiterations) / std::max(1L, r.steps);
    r.wall_seconds = file.earlier_seconds() + progress.elapsed();
    file.remove();
    return r;
  });
}

}  // namespace settling_sphere
