// Builds against the installed headers and runs a few steps of a 2D cavity with both the FFT
// and the CHOLMOD backend.
#include <dfsi/dfsi.hpp>
#include <dfsi/linalg/cholmod/cholmod.hpp>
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

int main() {
  const double a = run<dfsi::linalg::Fft>(), b = run<dfsi::linalg::Cholmod>();
  fmt::print("consumer: u = {:.12f} (fft), {:.12f} (cholmod)\n", a, b);
  bool ok = std::abs(a - b) < 1e-10 && a > 0;
#ifdef CONSUMER_WITH_PETSC
  const double c = run<dfsi::linalg::Petsc>();
  fmt::print("consumer: u = {:.12f} (petsc)\n", c);
  ok = ok && std::abs(a - c) < 1e-8;
#endif
  return ok ? 0 : 1;
}
