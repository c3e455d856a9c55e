#include <catch2/catch.hpp>

#include <random>

#include "dfsi/geometry/block.hpp"
#include "dfsi/geometry/distance_grid.hpp"
#include "dfsi/geometry/ellipsoid.hpp"
#include "dfsi/geometry/gaussian_bump.hpp"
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

TEMPLATE_TEST_CASE_SIG("Shapes: f and the signed distance agree in sign, volumes match", "[geometry]", ((int D), D), 2, 3) {
  check_shape<D>(geometry::Sphere<D>{0.7});
  geometry::Ellipsoid<D> e;
  for (int d = 0; d < D; ++d) e.semi_axes[d] = 0.5 + 0.4 * d;
  check_shape<D>(e);
  geometry::Block<D> b;
  for (int d = 0; d < D; ++d) b.half[d] = 0.3 + 0.25 * d;
  check_shape<D>(b);
  check_shape<D>(geometry::GaussianBump<D>{2.0, 0.5, 3.0, 0.5});
}

TEMPLATE_TEST_CASE_SIG("Ellipsoid signed distance is the Euclidean distance to its surface", "[geometry]", ((int D), D), 2, 3) {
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

TEST_CASE("Ellipse distance from inside, on the axes and at the centre, is the smallest over its surface", "[geometry]") {
  const geometry::Ellipsoid<2> e{Vec<2>(0.6, 0.9)};
  for (const Vec<2>& x : {Vec<2>(0, 0), Vec<2>(0, 0.1), Vec<2>(0, 0.5), Vec<2>(0.2, 0), Vec<2>(0.1, 0.3)}) {
    double nearest = 1e9;
    for (int m = 0; m < 200000; ++m) {
      const double a = 2 * M_PI * m / 200000;
      nearest = std::min(nearest, (Vec<2>(0.6 * std::cos(a), 0.9 * std::sin(a)) - x).norm());
    }
    INFO("x = (" << x[0] << ", " << x[1] << ")");
    CHECK(e.signed_distance(x) == Approx(nearest).margin(1e-6));
  }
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

TEST_CASE("The Gaussian bump (7-1): the crest distance is Euclidean", "[geometry]") {
  const geometry::GaussianBump<2> bump{10.0, 0.2, 10.0, 1.0};
  CHECK(bump.surface(Vec<2>(0, 9.5)) == Approx(0.5));                         // f = 10 exp(−0.2 x²) − y
  CHECK(bump.signed_distance(Vec<2>(0, 10.4)) == Approx(-0.4).margin(1e-9));  // above the top
  // a point on the crest moved by s along its normal is at distance −s
  for (double x0 : {0.8, 2.0, 4.0})
    for (double s : {0.1, -0.1, 0.3}) {
      const double y0 = 10 * std::exp(-0.2 * x0 * x0), slope = -0.4 * x0 * y0;
      const Vec<2> normal = Vec<2>(-slope, 1).normalized();
      CHECK(bump.signed_distance(Vec<2>(x0, y0) + s * normal) == Approx(-s).margin(1e-7));
    }
  CHECK(bump.signed_distance(Vec<2>(9.0, -0.8)) == Approx(0.2).margin(1e-9));  // nearest the base
}

TEMPLATE_TEST_CASE_SIG("A distance grid sampled from an ellipsoid reproduces it", "[geometry]", ((int D), D), 2, 3) {
  geometry::Ellipsoid<D> e;
  for (int d = 0; d < D; ++d) e.semi_axes[d] = 0.6 + 0.3 * d;
  auto errors = [&](double h) {
    std::array<int, D> nodes;
    Vec<D> lower;
    for (int d = 0; d < D; ++d) {
      nodes[d] = int(std::round(2 * (e.semi_axes[d] + 0.4) / h)) + 1;
      lower[d] = -0.5 * h * (nodes[d] - 1);
    }
    const auto grid = geometry::DistanceGrid<D>::sampled([&](const Vec<D>& x) { return e.signed_distance(x); }, lower, h, nodes);
    double distance = 0;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int s = 0; s < 2000; ++s) {
      Vec<D> x;
      for (int d = 0; d < D; ++d) x[d] = (e.semi_axes[d] + 0.2) * u(rng);
      distance = std::max(distance, std::abs(grid.signed_distance(x) - e.signed_distance(x)));
    }
    const double volume = std::abs(grid.volume() / e.volume() - 1);
    const double inertia =
        ((grid.principal_inertia(2.0) - e.principal_inertia(2.0)).cwiseAbs().maxCoeff()) / e.principal_inertia(2.0).maxCoeff();
    return std::array<double, 3>{distance, volume, inertia};
  };
  const auto coarse = errors(0.1), fine = errors(0.05);
  for (int m = 0; m < 3; ++m) {
    INFO("quantity " << m << ": " << coarse[m] << " at h = 0.1, " << fine[m] << " at h = 0.05");
    CHECK(fine[m] < 0.02);
    CHECK(fine[m] < 0.6 * coarse[m]);  // converges
  }
  CHECK(coarse[0] < 0.02);  // multilinear interpolation of a smooth distance: O(h²)
  // outside the samples: the distance keeps falling
  Vec<D> far = Vec<D>::Zero();
  far[0] = 5;
  const auto grid =
      geometry::DistanceGrid<D>::sampled([&](const Vec<D>& x) { return e.signed_distance(x); }, Vec<D>::Constant(-1.5), 0.1,
                                         [] {
                                           std::array<int, D> n;
                                           n.fill(31);
                                           return n;
                                         }());
  CHECK(grid.signed_distance(far) < -4);
}

TEST_CASE("A distance grid refuses an off-centre body and says where its centroid is", "[geometry]") {
  const geometry::Sphere<2> disk{0.5};
  const auto off = [&](const Vec<2>& x) { return disk.signed_distance(Vec<2>(x - Vec<2>(0.4, 0))); };
  CHECK_THROWS_WITH((geometry::DistanceGrid<2>::sampled(off, Vec<2>(-1, -1), 0.05, {41, 41})), Catch::Contains("centroid"));
}
