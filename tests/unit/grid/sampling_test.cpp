// Reading fields between cell centres (grid/sampling.hpp) and published curves between their
// points (io/reference_curve.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "dfsi/grid/sampling.hpp"
#include "dfsi/io/reference_curve.hpp"
#include "support/scratch.hpp"

using namespace dfsi;

TEST_CASE("Sampling a field is exact for linear fields and clamps at the walls", "[grid]") {
  const grid::Grid<2> g2({8, 6}, Vec<2>(0, 0), Vec<2>(2, 1.5));
  grid::Field<2> f2(g2.box(), 1);
  for_each_cell(g2.box(),
                [&](int i, int j, int k) { f2(i, j, k) = 1 + 2 * g2.cell_centre(i, j, k)[0] - 3 * g2.cell_centre(i, j, k)[1]; });
  CHECK(grid::sample(f2, g2, Vec<2>(0.77, 0.41)) == Approx(1 + 2 * 0.77 - 3 * 0.41).epsilon(1e-14));
  // past a wall: the value at the nearest centre (0.125, 0.125)
  CHECK(grid::sample(f2, g2, Vec<2>(-1, -1)) == Approx(1 + 2 * 0.125 - 3 * 0.125).epsilon(1e-14));

  const grid::Grid<3> g3({5, 6, 7}, Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
  grid::VectorField<3> u{grid::Field<3>(g3.box(), 1), grid::Field<3>(g3.box(), 1), grid::Field<3>(g3.box(), 1)};
  for_each_cell(g3.box(), [&](int i, int j, int k) {
    const Vec<3> x = g3.cell_centre(i, j, k);
    for (int d = 0; d < 3; ++d) u[std::size_t(d)](i, j, k) = x[0] + 2 * x[1] + 3 * x[2] + d;
  });
  const Vec<3> x(0.31, 0.52, 0.68), v = grid::sample(u, g3, x);
  for (int d = 0; d < 3; ++d) CHECK(v[d] == Approx(0.31 + 2 * 0.52 + 3 * 0.68 + d).epsilon(1e-14));
}

TEST_CASE("A reference curve interpolates between its points and is NaN outside them", "[io]") {
  const auto path = test_support::scratch("dfsi_sampling", "reference_curve.csv");
  {
    std::ofstream out(path);
    out << "x,y\n2,20\n0,0\n1,10\n";  // unsorted on purpose
  }
  const io::ReferenceCurve curve(path);
  CHECK(curve(0.25) == Approx(2.5));
  CHECK(curve(1.5) == Approx(15));
  CHECK(curve(2) == Approx(20));
  CHECK(std::isnan(curve(2.5)));
  CHECK(std::isnan(curve(-0.1)));
  CHECK(curve.front() == 0);
  CHECK(curve.back() == 2);
}
