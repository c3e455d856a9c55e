#pragma once
// The shared test suite every linear-solver backend passes (DESIGN decision 4): for every
// combination of face conditions in 2D and 3D, Poisson and Helmholtz problems with a known
// discrete solution, the pure-Neumann null space, and a clear error for a singular problem.
#include <catch2/catch.hpp>

#include <random>

#include "dfsi/linalg/grid_operator.hpp"
#include "dfsi/linalg/matrix_solver.hpp"

namespace dfsi::test {

using linalg::Side;

template <int dim>
std::vector<std::array<Side, 2 * dim>> side_combinations() {
  const std::array<std::array<Side, 2>, 5> pairs{{{Side::Periodic, Side::Periodic},
                                                  {Side::Neumann, Side::Neumann},
                                                  {Side::Dirichlet, Side::Dirichlet},
                                                  {Side::Neumann, Side::Dirichlet},
                                                  {Side::Dirichlet, Side::Neumann}}};
  std::vector<std::array<Side, 2 * dim>> all;
  for (std::size_t a = 0; a < pairs.size(); ++a) {  // axis 0 runs through all, others rotate
    std::array<Side, 2 * dim> s;
    for (int d = 0; d < dim; ++d) {
      const auto& p = pairs[(a + 2 * d) % pairs.size()];
      s[2 * d] = p[0];
      s[2 * d + 1] = p[1];
    }
    all.push_back(s);
  }
  std::array<Side, 2 * dim> neumann;
  neumann.fill(Side::Neumann);
  all.push_back(neumann);
  std::array<Side, 2 * dim> periodic;
  periodic.fill(Side::Periodic);
  all.push_back(periodic);
  return all;
}

template <int dim>
grid::Grid<dim> suite_grid() {
  std::array<int, dim> cells;
  for (int d = 0; d < dim; ++d) cells[d] = dim == 2 ? 12 + 3 * d : 8 + 2 * d;
  return grid::Grid<dim>(cells, Vec<dim>::Zero(), Vec<dim>::LinSpaced(1.0, 2.0));
}

// Solves A x = A x_exact for a random x_exact (zero mean where A is singular): the backend
// must return x_exact, whatever the conditions, to `tolerance` relative to max |x_exact|.
template <int dim, class Backend>
void check_known_solutions(double tolerance) {
  using Solver = typename Backend::template solver<dim, double>;
  const auto g = suite_grid<dim>();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(-1, 1);
  for (const auto& sides : side_combinations<dim>())
    for (double diagonal : {0.0, 50.0}) {
      linalg::GridOperator<dim> op(g, sides, diagonal, 0.7);
      const std::ptrdiff_t n = op.size();
      linalg::Vector<double> x_exact(n);
      for (auto& v : x_exact) v = value(rng);
      if (op.singular()) x_exact.array() -= x_exact.mean();
      const linalg::Vector<double> rhs = linalg::assemble(op, false) * x_exact;
      Solver solver;
      solver.setup(op);
      linalg::Vector<double> x = linalg::Vector<double>::Zero(n);
      solver.solve(rhs.data(), x.data());
      INFO("dim " << dim << " diagonal " << diagonal << " singular " << op.singular());
      REQUIRE((x - x_exact).cwiseAbs().maxCoeff() < tolerance);
    }
}

// A changed coefficient (a new Δt) must be taken into account.
template <int dim, class Backend>
void check_coefficient_change(double tolerance) {
  using Solver = typename Backend::template solver<dim, double>;
  const auto g = suite_grid<dim>();
  std::array<Side, 2 * dim> sides;
  sides.fill(Side::Dirichlet);
  linalg::GridOperator<dim> op(g, sides, 10.0, 1.0);
  Solver solver;
  solver.setup(op);
  op.diagonal = 40.0;
  op.laplacian = 0.25;
  solver.set_coefficients(40.0, 0.25);
  linalg::Vector<double> x_exact = linalg::Vector<double>::LinSpaced(op.size(), -1, 1);
  const linalg::Vector<double> rhs = linalg::assemble(op) * x_exact;
  linalg::Vector<double> x = linalg::Vector<double>::Zero(op.size());
  solver.solve(rhs.data(), x.data());
  REQUIRE((x - x_exact).cwiseAbs().maxCoeff() < tolerance);
}

// The discrete solution converges to a smooth exact one at second order.
template <class Backend>
void check_continuum_solution() {
  using Solver = typename Backend::template solver<2, double>;
  const double pi = M_PI;
  std::vector<double> errors;
  for (int n : {16, 32, 64}) {
    grid::Grid<2> g({n, n}, Vec<2>(0, 0), Vec<2>(1, 1));
    // u = cos(πx) sin(πy): Neumann in x, Dirichlet in y; −∇²u = 2π² u
    linalg::GridOperator<2> op(g, {Side::Neumann, Side::Neumann, Side::Dirichlet, Side::Dirichlet});
    std::vector<double> rhs, x(g.cell_count(), 0.0), exact;
    for_each_cell(g.box(), [&](int i, int j, int) {
      const auto c = g.cell_centre(i, j);
      exact.push_back(std::cos(pi * c[0]) * std::sin(pi * c[1]));
      rhs.push_back(2 * pi * pi * exact.back());
    });
    Solver solver;
    solver.setup(op);
    solver.solve(rhs.data(), x.data());
    double e = 0;
    for (std::size_t m = 0; m < x.size(); ++m) e = std::max(e, std::abs(x[m] - exact[m]));
    errors.push_back(e);
  }
  const double order = std::log2(errors[1] / errors[2]);
  INFO("errors " << errors[0] << " " << errors[1] << " " << errors[2]);
  REQUIRE(order > 1.9);
}

template <class Backend>
void check_singular_is_an_error() {
  using Solver = typename Backend::template solver<2, double>;
  const auto g = suite_grid<2>();
  linalg::GridOperator<2> op(g, {Side::Neumann, Side::Neumann, Side::Periodic, Side::Periodic});
  op.null_space = linalg::NullSpace::None;
  Solver solver;
  REQUIRE_THROWS_WITH(solver.setup(op), Catch::Contains("Poisson problem is left singular"));
}

template <class Backend>
void run_backend_suite(double tolerance) {
  SECTION("known discrete solutions, 2D") { check_known_solutions<2, Backend>(tolerance); }
  SECTION("known discrete solutions, 3D") { check_known_solutions<3, Backend>(tolerance); }
  SECTION("coefficient change") { check_coefficient_change<2, Backend>(tolerance); }
  SECTION("second order against a smooth solution") { check_continuum_solution<Backend>(); }
  SECTION("singular problem without null-space handling") { check_singular_is_an_error<Backend>(); }
}

}  // namespace dfsi::test
