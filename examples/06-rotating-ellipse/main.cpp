// An ellipse (axes 2.5 × 0.7) held at its centre but free to rotate in a uniform stream,
// Re = 100 on the major axis (thesis section 4.2.5): from θ0 = π/4 it turns towards the flow,
// overshoots and settles. With ρs/ρf = 0.1 the added mass is large; the study records when
// (if) each of BDF1, BDF2 and BDF3 fails, then the angle histories for density ratios 1e-6 to
// 100, and Aitken against constant relaxation (sub-iterations and wall time).
//   rotating_ellipse [bdf|density|relaxation|all] [--cells 12] [--end 10] [--method 2p|1p] [--coupling aitken]
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "dfsi/core/stopwatch.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace {

using namespace dfsi;

struct Run {
  double failed_at = -1;  // < 0: ran to the end
  double final_angle = 0, mean_subiterations = 0, wall_seconds = 0;
  std::string failure;
};

template <class Policies>
Run run_with(double density_ratio, rigid::Scheme scheme, coupling::Method method, int cells_per_unit, double end_time,
             io::CsvWriter* history, double label) {
  using Form = typename Policies::template interface<2>;
  using Solver = dfsi::Solver<2, Policies>;
  const double cfl = 0.2, h = 1.0 / cells_per_unit;
  grid::Grid<2> g({30 * cells_per_unit, 10 * cells_per_unit}, Vec<2>(0, 0), Vec<2>(30, 10));
  grid::BoundaryConditions<2> bc;
  const auto stream = grid::BoundaryCondition<2>::dirichlet([](const Vec<2>&, double) { return Vec<2>(1, 0); });
  bc.set(0, 0, stream).set(0, 1, grid::BoundaryCondition<2>::zero_gradient()).set_axis(1, stream);
  spm::Parameters<2> parameters;
  parameters.interface_thickness = Form::thickness_factor * spm::interface_thickness(h, 2.5, 100.0, cfl);  // d: the major axis
  Solver solver(g, bc, 2.5 / 100, parameters);  // Re = U a / ν with the major axis a = 2.5
  solver.flow().set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });
  rigid::State<2> s;
  s.position = Vec<2>(5, 5);
  s.orientation = rigid::Orientation<2>(M_PI / 4);
  solver.add(particles::Particle<2>(0, geometry::Ellipsoid<2>{Vec<2>(1.25, 0.35)}, density_ratio, s, particles::Motion::Rotating,
                                    scheme));
  coupling::Options& options = solver.options();
  options.method = method;
  options.converge_fluid = false;
  options.max_subiterations = 200;
  RunSettings<Solver> settings;
  settings.end_time = end_time;
  settings.progress_seconds = 10;
  settings.step = [dt = cfl * h](const Solver&) { return dt; };
  settings.cfl_limit = std::numeric_limits<double>::infinity();  // the rotation's own test below
  settings.observe = [&](const Solver& sv) {
    if (sv.flow().steps() == 0) return;
    const double theta = sv.particles()[0].state().orientation.angle();
    const double omega = sv.particles()[0].state().angular_velocity[0];
    if (!std::isfinite(theta) || std::abs(omega) > 100)
      fail("rotating ellipse: the rotation diverged (ω = {:.3g}) at t = {:.4g}", omega, sv.time());
    if (history && sv.flow().steps() % 5 == 0) history->row({label, sv.time(), theta, omega});
  };
  Run r;
  try {
    ScopedTimer clock(r.wall_seconds);
    dfsi::run(solver, settings);
  } catch (const dfsi::Error& e) {
    r.failed_at = solver.time();
    r.failure = e.what();
  }
  r.final_angle = solver.particles()[0].state().orientation.angle();
  r.mean_subiterations = solver.mean_subiterations();
  return r;
}

bool one_projection = false;

Run run(double density_ratio, rigid::Scheme scheme, coupling::Method method, int cells_per_unit, double end_time,
        io::CsvWriter* history, double label) {
  return one_projection
             ? run_with<methods::OneProjection>(density_ratio, scheme, method, cells_per_unit, end_time, history, label)
             : run_with<methods::TwoProjection>(density_ratio, scheme, method, cells_per_unit, end_time, history, label);
}

}  // namespace

int main(int argc, char** argv) try {
  std::string study = "all", form = "spm-2p", coupling_name = "aitken";
  int cells = 12;
  double end_time = 10;
  CLI::App app{"An ellipse free to rotate about its centre in a uniform stream, Re 100 (thesis section 4.2.5)"};
  app.add_option("study", study, "bdf (BDF1-3 at ρs/ρf 0.1), density (1e-6 to 100), relaxation (the couplings at 1) or all")
      ->check(CLI::IsMember({"bdf", "density", "relaxation", "all"}))
      ->capture_default_str();
  app.add_option("--cells", cells, "cells per unit length")->check(CLI::Range(2, 1024))->capture_default_str();
  app.add_option("--end", end_time, "the end time")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--method", form, "spm-2p or spm-1p")->check(CLI::IsMember({"spm-2p", "spm-1p"}))->capture_default_str();
  app.add_option("--coupling", coupling_name, "the bdf and density studies' coupling: aitken, quasi-newton, constant or explicit")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  one_projection = form == "spm-1p";
  const auto method = coupling::parse_method(coupling_name);
  const auto out = io::results_dir() / "rotating_ellipse";
  io::CsvWriter summary(out / ("rotating_ellipse_summary_" + form + ".csv"),
                        {"study", "density_ratio", "bdf_order", "coupling", "failed_at", "final_angle", "mean_subiterations",
                         "wall_seconds"});
  io::CsvWriter history(out / ("rotating_ellipse_history_" + form + ".csv"), {"run", "t", "theta", "omega"});
  auto report = [&](int study_id, double gamma, rigid::Scheme scheme, coupling::Method method, const Run& r) {
    summary.row({double(study_id), gamma, double(int(scheme)), double(int(method)), r.failed_at, r.final_angle,
                 r.mean_subiterations, r.wall_seconds});
    fmt::print("ρs/ρf {:g}, BDF{}, {}: {} final angle {:.4f}, {:.1f} sub-iterations, {:.0f} s\n", gamma, int(scheme),
               coupling::name(method),
               r.failed_at < 0 ? std::string("stable;") : fmt::format("fails at T = {:.3f} ({});", r.failed_at, r.failure),
               r.final_angle, r.mean_subiterations, r.wall_seconds);
  };
  int label = 0;
  if (study == "bdf" || study == "all")
    for (auto scheme : {rigid::Scheme::Bdf1, rigid::Scheme::Bdf2, rigid::Scheme::Bdf3})
      report(0, 0.1, scheme, method, run(0.1, scheme, method, cells, end_time, &history, label++));
  if (study == "density" || study == "all")
    for (double gamma : {1e-6, 0.1, 1.0, 10.0, 100.0})
      report(1, gamma, rigid::Scheme::Bdf3, method, run(gamma, rigid::Scheme::Bdf3, method, cells, end_time, &history, label++));
  if (study == "relaxation" || study == "all")
    for (auto m :
         {coupling::Method::QuasiNewton, coupling::Method::Aitken, coupling::Method::Constant, coupling::Method::Explicit})
      report(2, 1.0, rigid::Scheme::Bdf3, m, run(1.0, rigid::Scheme::Bdf3, m, cells, end_time, &history, label++));
  fmt::print("CSV in {}\n", out.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
