#include "dfsi/linalg/eigen_iterative.hpp"
#include "dfsi/linalg/fft.hpp"
#include "dfsi/linalg/green.hpp"
#include "unit/linalg/backend_suite.hpp"

TEST_CASE("FFT backend passes the backend suite", "[linalg][fft]") { dfsi::test::run_backend_suite<dfsi::linalg::Fft>(1e-11); }
TEST_CASE("Eigen conjugate-gradient backend passes the backend suite", "[linalg][eigen]") {
  dfsi::test::run_backend_suite<dfsi::linalg::EigenIterative>(1e-7);
}
TEST_CASE("Eigen BiCGSTAB backend passes the backend suite", "[linalg][eigen]") {
  dfsi::test::run_backend_suite<dfsi::linalg::EigenBicgstab>(1e-7);
}

namespace {
// The largest difference between the Green's-function columns and the FFT solver's own, over a
// few source cells and every cell, relative to the column's largest value.
template <int dim>
double green_column_error(const dfsi::linalg::GridOperator<dim>& op) {
  using namespace dfsi::linalg;
  FftSolver<dim> fft;
  fft.setup(op, FFTW_ESTIMATE);
  const GreenColumns<dim> green(op);
  const std::ptrdiff_t n = op.size();
  const auto size = static_cast<std::size_t>(n);
  std::vector<std::ptrdiff_t> all(size);
  for (std::ptrdiff_t m = 0; m < n; ++m) all[std::size_t(m)] = m;
  std::vector<double> unit(size, 0.0), solved(size), columns(size);
  double worst = 0;
  for (std::ptrdiff_t r : {std::ptrdiff_t(0), n / 3, n - 1}) {
    unit[std::size_t(r)] = 1;
    fft.solve(unit.data(), solved.data());
    unit[std::size_t(r)] = 0;
    green.gather(r, all, columns.data());
    double scale = 0, error = 0;
    for (std::ptrdiff_t m = 0; m < n; ++m) {
      scale = std::max(scale, std::abs(solved[std::size_t(m)]));
      error = std::max(error, std::abs(solved[std::size_t(m)] - columns[std::size_t(m)]));
    }
    worst = std::max(worst, error / scale);
  }
  return worst;
}
}  // namespace

TEST_CASE("Green's-function columns equal the FFT solver's for every pair of face conditions", "[linalg][green]") {
  using dfsi::linalg::Side;
  const Side kinds[][2] = {{Side::Neumann, Side::Neumann},
                           {Side::Dirichlet, Side::Dirichlet},
                           {Side::Neumann, Side::Dirichlet},
                           {Side::Dirichlet, Side::Neumann},
                           {Side::Periodic, Side::Periodic}};
  for (const auto& x : kinds)
    for (const auto& y : kinds)
      for (double diagonal : {0.0, 30.0}) {
        dfsi::linalg::GridOperator<2> op;
        op.cells = {12, 10};
        op.spacing = {0.1, 0.07};
        op.side = {x[0], x[1], y[0], y[1]};
        op.diagonal = diagonal;
        op.laplacian = 0.5;
        INFO("sides " << int(x[0]) << int(x[1]) << int(y[0]) << int(y[1]) << ", diagonal " << diagonal);
        CHECK(green_column_error(op) < 1e-12);
      }
  for (const auto& z : kinds)
    for (double diagonal : {0.0, 30.0}) {
      dfsi::linalg::GridOperator<3> op;
      op.cells = {8, 6, 10};
      op.spacing = {0.1, 0.1, 0.05};
      op.side = {Side::Neumann, Side::Dirichlet, Side::Periodic, Side::Periodic, z[0], z[1]};
      op.diagonal = diagonal;
      op.laplacian = 2.0;
      INFO("z sides " << int(z[0]) << int(z[1]) << ", diagonal " << diagonal);
      CHECK(green_column_error(op) < 1e-12);
    }
  dfsi::linalg::GridOperator<2> odd;
  odd.cells = {7, 8};
  odd.spacing = {0.1, 0.1};
  odd.side = {Side::Periodic, Side::Periodic, Side::Neumann, Side::Neumann};
  CHECK_FALSE(dfsi::linalg::GreenColumns<2>::available(odd));
  CHECK_THROWS_WITH(dfsi::linalg::GreenColumns<2>(odd), Catch::Contains("odd length"));
}
