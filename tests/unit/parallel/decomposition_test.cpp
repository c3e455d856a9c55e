// The flow on two boxes (two threads, tests/unit/parallel/two_boxes.hpp) against the flow on
// one: the same fields to round-off, so every kernel works on the local box it is given and
// the decomposition's calls carry everything that crosses between boxes.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <thread>
#include <vector>

#include "dfsi/dfsi.hpp"
#include "unit/parallel/two_boxes.hpp"

using namespace dfsi;

namespace {

// Velocity components and pressure in global-box order, after `steps` steps of size dt.
template <int dim>
using Snapshot = std::array<std::vector<double>, dim + 1>;

template <int dim, class Flow>
void record(const Flow& flow, Snapshot<dim>& out) {
  const Box<dim>& global = flow.decomposition().global_box();
  for (auto& v : out) v.resize(global.count());
  for_each_cell(flow.decomposition().local_box(), [&](int i, int j, int k) {
    for (int c = 0; c < dim; ++c) out[c][global.index(i, j, k)] = flow.velocity(c)(i, j, k);
    out[dim][global.index(i, j, k)] = flow.pressure()(i, j, k);
  });
}

template <int dim>
struct Case {
  grid::Grid<dim> grid;
  grid::BoundaryConditions<dim> bcs;
  double viscosity;
  std::function<Vec<dim>(const Vec<dim>&)> initial;
  int steps;
  double dt;
};

template <int dim, class Flow>
void advance(Flow& flow, const Case<dim>& c) {
  flow.set_initial(c.initial);
  for (int n = 0; n < c.steps; ++n) flow.step(n == 1 ? 0.7 * c.dt : c.dt);  // a variable step too
}

template <int dim>
Snapshot<dim> one_box(const Case<dim>& c) {
  flow::FractionalStep<dim> flow(c.grid, c.bcs, c.viscosity);
  advance(flow, c);
  Snapshot<dim> out;
  record<dim>(flow, out);
  return out;
}

template <int dim>
Snapshot<dim> two_boxes(const Case<dim>& c, int axis) {
  using Flow = flow::FractionalStep<dim, linalg::Fft, double, test_support::TwoBoxes<dim>>;
  test_support::Rendezvous shared;
  Snapshot<dim> out;
  for (auto& v : out) v.resize(c.grid.box().count());
  auto rank = [&](int r) {
    Flow flow(c.grid, c.bcs, c.viscosity, test_support::TwoBoxes<dim>(c.grid, axis, r, shared));
    CHECK(flow.decomposition().local_box().size(axis) == c.grid.cells(axis) / 2);
    advance(flow, c);
    record<dim>(flow, out);  // the two ranks write disjoint cells
  };
  std::thread other(rank, 1);
  rank(0);
  other.join();
  return out;
}

// The largest difference between the runs relative to the largest value, per field.
template <int dim>
double largest_difference(const Snapshot<dim>& a, const Snapshot<dim>& b) {
  double worst = 0;
  for (int f = 0; f <= dim; ++f) {
    double scale = 0, difference = 0;
    for (std::size_t m = 0; m < a[f].size(); ++m) {
      scale = std::max(scale, std::abs(a[f][m]));
      difference = std::max(difference, std::abs(a[f][m] - b[f][m]));
    }
    worst = std::max(worst, difference / scale);
  }
  return worst;
}

template <int dim>
void check_same(const Case<dim>& c, int axis) {
  const Snapshot<dim> one = one_box(c), two = two_boxes(c, axis);
  const double difference = largest_difference<dim>(one, two);
  INFO("split across axis " << axis << ": largest relative difference " << difference);
  CHECK(difference <= 1e-13);
  WARN("two boxes against one, split across axis " << axis << ": largest relative difference " << difference);
}

}  // namespace

TEST_CASE("Decomposition: the cavity on two boxes is the cavity on one", "[parallel]") {
  Case<2> c{grid::Grid<2>({24, 20}, Vec<2>(0, 0), Vec<2>(1, 1)), {}, 0.01, [](const Vec<2>&) { return Vec<2>(0, 0); }, 12, 0.02};
  c.bcs.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(1, 0)));
  check_same(c, 0);  // the lid is cut in two
  check_same(c, 1);  // the lid is one box's
}

TEST_CASE("Decomposition: a channel with its inflow and outflow prescribed, both cut in two", "[parallel]") {
  const auto parabola = [](const Vec<2>& x, double) { return Vec<2>(4 * x[1] * (1 - x[1]), 0); };
  Case<2> c{grid::Grid<2>({32, 16}, Vec<2>(0, 0), Vec<2>(2, 1)),
            {},
            0.02,
            [](const Vec<2>& x) { return Vec<2>(0.5 + 0.2 * std::sin(M_PI * x[0]), 0); },
            12,
            0.02};
  c.bcs.set(0, 0, grid::BoundaryCondition<2>::dirichlet(parabola));
  c.bcs.set(0, 1, grid::BoundaryCondition<2>::dirichlet(parabola));
  check_same(c, 1);
}

TEST_CASE("Decomposition: a periodic flow split across its periodic axis", "[parallel]") {
  // a channel periodic in x from a perturbed start: the ghosts wrap from one box to the other
  Case<2> c{grid::Grid<2>({32, 16}, Vec<2>(0, 0), Vec<2>(2, 1)),
            {},
            0.02,
            [](const Vec<2>& x) {
              return Vec<2>(std::sin(M_PI * x[1]) * (1 + 0.3 * std::cos(M_PI * x[0])),
                            0.2 * std::sin(M_PI * x[0]) * std::sin(M_PI * x[1]));
            },
            12,
            0.02};
  c.bcs.set_axis(0, grid::BoundaryCondition<2>::periodic());
  check_same(c, 0);
}

TEST_CASE("Decomposition: a 3D cavity on two boxes is the cavity on one", "[parallel]") {
  Case<3> c{grid::Grid<3>({12, 12, 12}, Vec<3>(0, 0, 0), Vec<3>(1, 1, 1)),
            {},
            0.01,
            [](const Vec<3>&) { return Vec<3>(0, 0, 0); },
            5,
            0.03};
  c.bcs.set(1, 1, grid::BoundaryCondition<3>::moving_wall(Vec<3>(1, 0, 0.5)));
  check_same(c, 2);
}

TEST_CASE("Decomposition: what needs the whole box on one rank says so", "[parallel]") {
  test_support::Rendezvous shared;
  grid::Grid<2> g({16, 16}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bcs;
  bcs.set(0, 0, grid::BoundaryCondition<2>::moving_wall(Vec<2>(0, 1)));
  bcs.set(0, 1, grid::BoundaryCondition<2>::convective_outflow());
  using Flow = flow::FractionalStep<2, linalg::Fft, double, test_support::TwoBoxes<2>>;
  CHECK_THROWS_WITH(Flow(g, bcs, 0.01, test_support::TwoBoxes<2>(g, 1, 0, shared)), Catch::Contains("convective outflow"));
}
