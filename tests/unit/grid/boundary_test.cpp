#include <catch2/catch.hpp>

#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/parallel/serial.hpp"

using namespace dfsi;

namespace {
// A field holding a linear function of the cell centres, ghosts filled by `rules`.
template <int dim>
grid::Field<dim> linear_field(const grid::Grid<dim>& g, const Vec<dim>& slope) {
  grid::Field<dim> f(g.box(), 2);
  for_each_cell(g.box(), [&](int i, int j, int k) { f(i, j, k) = 1 + slope.dot(g.cell_centre(i, j, k)); });
  return f;
}
template <int dim>
grid::Grid<dim> unit_grid(int n) {
  std::array<int, dim> cells;
  cells.fill(n);
  return grid::Grid<dim>(cells, Vec<dim>::Zero(), Vec<dim>::Ones());
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("Ghost rules impose their condition at the face", "[grid][boundary]", ((int D), D), 2, 3) {
  const auto g = unit_grid<D>(6);
  const parallel::Serial<D> serial(g);
  const Vec<D> slope = Vec<D>::LinSpaced(0.5, 1.5);
  const std::ptrdiff_t face_cells = g.box().slab(0, 0).count();
  std::vector<double> b(face_cells, 3.0);

  SECTION("Dirichlet: the mean of ghost and boundary cell is the face value, both layers mirror") {
    auto f = linear_field(g, slope);
    parallel::GhostRules<D> r;
    r.rule.fill(grid::Ghost::Dirichlet);
    r.value[0] = &b;
    serial.fill_ghosts(f, r);
    for_each_cell(g.box().slab(0, 0), [&](int, int j, int k) {
      CHECK(0.5 * (f(-1, j, k) + f(0, j, k)) == Approx(3.0));
      CHECK(0.5 * (f(-2, j, k) + f(1, j, k)) == Approx(3.0));
    });
    for_each_cell(g.box().slab(1, 5), [&](int i, int, int k) {  // no values: zero
      CHECK(0.5 * (f(i, 6, k) + f(i, 5, k)) == Approx(0.0).margin(1e-14));
    });
  }
  SECTION("Neumann: zero normal difference at the face") {
    auto f = linear_field(g, slope);
    parallel::GhostRules<D> r;
    r.rule.fill(grid::Ghost::Neumann);
    serial.fill_ghosts(f, r);
    for_each_cell(g.box().slab(D - 1, 5), [&](int i, int j, int k) {
      const int ghost[3] = {i + (D == 2 ? 0 : 0), j + (D == 2 ? 1 : 0), k + (D == 3 ? 1 : 0)};
      CHECK(f(ghost[0], ghost[1], ghost[2]) == Approx(f(i, j, k)));
    });
  }
  SECTION("Periodic: ghosts are the cells one period away") {
    auto f = linear_field(g, slope);
    parallel::GhostRules<D> r;
    r.rule.fill(grid::Ghost::Periodic);
    serial.fill_ghosts(f, r);
    for_each_cell(g.box().slab(0, 0), [&](int, int j, int k) {
      CHECK(f(-1, j, k) == f(5, j, k));
      CHECK(f(-2, j, k) == f(4, j, k));
      CHECK(f(6, j, k) == f(0, j, k));
    });
  }
  SECTION("Extrapolate: a linear field continues into the ghosts") {
    auto f = linear_field(g, slope);
    parallel::GhostRules<D> r;
    r.rule.fill(grid::Ghost::Extrapolate);
    serial.fill_ghosts(f, r);
    const double h = g.spacing(0);
    for_each_cell(g.box().slab(0, 0), [&](int, int j, int k) {
      CHECK(f(-1, j, k) == Approx(f(0, j, k) - slope[0] * h));
      CHECK(f(-2, j, k) == Approx(f(0, j, k) - 2 * slope[0] * h));
    });
  }
}

TEMPLATE_TEST_CASE_SIG("Velocity boundary kinds map to per-component ghost rules", "[grid][boundary]", ((int D), D), 2, 3) {
  using Bc = grid::BoundaryCondition<D>;
  grid::BoundaryConditions<D> bcs;
  Vec<D> wall = Vec<D>::Zero();
  wall[1] = 2.0;  // the low-x wall slides along y
  bcs.set(0, 0, Bc::moving_wall(wall)).set(0, 1, Bc::convective_outflow());
  bcs.set(1, 0, Bc::slip()).set(1, 1, Bc::zero_gradient());
  if (D == 3) bcs.set_axis(D - 1, Bc::periodic());
  REQUIRE_NOTHROW(bcs.validate());

  for (int c = 0; c < D; ++c) {
    CHECK(bcs.velocity_ghost(0, 0, c) == grid::Ghost::Dirichlet);  // moving wall
    CHECK(bcs.velocity_ghost(0, 1, c) == grid::Ghost::Dirichlet);  // outflow value from (3-4)
    CHECK(bcs.velocity_ghost(1, 0, c) == (c == 1 ? grid::Ghost::Dirichlet : grid::Ghost::Neumann));
    CHECK(bcs.velocity_ghost(1, 1, c) == grid::Ghost::Neumann);
    if (D == 3) CHECK(bcs.velocity_ghost(D - 1, 0, c) == grid::Ghost::Periodic);
  }
  CHECK(bcs.face(0, 0).velocity(Vec<D>::Zero(), 0.0)[1] == 2.0);
  CHECK(bcs.pressure_increment_ghost(0, 0) == grid::Ghost::Neumann);
  CHECK(bcs.pressure_increment_ghost(1, 1) == grid::Ghost::Dirichlet);  // open face
  CHECK(bcs.pressure_ghost(0, 0) == grid::Ghost::Extrapolate);
  CHECK(bcs.normal_velocity_prescribed(0, 1));
  CHECK_FALSE(bcs.normal_velocity_prescribed(1, 1));
}

TEST_CASE("Bad boundary conditions and grids stop with a message naming the problem", "[grid][errors]") {
  using Bc = grid::BoundaryCondition<2>;
  grid::BoundaryConditions<2> bcs;
  bcs.set(0, 0, Bc::periodic());
  CHECK_THROWS_WITH(bcs.validate(), Catch::Contains("periodic boundary on the low x face is paired "
                                                    "with a non-periodic one"));
  grid::BoundaryConditions<2> wall;
  wall.set(1, 1, Bc::moving_wall(Vec<2>(1.0, 0.5)));
  CHECK_THROWS_WITH(wall.validate(), Catch::Contains("normal velocity"));

  CHECK_THROWS_AS(grid::Grid<2>({0, 8}, Vec<2>(0, 0), Vec<2>(1, 1)), dfsi::Error);
  CHECK_THROWS_WITH(grid::Grid<3>({8, -2, 8}, Vec<3>(0, 0, 0), Vec<3>(1, 1, 1)),
                    Catch::Contains("number of cells along y must be positive, got -2"));
  CHECK_THROWS_WITH(grid::Grid<2>({8, 8}, Vec<2>(0, 1), Vec<2>(1, 1)), Catch::Contains("upper bound along y"));
}
