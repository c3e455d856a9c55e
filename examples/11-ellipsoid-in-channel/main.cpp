// A free ellipsoid (diameters 2.5 × 0.7 × 2.5, ρp = ρf) released from rest in a uniform stream,
// Re = 100 on the major diameter (thesis section 4.2.7): it starts at 45° to the stream in the
// x–y plane, turns and drifts across it. Its orientation is a unit quaternion integrated with
// BDF3 and renormalised each step; the Euler parameters, Euler angles and position are written
// as CSV. The thesis's box is 60 × 15 × 15 with cells of 0.0625 near the body; the default
// here is 20 × 10 × 10 with uniform cells of 1/6 (the thin axis spans 4 cells).
// The thesis gives the start as the angles (0, π/4, 0) and finds its first two Euler parameters
// near zero throughout, so the rotation is about z: here φ = π/4 about z.
//   ellipsoid_in_channel [--cells 6] [--end 10] [--method spm-1p|spm-2p]
#include <string>

#include <CLI/CLI.hpp>

#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace {

using namespace dfsi;

int run(int cells, double end_time, dfsi::methods::Interface form) {
  constexpr double reynolds = 100, major = 2.5, cfl = 0.25;
  const double h = 1.0 / cells;
  grid::Grid<3> g({20 * cells, 10 * cells, 10 * cells}, Vec<3>(0, 0, 0), Vec<3>(20, 10, 10));
  const auto stream = grid::BoundaryCondition<3>::dirichlet([](const Vec<3>&, double) { return Vec<3>(1, 0, 0); });
  grid::BoundaryConditions<3> bc;
  bc.set(0, 0, stream).set(0, 1, grid::BoundaryCondition<3>::convective_outflow()).set_axis(1, stream).set_axis(2, stream);
  dfsi::methods::Settings<3> settings;  // ξ from (3-29) on the major diameter
  settings.length = major;
  settings.reynolds = reynolds;
  settings.cfl = cfl;
  return dfsi::methods::with_solver(form, g, bc, major / reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    solver.flow().set_initial([](const Vec<3>&) { return Vec<3>(1, 0, 0); });
    rigid::State<3> start;
    start.position = Vec<3>(5, 5, 5);
    start.orientation = rigid::Orientation<3>::from_euler(M_PI / 4, 0, 0);
    solver.add(particles::Particle<3>(0, geometry::Ellipsoid<3>{Vec<3>(1.25, 0.35, 1.25)}, 1.0, start, particles::Motion::Free,
                                      rigid::Scheme::Bdf3));
    coupling::Options& options = solver.options();
    options.method = coupling::Method::Aitken;
    options.converge_fluid = false;
    options.length_scale = major;

    const auto out = io::results_dir() / "ellipsoid_in_channel";
    io::CsvWriter csv(out / fmt::format("ellipsoid_{}_{}.csv", cells, dfsi::methods::name(form)),
                      {"t", "x", "y", "z", "eps1", "eps2", "eps3", "eta", "phi", "theta", "psi", "norm_error"});
    double worst_norm = 0;
    RunSettings<Solver> run;
    run.end_time = end_time;
    run.progress_seconds = 10;
    run.step = [h](const Solver& s) { return cfl / std::max(1.0 / h, flow::speed_over_spacing(s.flow())); };
    run.observe = [&](const Solver& s) {
      const auto& st = s.particles()[0].state();
      const auto q = st.orientation.coefficients();
      const auto e = st.orientation.euler();
      worst_norm = std::max(worst_norm, std::abs(q.norm() - 1));
      csv.row({s.time(), st.position[0], st.position[1], st.position[2], q[0], q[1], q[2], q[3], e[0], e[1], e[2], q.norm() - 1});
    };
    const RunSummary summary = dfsi::run(solver, run);
    const auto& st = solver.particles()[0].state();
    const auto q = st.orientation.coefficients();
    fmt::print(
        "ellipsoid, {} cells per unit, {}: at t = {:.2f} centre ({:.3f}, {:.3f}, {:.3f}), Euler parameters "
        "(ε1, ε2, ε3, η) = ({:.4f}, {:.4f}, {:.4f}, {:.4f}), largest | |q| − 1 | {:.1e}; {:.1f} sub-iterations a "
        "step, {:.0f} s; CSV in {}\n",
        cells, dfsi::methods::label(form), solver.time(), st.position[0], st.position[1], st.position[2], q[0], q[1], q[2], q[3],
        worst_norm, summary.mean_subiterations, summary.wall_seconds, out.string());
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) try {
  int cells = 6;
  double end_time = 10;
  std::string form = "spm-1p";
  CLI::App app{"A free ellipsoid released in a uniform stream, Re 100 (thesis section 4.2.7)"};
  app.add_option("--cells", cells, "cells per unit length (the thin axis spans 0.7 of them)")
      ->check(CLI::Range(2, 1024))
      ->capture_default_str();
  app.add_option("--end", end_time, "the end time")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--method", form, "spm-1p or spm-2p")->check(CLI::IsMember({"spm-1p", "spm-2p"}))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return run(cells, end_time, dfsi::methods::parse_interface(form));
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
