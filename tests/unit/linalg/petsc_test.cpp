#include "dfsi/linalg/petsc/petsc.hpp"
#include "dfsi/flow/fractional_step.hpp"
#include "dfsi/linalg/fft.hpp"
#include "unit/linalg/backend_suite.hpp"

TEST_CASE("PETSc backend passes the backend suite", "[linalg][petsc]") {
  dfsi::test::run_backend_suite<dfsi::linalg::Petsc>(1e-7);
}

TEST_CASE("The flow solver on PETSc follows the one on FFT", "[linalg][petsc]") {
  using namespace dfsi;
  auto run = [](auto backend) {
    using Backend = decltype(backend);
    grid::Grid<2> g({24, 24}, Vec<2>(0, 0), Vec<2>(1, 1));
    grid::BoundaryConditions<2> bc;
    bc.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(1, 0)));
    flow::FractionalStep<2, Backend> s(g, bc, 0.01);
    s.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
    for (int i = 0; i < 20; ++i) s.step(0.01);
    std::vector<double> u;
    for_each_cell(g.box(), [&](int i, int j, int k) { u.push_back(s.velocity(0)(i, j, k)); });
    return u;
  };
  const auto a = run(linalg::Fft{}), b = run(linalg::Petsc{});
  double diff = 0;
  for (std::size_t m = 0; m < a.size(); ++m) diff = std::max(diff, std::abs(a[m] - b[m]));
  REQUIRE(diff < 1e-8);
}
