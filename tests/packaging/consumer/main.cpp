// Builds against the installed headers and runs a few steps of a 2D cavity with both the FFT
// and the CHOLMOD backend, and the README's Solver example (a disk sinking in a box).
#include <dfsi/dfsi.hpp>
#include <dfsi/linalg/cholmod/cholmod.hpp>
#include <dfsi/solver.hpp>
#include <dfsi/spm/two_projection.hpp>
#ifdef CONSUMER_WITH_PETSC
#include <dfsi/linalg/petsc/petsc.hpp>
#endif

template <class Backend>
double run() {
  dfsi::grid::Grid<2> g({16, 16}, dfsi::Vec<2>(0, 0), dfsi::Vec<2>(1, 1));
  dfsi::grid::BoundaryConditions<2> bc;
  bc.set(1, 1, dfsi::grid::BoundaryCondition<2>::moving_wall(dfsi::Vec<2>(1, 0)));
  dfsi::flow::FractionalStep<2, Backend> s(g, bc, 0.01);
  s.set_initial([](const dfsi::Vec<2>&) { return dfsi::Vec<2>(0, 0); });
  for (int i = 0; i < 10; ++i) s.step(0.01);
  return s.velocity(0)(8, 15);
}

struct Mine : dfsi::DefaultPolicies {
  template <int d>
  using interface = dfsi::spm::TwoProjection<d>;
  using coupling = dfsi::coupling::QuasiNewton;
};

double sink() {
  dfsi::grid::Grid<2> grid({64, 64}, dfsi::Vec<2>(0, 0), dfsi::Vec<2>(1, 1));
  dfsi::grid::BoundaryConditions<2> bc;
  dfsi::spm::Parameters<2> spm;
  spm.interface_thickness = 0.02;
  spm.gravity = dfsi::Vec<2>(0, -1);
  dfsi::Solver<2, Mine> solver(grid, bc, 1e-2, spm);
  dfsi::rigid::State<2> start;
  start.position = dfsi::Vec<2>(0.5, 0.8);
  solver.add(dfsi::particles::Particle<2>(0, dfsi::geometry::Sphere<2>{0.05}, 2.0, start));
  while (solver.time() < 0.05) solver.step(solver.time_step(0.5));
  return solver.particles()[0].state().velocity[1];
}

int main() {
  const double a = run<dfsi::linalg::Fft>(), b = run<dfsi::linalg::Cholmod>();
  fmt::print("consumer: u = {:.12f} (fft), {:.12f} (cholmod)\n", a, b);
  bool ok = std::abs(a - b) < 1e-10 && a > 0;
#ifdef CONSUMER_WITH_PETSC
  const double c = run<dfsi::linalg::Petsc>();
  fmt::print("consumer: u = {:.12f} (petsc)\n", c);
  ok = ok && std::abs(a - c) < 1e-8;
#endif
  const double v = sink();
  fmt::print("consumer: the disk sinks at {:.4f}\n", v);
  ok = ok && v < 0;
  return ok ? 0 : 1;
}
