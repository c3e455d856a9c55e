#pragma once
// What the case definitions share: where the published reference data they compare with is
// read from, a stream through the box, a run at a CFL number, and the observer that looks at
// nothing.
#include <cstdlib>
#include <filesystem>
#include <string>

#include "dfsi/core/error.hpp"
#include "dfsi/grid/boundary.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases {

// The published reference data the examples ship (examples/<case>/*.csv, each naming its
// source), by its path below examples/: from DFSI_DATA_DIR if set, else from the source tree
// (a build) or share/dfsi/examples (an install), as the dfsi::cases target defines it.
inline std::filesystem::path data_file(const std::string& relative) {
  const char* env = std::getenv("DFSI_DATA_DIR");
#ifdef DFSI_CASES_DATA_DIR
  const std::filesystem::path dir = env && *env ? env : DFSI_CASES_DATA_DIR;
#else
  const std::filesystem::path dir = env && *env ? env : "";
#endif
  if (dir.empty()) fail("reference data {}: set DFSI_DATA_DIR to the folder that holds it (link dfsi::cases)", relative);
  const auto path = dir / relative;
  if (!std::filesystem::exists(path)) fail("reference data {} is not in {} (DFSI_DATA_DIR)", relative, dir.string());
  return path;
}

// A uniform stream U along x through a box: it enters through every face but the outlet
// (x high, convective).
template <int dim>
grid::BoundaryConditions<dim> stream_through(const Vec<dim>& U) {
  grid::BoundaryConditions<dim> bc;
  const auto stream = grid::BoundaryCondition<dim>::dirichlet([U](const Vec<dim>&, double) { return U; });
  bc.set(0, 0, stream).set(0, 1, grid::BoundaryCondition<dim>::convective_outflow());
  for (int d = 1; d < dim; ++d) bc.set_axis(d, stream);
  return bc;
}

// A case's run to end_time at a CFL number, its progress printed every 10 s of wall time. Given
// an output folder, the runner keeps the bodies' series there every step (trajectory.csv,
// loads.csv) and a checkpoint every 5 minutes, so that a run that fails or is killed keeps what
// it computed (dfsi/run.hpp); none without one.
template <class Solver>
RunSettings<Solver> run_at_cfl(double end_time, double cfl, const std::filesystem::path& output = {}) {
  RunSettings<Solver> run;
  run.end_time = end_time;
  run.cfl = cfl;
  run.progress_seconds = 10;
  run.output = output;
  return run;
}

// An observer of a run's steps that looks at nothing: the default of the cases' on_step.
struct NoObserver {
  template <class... Args>
  void operator()(const Args&...) const {}
};

}  // namespace dfsi::cases
