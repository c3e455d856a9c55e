// The sharp-interface building blocks: node classification (Table 3-1) and the least-squares
// ghost extrapolation (section 3.1.4.2) on a circle and a sphere.
#include <algorithm>
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include "dfsi/geometry/block.hpp"
#include "dfsi/geometry/ellipsoid.hpp"
#include "dfsi/geometry/sphere.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/linalg/fft.hpp"
#include "dfsi/sim/conditioned_fit.hpp"
#include "dfsi/sim/least_squares.hpp"
#include "dfsi/sim/node_map.hpp"
#include "dfsi/sim/nodes.hpp"
#include "dfsi/sim/sharp_interface.hpp"

using namespace dfsi;

namespace {

template <int dim>
struct Field {
  std::function<double(const Vec<dim>&)> value;
  std::function<Vec<dim>(const Vec<dim>&)> gradient;
  std::function<double(const Vec<dim>&)> laplacian;
};

template <int dim>
Field<dim> quadratic() {
  return {[](const Vec<dim>& x) {
            double q = 0.3 + 0.7 * x[0] - 1.1 * x[1] + 0.9 * x[0] * x[0] - 0.4 * x[0] * x[1] + 1.3 * x[1] * x[1];
            if constexpr (dim == 3) q += 0.5 * x[2] - 0.8 * x[2] * x[2] + 0.6 * x[1] * x[2];
            return q;
          },
          [](const Vec<dim>& x) {
            Vec<dim> g;
            g[0] = 0.7 + 1.8 * x[0] - 0.4 * x[1];
            g[1] = -1.1 - 0.4 * x[0] + 2.6 * x[1];
            if constexpr (dim == 3) {
              g[1] += 0.6 * x[2];
              g[2] = 0.5 - 1.6 * x[2] + 0.6 * x[1];
            }
            return g;
          },
          [](const Vec<dim>&) { return dim == 2 ? 4.4 : 2.8; }};
}

template <int dim>
Field<dim> linear() {
  return {[](const Vec<dim>& x) { return 0.3 + 0.7 * x[0] - 1.1 * x[1] + (dim == 3 ? 0.5 * x[dim - 1] : 0.0); },
          [](const Vec<dim>&) {
            Vec<dim> g;
            g[0] = 0.7;
            g[1] = -1.1;
            if constexpr (dim == 3) g[2] = 0.5;
            return g;
          },
          [](const Vec<dim>&) { return 0.0; }};
}

template <int dim>
Field<dim> smooth() {
  return {[](const Vec<dim>& x) {
            return std::sin(2 * x[0] + 1) * std::cos(3 * x[1] - 0.5) * (dim == 3 ? std::cos(x[dim - 1]) : 1.0);
          },
          [](const Vec<dim>& x) {
            const double z = dim == 3 ? std::cos(x[dim - 1]) : 1.0;
            Vec<dim> g;
            g[0] = 2 * std::cos(2 * x[0] + 1) * std::cos(3 * x[1] - 0.5) * z;
            g[1] = -3 * std::sin(2 * x[0] + 1) * std::sin(3 * x[1] - 0.5) * z;
            if constexpr (dim == 3) g[2] = -std::sin(2 * x[0] + 1) * std::cos(3 * x[1] - 0.5) * std::sin(x[2]);
            return g;
          },
          [](const Vec<dim>& x) {
            return -(dim == 2 ? 13.0 : 14.0) * std::sin(2 * x[0] + 1) * std::cos(3 * x[1] - 0.5) *
                   (dim == 3 ? std::cos(x[dim - 1]) : 1.0);
          }};
}

// The largest error of the extrapolated value over all ghost nodes of a ball of radius 0.5 at
// an off-grid centre, on a grid of spacing h; and, if asked, of the fit's Laplacian at the
// ghosts' closest surface points (the wall's viscous term of the pressure condition (3-11)).
template <int dim>
double ghost_error(const Field<dim>& f, sim::Condition condition, int degree, double h, int* ghosts = nullptr,
                   double* laplacian_error = nullptr) {
  const int n = int(std::lround(2 / h));
  std::array<int, dim> cells;
  cells.fill(n);
  grid::Grid<dim> g(cells, Vec<dim>::Constant(-1), Vec<dim>::Constant(1));
  geometry::Sphere<dim> ball{0.5};
  rigid::State<dim> s;
  for (int d = 0; d < dim; ++d) s.position[d] = 0.031 * (d + 1) - 0.02;
  sim::LeastSquares<dim> ls({degree, 3.0}, h);
  auto level = [&](int i, int j, int k) { return sim::level(ball, s, g.cell_centre(i, j, k)); };
  std::vector<Vec<dim>> cloud;
  std::vector<double> w;
  double worst = 0;
  int count = 0;
  const Box<dim> box = grid::cells_near(g, s.position, Vec<dim>(Vec<dim>::Constant(0.5)), 4 * h);
  for_each_cell(box, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    bool fluid_neighbour = false;
    for (int d = 0; d < dim; ++d)
      for (int side : {-1, 1}) {
        int nb[3] = {i, j, k};
        nb[d] += side;
        fluid_neighbour = fluid_neighbour || level(nb[0], nb[1], nb[2]) > 0;
      }
    (void)idx;
    const double psi = level(i, j, k);
    if (sim::classify(psi, psi, fluid_neighbour, 0.0) != sim::Node::Ghost) return;
    ++count;
    const Vec<dim> x = g.cell_centre(i, j, k);
    const auto b = sim::surface_point(ball, s, x, h);
    cloud.clear();
    const Box<dim> around = grid::cells_near(g, b.point, Vec<dim>(Vec<dim>::Zero()), ls.radius());
    for_each_cell(around, [&](int a, int c, int e) {
      const Vec<dim> y = g.cell_centre(a, c, e);
      if (level(a, c, e) > 0 && (y - b.point).norm() < ls.radius()) cloud.push_back(y);
    });
    const double wb = ls.weights(x, b, condition, cloud, w);
    double value = wb * (condition == sim::Condition::Dirichlet ? f.value(b.point) : f.gradient(b.point).dot(b.normal));
    for (std::size_t m = 0; m < cloud.size(); ++m) value += w[m] * f.value(cloud[m]);
    worst = std::max(worst, std::abs(value - f.value(x)));
    if (laplacian_error) {
      double laplacian = ls.laplacian_weights(w) * f.value(b.point);
      for (std::size_t m = 0; m < cloud.size(); ++m) laplacian += w[m] * f.value(cloud[m]);
      *laplacian_error = std::max(*laplacian_error, std::abs(laplacian - f.laplacian(b.point)));
    }
  });
  if (ghosts) *ghosts = count;
  return worst;
}

template <int dim>
void check_exact() {
  for (auto condition : {sim::Condition::Dirichlet, sim::Condition::Neumann}) {
    INFO("dim " << dim << (condition == sim::Condition::Dirichlet ? " Dirichlet" : " Neumann"));
    int ghosts = 0;
    CHECK(ghost_error<dim>(linear<dim>(), condition, 1, 1.0 / 16, &ghosts) < 1e-11);
    CHECK(ghosts > (dim == 2 ? 40 : 400));
    CHECK(ghost_error<dim>(quadratic<dim>(), condition, 2, 1.0 / 16) < 1e-11);
    CHECK(ghost_error<dim>(quadratic<dim>(), condition, 1, 1.0 / 16) > 1e-4);  // a linear basis cannot
  }
}

// The slope of log(error) against log(h), by least squares over the grids (the largest error
// over the ghost nodes jumps with their placement, so two grids alone are noisy).
template <int dim>
void check_order(sim::Condition condition, int degree, std::vector<double> spacings, double expected) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::vector<double> errors;
  for (double h : spacings) {
    const double e = ghost_error<dim>(smooth<dim>(), condition, degree, h);
    errors.push_back(e);
    sx += std::log(h), sy += std::log(e), sxx += std::log(h) * std::log(h), sxy += std::log(h) * std::log(e);
  }
  const double n = double(spacings.size()), order = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  INFO("dim " << dim << " degree " << degree << " condition " << int(condition) << " order " << order << " errors " << errors[0]
              << " ... " << errors.back());
  CHECK(order > expected);
}

}  // namespace

TEST_CASE("Ghost extrapolation reproduces linear and quadratic fields for Dirichlet and Neumann data", "[sim]") {
  check_exact<2>();
  check_exact<3>();
}

TEST_CASE("Ghost extrapolation error shrinks at second order (linear basis) and third (quadratic)", "[sim]") {
  for (auto condition : {sim::Condition::Dirichlet, sim::Condition::Neumann}) {
    check_order<2>(condition, 1, {1.0 / 32, 1.0 / 64, 1.0 / 128}, 1.9);  // measured 1.97–2.01
    check_order<2>(condition, 2, {1.0 / 32, 1.0 / 64, 1.0 / 128}, 2.6);  // 2.79–2.87
    check_order<3>(condition, 1, {1.0 / 16, 1.0 / 32}, 1.8);             // 1.84–2.01
    check_order<3>(condition, 2, {1.0 / 16, 1.0 / 32}, 2.4);             // 2.59–2.66
  }
}

// The Laplacian of the quadratic Dirichlet fit, which the wall pressure condition (3-11) reads:
// exact on quadratic fields, first order on smooth ones (a second derivative of a quadratic fit).
TEST_CASE("The Dirichlet fit's wall Laplacian is exact on quadratics and converges on smooth fields", "[sim]") {
  double exact2 = 0, exact3 = 0;
  ghost_error<2>(quadratic<2>(), sim::Condition::Dirichlet, 2, 1.0 / 16, nullptr, &exact2);
  ghost_error<3>(quadratic<3>(), sim::Condition::Dirichlet, 2, 1.0 / 16, nullptr, &exact3);
  CHECK(exact2 < 1e-8);
  CHECK(exact3 < 1e-8);
  std::vector<double> errors;
  for (double h : {1.0 / 32, 1.0 / 64, 1.0 / 128}) {
    errors.push_back(0);
    ghost_error<2>(smooth<2>(), sim::Condition::Dirichlet, 2, h, nullptr, &errors.back());
  }
  INFO("wall Laplacian errors " << errors[0] << " " << errors[1] << " " << errors[2] << " (|∇²u| ≤ 13)");
  CHECK(std::log2(errors[0] / errors[2]) / 2 > 0.8);
  CHECK(errors[2] < 0.5);
}

TEST_CASE("Node classification follows Table 3-1, with the hybrid band and fresh nodes", "[sim]") {
  const double h = 0.1, threshold = sim::hybrid_threshold(true, h);
  CHECK(threshold == Approx(std::sqrt(2.0) * h));
  CHECK(sim::hybrid_threshold(false, h) == 0);
  CHECK(sim::classify(0.2, 0.2, true, threshold) == sim::Node::Fluid);
  CHECK(sim::classify(0.1, 0.1, true, threshold) == sim::Node::Hybrid);
  CHECK(sim::classify(0.1, 0.1, true, 0.0) == sim::Node::Fluid);  // without hybridisation
  CHECK(sim::classify(0.05, -0.02, true, threshold) == sim::Node::Fresh);
  CHECK(sim::classify(0.05, -0.02, true, 0.0) == sim::Node::Fresh);
  CHECK(sim::classify(-0.05, -0.05, true, threshold) == sim::Node::Ghost);
  CHECK(sim::classify(0.0, 0.1, true, threshold) == sim::Node::Ghost);  // on the surface: the body's
  CHECK(sim::classify(-0.3, -0.3, false, threshold) == sim::Node::Solid);
  CHECK(sim::blending(sim::Node::Fluid, 0.2, threshold) == 0);
  CHECK(sim::blending(sim::Node::Hybrid, threshold / 2, threshold) == Approx(0.5));
  CHECK(sim::blending(sim::Node::Hybrid, threshold, threshold) == 0);
  CHECK(sim::blending(sim::Node::Fresh, 0.05, threshold) == 1);
  CHECK(sim::blending(sim::Node::Ghost, -0.05, threshold) == 1);
}

// Where a contact opens, the nodes that were the contact's a step ago are fresh, a column of
// them between the surfaces: no cloud reads them for that step (their values would be
// extrapolated from each other alone), and from the next accepted step on they are fluid again.
TEST_CASE("SIM nodes: where a contact opens, no cloud reads the contact's nodes of the step before", "[sim]") {
  const double h = 0.1;
  const grid::Grid<2> g({40, 20}, Vec<2>(0, 0), Vec<2>(4, 2));
  std::vector<particles::Particle<2>> bodies;
  for (int b = 0; b < 2; ++b) bodies.emplace_back(b, geometry::Sphere<2>{0.5}, 1.0, rigid::State<2>{}, particles::Motion::Fixed);
  auto placed_apart = [&](double gap) {
    std::vector<rigid::State<2>> placement(2);
    placement[0].position = Vec<2>(1.5, 1);
    placement[1].position = Vec<2>(2.5 + gap, 1);
    return placement;
  };
  sim::NodeMap<2> nodes(g);
  const double band = 4 * h, threshold = sim::hybrid_threshold(true, h);
  nodes.place(bodies, placed_apart(0), band, threshold);
  std::vector<std::ptrdiff_t> contact;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    if (nodes.in_contact(nodes.index(i, j, k))) contact.push_back(nodes.index(i, j, k));
  });
  REQUIRE(!contact.empty());
  nodes.accept();
  nodes.place(bodies, placed_apart(2 * h), band, threshold);
  std::vector<std::ptrdiff_t> cells;
  std::vector<Vec<2>> points;
  auto reads_the_contact = [&] {
    int read = 0;
    nodes.fluid_cloud(Vec<2>(2, 1), 3 * h, -1, cells, points);
    for (std::ptrdiff_t m : contact) read += int(std::count(cells.begin(), cells.end(), m));
    return read;
  };
  int fresh = 0;
  for (std::ptrdiff_t m : contact) fresh += nodes.node(m) == sim::Node::Fresh;
  CHECK(fresh > 0);  // the contact has opened: its nodes are in the fluid now
  CHECK(reads_the_contact() == 0);
  CHECK(!cells.empty());  // the fluid around the gap is still read
  nodes.accept();
  nodes.place(bodies, placed_apart(2 * h), band, threshold);
  CHECK(reads_the_contact() == fresh);
}

TEST_CASE("Ghost extrapolation refuses a cloud that cannot determine it", "[sim]") {
  sim::LeastSquares<2> ls({2, 3.0}, 0.1);
  sim::SurfacePoint<2> b;
  b.normal = Vec<2>(1, 0);
  std::vector<Vec<2>> cloud{Vec<2>(0.1, 0), Vec<2>(0.2, 0), Vec<2>(0.1, 0.1)};
  std::vector<double> w;
  CHECK_THROWS_WITH(ls.weights(Vec<2>(-0.05, 0), b, sim::Condition::Dirichlet, cloud, w), Catch::Contains("too close"));
  CHECK_FALSE(ls.fit(b, sim::Condition::Neumann, cloud));
  cloud = {Vec<2>(0.1, 0), Vec<2>(0.2, 0), Vec<2>(0.15, 0), Vec<2>(0.25, 0), Vec<2>(0.05, 0)};  // collinear
  CHECK_THROWS_WITH(ls.weights(Vec<2>(-0.05, 0), b, sim::Condition::Dirichlet, cloud, w), Catch::Contains("singular"));
  CHECK_FALSE(ls.fit(b, sim::Condition::Neumann, cloud));
  CHECK_THROWS_WITH(sim::LeastSquares<2>({3, 3.0}, 0.1), Catch::Contains("degree 1 or 2"));
}

// A cloud in a gap of a cell between bodies: one column of fluid nodes does not determine the
// quadratic, a column whose nodes are staggered by a hundredth of a cell determines it only with
// an amplification far past the limit; both fall back to the linear fit, which reproduces a
// linear field. A full half-plane of nodes keeps the quadratic, one node has no fit, and a cloud
// that determines the quadratic exactly falls back too.
TEST_CASE("Ghost extrapolation falls back to the linear fit where the cloud leaves the quadratic ill-conditioned", "[sim]") {
  const double h = 0.1;
  sim::ConditionedFit<2> fits({2, 3.0}, h);
  sim::SurfacePoint<2> b;
  b.normal = Vec<2>(1, 0);
  const Vec<2> ghost(-0.5 * h, 0);
  const auto linear_field = [](const Vec<2>& x) { return 0.3 + 2 * x[0] - x[1]; };
  std::vector<Vec<2>> column, staggered, half_plane;
  for (int j = -2; j <= 2; ++j) {
    column.emplace_back(0.5 * h, j * h);
    staggered.emplace_back((0.5 + 0.01 * (j & 1)) * h, j * h);
    for (int i = 0; i < 3; ++i) half_plane.emplace_back((i + 0.5) * h, j * h);
  }
  std::vector<double> w;
  for (const auto* cloud : {&column, &staggered}) {
    sim::LeastSquares<2>* fit = fits.fit(b, sim::Condition::Dirichlet, *cloud, ghost);
    REQUIRE(fit != nullptr);
    CHECK(fit->basis() == 3);
    const double wb = fit->value_weights(ghost, w);
    double value = wb * linear_field(b.point);
    for (std::size_t j = 0; j < w.size(); ++j) value += w[j] * linear_field((*cloud)[j]);
    CHECK(value == Approx(linear_field(ghost)).epsilon(1e-10));
  }
  sim::LeastSquares<2> quadratic({2, 3.0}, h);
  REQUIRE(quadratic.fit(b, sim::Condition::Dirichlet, staggered));  // determined, but:
  quadratic.value_weights(ghost, w);
  double amplification = 0;
  for (double x : w) amplification += std::abs(x);
  CHECK(amplification > 100);
  sim::LeastSquares<2>* full = fits.fit(b, sim::Condition::Dirichlet, half_plane, ghost);
  REQUIRE(full != nullptr);
  CHECK(full->basis() == 6);
  CHECK(fits.fit(b, sim::Condition::Dirichlet, {Vec<2>(0.5 * h, 0)}, ghost) == nullptr);
  // five spread nodes determine the quadratic exactly: an interpolation, which the guard leaves
  // for the linear fit and which only an unguarded fit takes
  const std::vector<Vec<2>> exact = {Vec<2>(0.5 * h, 0), Vec<2>(1.5 * h, 0), Vec<2>(0.5 * h, h), Vec<2>(0.5 * h, -h),
                                     Vec<2>(1.5 * h, h)};
  REQUIRE(quadratic.fit(b, sim::Condition::Dirichlet, exact));
  REQUIRE(fits.fit(b, sim::Condition::Dirichlet, exact, ghost) != nullptr);
  CHECK(fits.fit(b, sim::Condition::Dirichlet, exact, ghost)->basis() == 3);
  sim::ConditionedFit<2> unguarded({2, 3.0, std::numeric_limits<double>::infinity()}, h);
  REQUIRE(unguarded.fit(b, sim::Condition::Dirichlet, exact, ghost) != nullptr);
  CHECK(unguarded.fit(b, sim::Condition::Dirichlet, exact, ghost)->basis() == 6);
  sim::ExtrapolationOptions bad;
  bad.amplification_limit = 1;
  CHECK_THROWS_WITH(sim::ConditionedFit<2>(bad, h), Catch::Contains("amplification limit"));
}

// The guard leaves a lone body alone: disks, ellipses and rectangles down to 2 cells across,
// spheres and blocks at 5, in five placements each, get the same rows with it as without it.
template <int dim, class Shape>
int rows_the_guard_changes(const Shape& shape, int cells) {
  std::array<int, dim> n;
  n.fill(cells);
  grid::Grid<dim> g(n, Vec<dim>::Zero(), Vec<dim>::Constant(2.0));
  int changed = 0;
  for (int shift = 0; shift < 5; ++shift) {
    rigid::State<dim> s;
    s.position = Vec<dim>::Constant(1.0 + 0.013 * shift);
    if constexpr (dim == 2) s.orientation = rigid::Orientation<2>(0.3 * shift);
    std::vector<particles::Particle<dim>> body;
    body.emplace_back(0, shape, 2.0, s, particles::Motion::Fixed);
    typename sim::GhostFluid<dim>::Options unguarded;
    unguarded.extrapolation.amplification_limit = std::numeric_limits<double>::infinity();
    sim::GhostFluid<dim> guarded(g), plain(g, unguarded);
    guarded.update(body);
    plain.update(body);
    REQUIRE(guarded.rows().size() == plain.rows().size());
    for (std::size_t r = 0; r < plain.rows().size(); ++r)
      changed += guarded.rows()[r].dirichlet_boundary != plain.rows()[r].dirichlet_boundary ||
                 guarded.rows()[r].neumann_boundary != plain.rows()[r].neumann_boundary;
  }
  return changed;
}

TEST_CASE("Ghost extrapolation: the conditioning guard leaves every row of a lone body alone", "[sim]") {
  for (int cells : {8, 16}) {
    INFO(cells << " cells on 2");
    CHECK(rows_the_guard_changes<2>(geometry::Sphere<2>{0.5}, cells) == 0);
    CHECK(rows_the_guard_changes<2>(geometry::Ellipsoid<2>{Vec<2>(0.5, 0.25)}, cells) == 0);
    CHECK(rows_the_guard_changes<2>(geometry::Block<2>{Vec<2>(0.5, 0.25)}, cells) == 0);
  }
  CHECK(rows_the_guard_changes<3>(geometry::Sphere<3>{0.5}, 10) == 0);
  CHECK(rows_the_guard_changes<3>(geometry::Block<3>{Vec<3>(0.5, 0.25, 0.3)}, 10) == 0);
}

// Surface loads from fields whose loads are known by the divergence theorem: p = g·x gives the
// pressure force −g V; u = (|x − c|² − r²) e, zero on the wall, gives the viscous force
// μ (2 dim + 2) V e. With g = 2 dim μ e the pair meets the wall-momentum condition (3-11) of a
// fixed wall, ∂p/∂n = μ ∇²u·n, so the wall pressure of its Neumann fit is exact too. What is
// left is the error of the surface quadrature.
template <int dim>
std::array<double, 2> load_errors(double h, sim::PressureGhost ghost) {
  const int n = int(std::lround(2 / h));
  std::array<int, dim> cells;
  cells.fill(n);
  grid::Grid<dim> g(cells, Vec<dim>::Constant(-1), Vec<dim>::Constant(1));
  rigid::State<dim> s;
  for (int d = 0; d < dim; ++d) s.position[d] = 0.031 * (d + 1) - 0.02;
  std::vector<particles::Particle<dim>> body;
  body.emplace_back(0, geometry::Sphere<dim>{0.5}, 1.0, s, particles::Motion::Fixed);
  typename sim::GhostFluid<dim>::Options options;
  options.pressure_ghost = ghost;
  sim::GhostFluid<dim> sharp(g, options);
  sharp.update(body);
  const double mu = 0.3;
  Vec<dim> e = Vec<dim>::Zero();
  e[0] = 0.6, e[1] = 0.8;
  const Vec<dim> gp = 2 * dim * mu * e;
  grid::VectorField<dim> u;
  for (int c = 0; c < dim; ++c) u[c] = grid::Field<dim>(g.box(), 2);
  grid::Field<dim> p(g.box(), 2);
  for_each_cell(g.box(), [&](int i, int j, int k) {
    const Vec<dim> x = g.cell_centre(i, j, k);
    p(i, j, k) = gp.dot(x);
    for (int c = 0; c < dim; ++c) u[c](i, j, k) = ((x - s.position).squaredNorm() - 0.25) * e[c];
  });
  const double volume = geometry::Sphere<dim>{0.5}.volume();
  const auto loads = sharp.surface_loads(body, u, p, mu, 1.0)[0];
  return {(loads.pressure_force + gp * volume).norm() / (gp.norm() * volume),
          (loads.viscous_force - mu * (2 * dim + 2) * volume * e).norm() / (mu * (2 * dim + 2) * volume)};
}

TEST_CASE("SIM surface loads: pressure and viscous forces converge to their volume integrals", "[sim]") {
  for (auto ghost : {sim::PressureGhost::WallMomentum, sim::PressureGhost::Extrapolated}) {
    INFO(sim::name(ghost) << " pressure ghost");
    const auto coarse = load_errors<2>(1.0 / 16, ghost), fine = load_errors<2>(1.0 / 32, ghost),
               finer = load_errors<2>(1.0 / 64, ghost);
    for (int part : {0, 1}) {
      INFO((part == 0 ? "pressure" : "viscous") << " errors " << coarse[part] << " " << fine[part] << " " << finer[part]);
      CHECK(coarse[part] < 1e-3);
      CHECK(finer[part] < 1e-3);
    }
    const auto sphere = load_errors<3>(1.0 / 16, ghost);
    INFO("sphere errors " << sphere[0] << " " << sphere[1]);
    CHECK(sphere[0] < 1e-3);
    CHECK(sphere[1] < 1e-3);
  }
}

namespace {
// Disks (radius, start) carried by a uniform stream U at its speed through a 4 × 2 box of 64 × 32
// cells under SIM, `steps` steps of 0.02: the fresh and unfitted rows met, the largest force, the
// largest departure from U off the solid nodes, and the node between the first two at the end.
struct Carried {
  int fresh = 0, unfitted = 0;
  double worst_force = 0, worst_departure = 0;
  sim::Node between = sim::Node::Fluid;
};
Carried carried_by_stream(const Vec<2>& U, const std::vector<std::pair<double, Vec<2>>>& disks, int steps) {
  grid::Grid<2> g({64, 32}, Vec<2>(0, 0), Vec<2>(4, 2));
  grid::BoundaryConditions<2> bc;
  const auto stream = grid::BoundaryCondition<2>::dirichlet([U](const Vec<2>&, double) { return U; });
  bc.set_axis(0, stream).set_axis(1, stream);
  flow::FractionalStep<2> flow(g, bc, 0.01);
  flow.set_initial([U](const Vec<2>&) { return U; });
  std::vector<particles::Particle<2>> bodies;
  for (const auto& [radius, start] : disks)
    bodies.emplace_back(int(bodies.size()), geometry::Sphere<2>{radius}, 1.0, [U, start = start](double t) {
      rigid::State<2> s;
      s.position = start + U * t;
      s.velocity = U;
      return s;
    });
  sim::SharpInterface<2> sharp(g, {});
  Carried c;
  for (int n = 0; n < steps; ++n) {
    sharp.step(flow, bodies, 0.02);
    for (const auto& r : sharp.ghost_fluid().rows()) {
      c.fresh += r.kind == sim::Node::Fresh;
      c.unfitted += !r.velocity_fitted;
    }
    for (const auto& l : sharp.loads()) c.worst_force = std::max(c.worst_force, l.force.norm());
  }
  for_each_cell(g.box(), [&](int i, int j, int k) {
    if (sharp.ghost_fluid().node(i, j, k) == sim::Node::Solid) return;
    c.worst_departure = std::max(c.worst_departure, (Vec<2>(flow.velocity(0)(i, j, k), flow.velocity(1)(i, j, k)) - U).norm());
  });
  if (bodies.size() > 1) {
    const Vec<2> mid = (bodies[0].state().position + bodies[1].state().position) / 2;
    c.between = sharp.ghost_fluid().node(int(mid[0] / g.spacing(0)), int(mid[1] / g.spacing(1)));
  }
  return c;
}
}  // namespace

// A body carried by a uniform stream at the stream's speed leaves it uniform, through fresh and
// hybrid nodes as it crosses the grid, and feels no force: the extrapolation reproduces
// constants, so what is left is the solvers' tolerance.
TEST_CASE("SIM: a body moving with a uniform stream feels no force and leaves the stream uniform", "[sim]") {
  const Carried c = carried_by_stream(Vec<2>(1, 0.5), {{0.4, Vec<2>(1, 0.8)}}, 40);
  CHECK(c.fresh > 10);  // the body crossed cells
  CHECK(c.unfitted == 0);
  CHECK(c.worst_departure < 1e-8);
  CHECK(c.worst_force < 1e-6);
}

// Bodies that touch or overlap (a collision law lets them) leave no fluid between them: the
// nodes within a cell of both surfaces are the contact's, in the nearer body, so no fluid row or
// cloud reads them; their rows take the wall's velocity and the cloud's mean pressure. Carried
// by a uniform stream, the pair leaves it uniform and feels no force, as one body does.
TEST_CASE("SIM: touching and overlapping bodies carried by a uniform stream leave it uniform", "[sim]") {
  for (const double gap : {0.03, 0.0, -0.05}) {
    INFO("gap " << gap);
    const Carried c = carried_by_stream(Vec<2>(1, 0.5), {{0.3, Vec<2>(0.8, 0.6)}, {0.3, Vec<2>(1.4 + gap, 0.7)}}, 20);
    CHECK(c.between != sim::Node::Fluid);  // the cells between the surfaces are not fluid
    CHECK(c.unfitted > 0);
    CHECK(c.worst_departure < 1e-8);
    CHECK(c.worst_force < 1e-6);
  }
}

TEST_CASE("SIM refuses a bad blend by name", "[sim]") {
  sim::GhostFluid<2>::Options bad;
  bad.hybrid_cells_a_step = -1;
  CHECK_THROWS_WITH(sim::GhostFluid<2>(grid::Grid<2>({64, 32}, Vec<2>(0, 0), Vec<2>(4, 2)), bad),
                    Catch::Contains("cells a step"));
}

// The replaced rows are solved by the capacitance matrix instead of BiCGSTAB: the same solution,
// for the momentum (Helmholtz, Dirichlet faces) and the singular pressure increment (every face
// Neumann, the defect spread over the fluid), for a fixed body and for a moving one, whose
// columns are kept and reused after it has moved; and with the columns from the FFT's Green's
// function, which is direct from the first solve.
TEST_CASE("SIM: the capacitance solve matches BiCGSTAB, for fixed and moving rows", "[sim]") {
  grid::Grid<2> g({48, 40}, Vec<2>(0, 0), Vec<2>(3, 2.5));
  using linalg::Side;
  for (auto motion : {particles::Motion::Fixed, particles::Motion::Free})
    for (bool singular : {false, true}) {
      INFO((motion == particles::Motion::Fixed ? "fixed, " : "moving, ") << (singular ? "pressure increment" : "momentum"));
      std::array<Side, 4> sides;
      sides.fill(singular ? Side::Neumann : Side::Dirichlet);
      const linalg::GridOperator<2> op(g, sides, singular ? 0.0 : 40.0, singular ? 1.0 : 0.01);
      typename linalg::Fft::solver<2, double> fft;
      fft.setup(op, FFTW_ESTIMATE);
      auto precondition = [&](const double* in, double* out) { fft.solve(in, out); };
      sim::GhostFluid<2>::Options iterate;
      iterate.solver.direct_max_rows = 0;
      sim::GhostFluid<2>::Options solved;
      solved.solver.green_columns = false;
      sim::GhostFluid<2> iterative(g, iterate), direct(g, solved), green(g);
      for (auto* sharp : {&iterative, &direct, &green}) sharp->set_fft_preconditioner(true);
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> value(-1, 1);
      std::vector<double> b(std::size_t(op.size()));
      for (double& v : b) v = value(rng);
      auto solve = [&](sim::GhostFluid<2>& sharp) {
        std::vector<double> rhs = b, x(b.size(), 0.0);
        if (singular) sharp.solve_increment(op, rhs.data(), x.data(), precondition);
        else sharp.solve_momentum(0, op, rhs.data(), x.data(), precondition);
        return x;
      };
      for (double shift : {0.0, 0.013, 0.041}) {  // the moving body a fraction of a cell on
        INFO("moved " << shift);
        rigid::State<2> s;
        s.position = Vec<2>(1.51 + (motion == particles::Motion::Fixed ? 0 : shift), 1.27);
        std::vector<particles::Particle<2>> body;
        body.emplace_back(0, geometry::Sphere<2>{0.4}, 1.0, s, motion);
        for (auto* sharp : {&iterative, &direct, &green}) sharp->update(body);
        const auto reference = solve(iterative);
        const int iterations = iterative.last_iterations();
        // the matrix is built once iterating has cost what building it does: soon on the first
        // placement and on each of a fixed body (its columns are not kept), at once or after a
        // solve when a moving body's columns are mostly kept
        int solves = 1;
        for (solve(direct); direct.last_iterations() > 1 && solves < 50; ++solves) solve(direct);
        INFO("solves until direct " << solves);
        CHECK(solves <= (shift == 0 || motion == particles::Motion::Fixed ? 40 : 2));
        const auto exact = solve(direct), again = solve(direct);
        const auto from_green = solve(green);
        double largest = 0, difference = 0, green_difference = 0;
        for (std::size_t m = 0; m < b.size(); ++m) {
          largest = std::max(largest, std::abs(reference[m]));
          difference = std::max(difference, std::abs(exact[m] - reference[m]));
          green_difference = std::max(green_difference, std::abs(from_green[m] - exact[m]));
        }
        INFO("BiCGSTAB iterations " << iterations << ", direct " << direct.last_iterations() << ", difference "
                                    << difference / largest << ", Green's columns' difference " << green_difference / largest);
        CHECK(iterations > 3);
        CHECK(direct.last_iterations() == 1);
        CHECK(green.last_iterations() == 1);
        CHECK(difference < 1e-6 * largest);
        CHECK(green_difference < 1e-9 * largest);
        CHECK(again == exact);
      }
    }
}
