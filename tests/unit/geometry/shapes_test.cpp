#include <catch2/catch.hpp>

#include <random>

#include "dfsi/geometry/block.hpp"
#include "dfsi/geometry/ellipsoid.hpp"
#include "dfsi/geometry/sphere.hpp"

using namespace dfsi;

namespace {
// Monte Carlo checks over the bounding box: the sign of f and of the signed distance agree,
// and the volume of {f > 0} matches volume().
template <int dim, class Shape>
void check_shape(const Shape& shape) {
  std::mt19937 rng(5);
  const Vec<dim> half = shape.half_extent() * 1.2;
  std::uniform_real_distribution<double> u(-1, 1);
  const int samples = 200000;
  int inside = 0;
  for (int s = 0; s < samples; ++s) {
    Vec<dim> x;
    for (int d = 0; d < dim; ++d) x[d] = half[d] * u(rng);
    const double f = shape.surface(x), dist = shape.signed_distance(x);
    REQUIRE((f > 0) == (dist > 0));
    inside += f > 0;
  }
  const double box_volume = (2 * half).prod();
  const double estimate = box_volume * inside / samples;
  const double sigma = box_volume * std::sqrt(inside * (1.0 - double(inside) / samples)) / samples;
  CHECK(std::abs(estimate - shape.volume()) < 4 * sigma);
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("Shapes: f and the signed distance agree in sign, volumes match", "[geometry]",
                       ((int D), D), 2, 3) {
  check_shape<D>(geometry::Sphere<D>{0.7});
  geometry::Ellipsoid<D> e;
  for (int d = 0; d < D; ++d) e.semi_axes[d] = 0.5 + 0.4 * d;
  check_shape<D>(e);
  geometry::Block<D> b;
  for (int d = 0; d < D; ++d) b.half[d] = 0.3 + 0.25 * d;
  check_shape<D>(b);
}

TEMPLATE_TEST_CASE_SIG("Ellipsoid signed distance is the Euclidean distance to its surface", "[geometry]",
                       ((int D), D), 2, 3) {
  geometry::Ellipsoid<D> e;
  for (int d = 0; d < D; ++d) e.semi_axes[d] = 1.0 + d;
  // along an axis the distance is exact: |x_i| − a_i
  for (int d = 0; d < D; ++d) {
    Vec<D> x = Vec<D>::Zero();
    x[d] = e.semi_axes[d] + 0.3;
    CHECK(e.signed_distance(x) == Approx(-0.3).margin(1e-9));
    x[d] = 0.25;
    if (d == 0) CHECK(e.signed_distance(x) == Approx(e.semi_axes[0] - 0.25).margin(1e-9));
  }
  // a point on the surface moved by s along the outward normal is at distance −s
  Vec<D> p = e.semi_axes.cwiseProduct(Vec<D>::Constant(1.0 / std::sqrt(double(D))));
  const Vec<D> n = p.cwiseQuotient(e.semi_axes.cwiseProduct(e.semi_axes)).normalized();
  for (double s : {0.05, 0.2, -0.1}) CHECK(e.signed_distance(p + s * n) == Approx(-s).margin(1e-9));
}

TEST_CASE("Principal moments of inertia match the closed forms", "[geometry]") {
  CHECK(geometry::Sphere<2>{2.0}.principal_inertia(1.0)[0] == Approx(M_PI * 16 / 2));
  CHECK(geometry::Sphere<3>{1.0}.principal_inertia(3.0)[1] == Approx(0.4 * 4 * M_PI));
  geometry::Block<3> b{Vec<3>(0.5, 1.0, 1.5)};  // 1 × 2 × 3
  const auto I = b.principal_inertia(1.0);
  CHECK(I[0] == Approx(6.0 * (4 + 9) / 12));
  CHECK(I[2] == Approx(6.0 * (1 + 4) / 12));
  geometry::Ellipsoid<2> e{Vec<2>(2.0, 1.0)};
  CHECK(e.principal_inertia(1.0)[0] == Approx(2 * M_PI * 5 / 4));
}
