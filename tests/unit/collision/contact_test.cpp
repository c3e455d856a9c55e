// Contact geometry of shape pairs and of shapes with walls against closed forms, and the
// neighbour search against the all-pairs answer.
#include <catch2/catch.hpp>

#include <random>

#include "dfsi/collision/cell_list.hpp"
#include "dfsi/collision/contact.hpp"

using namespace dfsi;
using collision::Placed;

namespace {
template <int dim>
Vec<dim> along(double x, double y, double z = 0) {
  Vec<dim> v;
  v[0] = x, v[1] = y;
  if constexpr (dim == 3) v[2] = z;
  return v;
}
template <class T>
using Given = typename std::common_type<T>::type;  // not deduced from
// a shape's placement; the shape must outlive it
template <int dim>
Placed<dim> at(const geometry::Shape<dim>& s, const Given<Vec<dim>>& x, const rigid::Orientation<dim>& q = {}) {
  return {&s, x, q};
}
template <int dim>
void check_contact(const collision::Contact<dim>& c, double gap, const Given<Vec<dim>>& normal, const Given<Vec<dim>>& point,
                   double tolerance) {
  CHECK(c.gap == Approx(gap).margin(tolerance));
  CHECK((c.normal - normal).norm() < 10 * tolerance);
  CHECK((c.point - point).norm() < 10 * tolerance);
}
// rotates (−1, −1, −1)/√3 onto −y in 3D (a cube's vertex down), and by 45° in 2D
template <int dim>
rigid::Orientation<dim> vertex_down() {
  if constexpr (dim == 2) {
    return rigid::Orientation<2>(M_PI / 4);
  } else {
    return rigid::Orientation<3>(Eigen::Quaterniond::FromTwoVectors(Vec<3>(-1, -1, -1).normalized(), Vec<3>(0, -1, 0)));
  }
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("contact: two spheres, closed form", "[collision]", ((int D), D), 2, 3) {
  const geometry::Shape<D> a = geometry::Sphere<D>{0.8}, b = geometry::Sphere<D>{0.6};
  const Vec<D> u = Vec<D>::Ones().normalized(), xa = Vec<D>::Constant(0.2);
  check_contact(collision::contact(at(a, xa), at(b, Vec<D>(xa + 1.3 * u))), -0.1, u, Vec<D>(xa + 0.75 * u), 1e-14);
  check_contact(collision::contact(at(b, Vec<D>(xa + 1.6 * u)), at(a, xa)), 0.2, Vec<D>(-u), Vec<D>(xa + 0.9 * u), 1e-14);
}

TEMPLATE_TEST_CASE_SIG("contact: two ellipsoids tip to tip, by the surface search", "[collision]", ((int D), D), 2, 3) {
  // each tip is more curved than the overlap is deep, so the depth is the tips' overlap
  const geometry::Shape<D> a = geometry::Ellipsoid<D>{along<D>(1, 0.5, 0.4)},
                           b = geometry::Ellipsoid<D>{along<D>(0.7, 0.3, 0.35)};
  const Vec<D> x = Vec<D>::UnitX();
  check_contact(collision::contact(at(a, Vec<D>::Zero()), at(b, Vec<D>(1.6 * x))), -0.1, x, Vec<D>(0.95 * x), 1e-7);
  check_contact(collision::contact(at(b, Vec<D>(1.9 * x)), at(a, Vec<D>::Zero())), 0.2, Vec<D>(-x), Vec<D>(1.1 * x), 1e-7);
}

TEMPLATE_TEST_CASE_SIG("contact: a block's vertex in a block's face", "[collision]", ((int D), D), 2, 3) {
  const geometry::Shape<D> cube = geometry::Block<D>{Vec<D>::Constant(0.5)}, slab = geometry::Block<D>{along<D>(2, 0.5, 2)};
  const double vertex = 0.5 * std::sqrt(double(D)), y = 1.2, gap = y - vertex - 0.5;
  const Vec<D> down = -Vec<D>::UnitY(), corner = Vec<D>(y * Vec<D>::UnitY() + vertex * down);
  check_contact(collision::contact(at(cube, Vec<D>(y * Vec<D>::UnitY()), vertex_down<D>()), at(slab, Vec<D>::Zero())), gap, down,
                Vec<D>(corner + gap / 2 * down), 1e-7);
}

TEMPLATE_TEST_CASE_SIG("contact: a sphere and a block, closed form", "[collision]", ((int D), D), 2, 3) {
  const geometry::Shape<D> ball = geometry::Sphere<D>{0.5}, slab = geometry::Block<D>{along<D>(1, 0.5, 1)};
  const Vec<D> centre = along<D>(0.3, 0.95, -0.2), up = Vec<D>::UnitY();
  const Vec<D> point = Vec<D>(centre - 0.475 * up);
  check_contact(collision::contact(at(ball, centre), at(slab, Vec<D>::Zero())), -0.05, Vec<D>(-up), point, 1e-6);
  check_contact(collision::contact(at(slab, Vec<D>::Zero()), at(ball, centre)), -0.05, up, point, 1e-6);
}

TEMPLATE_TEST_CASE_SIG("contact: an ellipsoid's tip in a block's face, and a tilted one on a face", "[collision]", ((int D), D),
                       2, 3) {
  // the tip is more curved than the overlap is deep: the depth is the tip's below the face
  const geometry::Shape<D> e = geometry::Ellipsoid<D>{along<D>(0.4, 1, 0.3)}, slab = geometry::Block<D>{along<D>(2, 0.5, 2)};
  const Vec<D> up = Vec<D>::UnitY();
  check_contact(collision::contact(at(e, Vec<D>(1.45 * up)), at(slab, Vec<D>::Zero())), -0.05, Vec<D>(-up), Vec<D>(0.475 * up),
                1e-7);
  // tilted by θ above the face: the gap is its height less its half-width along the normal
  const double a = 1, b = 0.4, theta = 0.3, y = 0.95;
  const geometry::Shape<D> flat = geometry::Ellipsoid<D>{along<D>(a, b, 0.5)};
  rigid::Orientation<D> q;
  if constexpr (D == 2) q = rigid::Orientation<2>(theta);
  else q = rigid::Orientation<3>(Eigen::Quaterniond(Eigen::AngleAxisd(theta, Vec<3>::UnitZ())));
  const double half_width = std::sqrt(a * a * std::sin(theta) * std::sin(theta) + b * b * std::cos(theta) * std::cos(theta));
  const auto c = collision::contact(at(flat, Vec<D>(y * up), q), at(slab, Vec<D>::Zero()));
  CHECK(c.gap == Approx(y - 0.5 - half_width).margin(1e-7));
  CHECK((c.normal + up).norm() < 1e-6);
}

TEMPLATE_TEST_CASE_SIG("contact: bodies on a wall, by their support points", "[collision]", ((int D), D), 2, 3) {
  SECTION("a tilted ellipsoid: the gap is its height above the wall less its half-width along the normal") {
    const double a = 1, b = 0.4, theta = 0.3, y = 0.35;
    const geometry::Shape<D> e = geometry::Ellipsoid<D>{along<D>(a, b, 0.5)};
    rigid::Orientation<D> q;
    if constexpr (D == 2) q = rigid::Orientation<2>(theta);
    else q = rigid::Orientation<3>(Eigen::Quaterniond(Eigen::AngleAxisd(theta, Vec<3>::UnitZ())));
    const auto c = collision::wall_contact(at(e, Vec<D>(y * Vec<D>::UnitY()), q), 1, 0, 0.0);
    const double half_width = std::sqrt(a * a * std::sin(theta) * std::sin(theta) + b * b * std::cos(theta) * std::cos(theta));
    CHECK(c.gap == Approx(y - half_width).margin(1e-14));
    CHECK(c.normal == Vec<D>(-Vec<D>::UnitY()));
    CHECK(c.point[1] == Approx(c.gap / 2).margin(1e-14));
    // the support point before the shift lies on the surface
    const Vec<D> support = Vec<D>(c.point + c.gap / 2 * Vec<D>::UnitY());
    CHECK(at(e, Vec<D>(y * Vec<D>::UnitY()), q).signed_distance(support) == Approx(0).margin(1e-12));
  }
  SECTION("a block face-down touches at its face's centre; vertex-down at its vertex") {
    const geometry::Shape<D> cube = geometry::Block<D>{Vec<D>::Constant(0.5)};
    const Vec<D> centre = along<D>(0.1, 1.45, 0.3);
    check_contact(collision::wall_contact(at(cube, centre), 1, 1, 2.0), 0.05, Vec<D>::UnitY(),
                  Vec<D>(centre + 0.525 * Vec<D>::UnitY()), 1e-14);
    const double vertex = 0.5 * std::sqrt(double(D));
    const auto c = collision::wall_contact(at(cube, centre, vertex_down<D>()), 1, 0, 0.0);
    CHECK(c.gap == Approx(1.45 - vertex).margin(1e-12));
    CHECK((c.point - Vec<D>(centre - (vertex + c.gap / 2) * Vec<D>::UnitY())).norm() < 1e-12);
  }
}

TEMPLATE_TEST_CASE_SIG("contact: distance grids, by the surface search, to the sampling's accuracy", "[collision]", ((int D), D),
                       2, 3) {
  // an ellipsoid sampled on nodes a spacing h apart: its surface is the ellipsoid's to O(h²)
  const geometry::Ellipsoid<D> ellipsoid{along<D>(1, 0.5, 0.5)};
  const double h = D == 2 ? 0.02 : 0.05;
  std::array<int, D> nodes;
  for (int d = 0; d < D; ++d) nodes[std::size_t(d)] = int(std::lround(2 * (ellipsoid.semi_axes[d] + 0.2) / h)) + 1;
  const geometry::Shape<D> grid =
      geometry::DistanceGrid<D>::sampled([&](const Vec<D>& x) { return ellipsoid.signed_distance(x); },
                                         Vec<D>(-(ellipsoid.semi_axes + Vec<D>::Constant(0.2))), h, nodes);
  const double tolerance = D == 2 ? 2e-3 : 1e-2;
  // on a wall, tilted: the ellipsoid's support point
  const rigid::Orientation<D> q = vertex_down<D>();
  const auto exact = collision::wall_contact(at(geometry::Shape<D>(ellipsoid), Vec<D>(Vec<D>::UnitY()), q), 1, 0, 0.0);
  const auto sampled = collision::wall_contact(at(grid, Vec<D>(Vec<D>::UnitY()), q), 1, 0, 0.0);
  CHECK(sampled.gap == Approx(exact.gap).margin(tolerance));
  CHECK((sampled.point - exact.point).norm() < 20 * tolerance);
  // two of them tip to tip
  const auto c = collision::contact(at(grid, Vec<D>::Zero()), at(grid, Vec<D>(1.95 * Vec<D>::UnitX())));
  check_contact(c, -0.05, Vec<D>(Vec<D>::UnitX()), Vec<D>(0.975 * Vec<D>::UnitX()), tolerance);
  // and a tip in a block's face
  const geometry::Shape<D> slab = geometry::Block<D>{along<D>(0.5, 2, 2)};
  check_contact(collision::contact(at(grid, Vec<D>::Zero()), at(slab, Vec<D>(1.45 * Vec<D>::UnitX()))), -0.05,
                Vec<D>(Vec<D>::UnitX()), Vec<D>(0.975 * Vec<D>::UnitX()), tolerance);
}

TEMPLATE_TEST_CASE_SIG("cell list: the same pairs as all pairs, each once", "[collision]", ((int D), D), 2, 3) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec<D>> x(2000);
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (int d = 0; d < D; ++d) x[i][d] = 10 * u(rng);
    r[i] = 0.05 + 0.2 * u(rng);
  }
  std::vector<std::pair<int, int>> found, expected;
  collision::CellList<D>().pairs(x, r, 0.1, found);
  for (int i = 0; i < int(x.size()); ++i)
    for (int j = i + 1; j < int(x.size()); ++j)
      if ((x[std::size_t(i)] - x[std::size_t(j)]).norm() < r[std::size_t(i)] + r[std::size_t(j)] + 0.1)
        expected.emplace_back(i, j);
  std::sort(found.begin(), found.end());
  REQUIRE(!expected.empty());
  CHECK(found == expected);
}
