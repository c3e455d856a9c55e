// Taylor–Green vortices from one template, first in 2D then in 3D (as deal.II's tutorials do):
//  - 2D, Re = 100: the exact decaying vortex; prints the velocity error at t = 1.
//  - 3D, Re = 1600 (Brachet et al. 1983): the vortex breaks down towards turbulence; writes the
//    kinetic energy and its dissipation rate −dE/dt as CSV, and VTI frames.
//   taylor_green [--cells 32] [--end 10]   (the 3D run's; --help lists them)
#include <CLI/CLI.hpp>
#include <cmath>

#include "dfsi/dfsi.hpp"

namespace {

using namespace dfsi;
constexpr double pi = M_PI;

template <int dim>
struct TaylorGreen;

template <>
struct TaylorGreen<2> {
  static constexpr double nu = 0.01;
  static Vec<2> velocity(const Vec<2>& x, double t) {
    const double f = std::exp(-2 * nu * t);
    return Vec<2>(-std::cos(x[0]) * std::sin(x[1]) * f, std::sin(x[0]) * std::cos(x[1]) * f);
  }
  static double pressure(const Vec<2>& x) { return -0.25 * (std::cos(2 * x[0]) + std::cos(2 * x[1])); }
};

template <>
struct TaylorGreen<3> {
  static constexpr double nu = 1.0 / 1600;
  static Vec<3> velocity(const Vec<3>& x, double) {
    return Vec<3>(std::sin(x[0]) * std::cos(x[1]) * std::cos(x[2]), -std::cos(x[0]) * std::sin(x[1]) * std::cos(x[2]), 0);
  }
  static double pressure(const Vec<3>& x) { return (std::cos(2 * x[0]) + std::cos(2 * x[1])) * (std::cos(2 * x[2]) + 2) / 16; }
};

template <int dim>
double kinetic_energy(const flow::FractionalStep<dim>& s) {
  double e = 0;
  for_each_cell(s.grid().box(), [&](int i, int j, int k) {
    for (int c = 0; c < dim; ++c) e += 0.5 * s.velocity(c)(i, j, k) * s.velocity(c)(i, j, k);
  });
  return e / double(s.grid().cell_count());
}

template <int dim>
void run(int n, double end_time) {
  std::array<int, dim> cells;
  cells.fill(n);
  grid::Grid<dim> g(cells, Vec<dim>::Zero(), Vec<dim>::Constant(2 * pi));
  grid::BoundaryConditions<dim> bc;
  for (int d = 0; d < dim; ++d) bc.set_axis(d, grid::BoundaryCondition<dim>::periodic());
  flow::FractionalStep<dim> s(g, bc, TaylorGreen<dim>::nu);
  s.set_initial([](const Vec<dim>& x) { return TaylorGreen<dim>::velocity(x, 0); }, TaylorGreen<dim>::pressure);

  const auto out = io::results_dir() / "taylor_green";
  io::CsvWriter csv(out / fmt::format("taylor_green_{}d_energy.csv", dim), {"t", "kinetic_energy", "dissipation_rate"});
  io::VtiWriter<dim> vti(g);
  double e_old = kinetic_energy(s), t_old = 0;
  csv.row({0, e_old, 0});
  flow::RunOptions o;
  o.end_time = end_time;
  o.cfl = 0.5;
  o.output_interval = end_time / 10;
  flow::run<flow::FractionalStep<dim>>(s, o, [&](const flow::FractionalStep<dim>& solver, int frame) {
    vti.clear();
    vti.add("velocity", solver.velocity()).add("pressure", solver.pressure());
    vti.write(out / fmt::format("taylor_green_{}d_{:04d}.vti", dim, frame), solver.time());
    const double e = kinetic_energy(solver);
    if (solver.time() > t_old) csv.row({solver.time(), e, -(e - e_old) / (solver.time() - t_old)});
    e_old = e;
    t_old = solver.time();
  });
  if (dim == 2) {
    double error = 0;
    for (int c = 0; c < dim; ++c)
      for_each_cell(g.box(), [&](int i, int j, int k) {
        error =
            std::max(error, std::abs(s.velocity(c)(i, j, k) - TaylorGreen<dim>::velocity(g.cell_centre(i, j, k), s.time())[c]));
      });
    fmt::print("Taylor-Green 2D, Re 100, {}²: max velocity error at t = {:.2f}: {:.3e}\n", n, s.time(), error);
  } else {
    fmt::print("Taylor-Green 3D, Re 1600, {}³: kinetic energy {:.5f} at t = {:.2f} (0.125 at t = 0); CSV in {}\n", n,
               kinetic_energy(s), s.time(), out.string());
  }
}

}  // namespace

int main(int argc, char** argv) try {
  int cells = 32;
  double end_time = 10;
  CLI::App app{"Taylor-Green vortices: the exact 2D decay, then the 3D breakdown at Re 1600 (Brachet et al. 1983)"};
  app.add_option("--cells", cells, "the 3D run's cells per axis")->check(CLI::Range(8, 1024))->capture_default_str();
  app.add_option("--end", end_time, "the 3D run's end time")->check(CLI::PositiveNumber)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  run<2>(64, 1.0);
  run<3>(cells, end_time);
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "taylor_green: {}\n", e.what());
  return 1;
}
