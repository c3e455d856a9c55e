// Circular Couette flow around a rotating cylinder with the sharp-interface method: an exact
// steady Navier–Stokes solution, u_θ = A r + B/r with u_θ(r1) = ω r1 on the cylinder and the
// exact values on the box's walls. The velocity error in the fluid must fall at second order,
// and the torque from the surface tractions approach the exact one.
#include <catch2/catch.hpp>

#include "dfsi/dfsi.hpp"
#include "dfsi/sim/ghost_fluid.hpp"
#include "support/study.hpp"

namespace {

using namespace dfsi;
constexpr double r1 = 0.5, r2 = 2.0, omega = 1.0, nu = 0.1;
constexpr double A = -omega * r1 * r1 / (r2 * r2 - r1 * r1), B = omega * r1 * r1 * r2 * r2 / (r2 * r2 - r1 * r1);

Vec<2> couette(const Vec<2>& x) {
  const double r = x.norm(), ut = A * r + B / r;
  return Vec<2>(-ut * x[1] / r, ut * x[0] / r);
}

struct Result {
  double linf = 0, l2 = 0, torque_error = 0;
  int rows = 0, iterations = 0;
};

Result run(int n, bool hybridised, double end_time) {
  grid::Grid<2> g({n, n}, Vec<2>(-1, -1), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;
  const auto exact = grid::BoundaryCondition<2>::dirichlet([](const Vec<2>& x, double) { return couette(x); });
  bc.set_axis(0, exact).set_axis(1, exact);
  flow::FractionalStep<2> flow(g, bc, nu);
  rigid::State<2> s;
  s.angular_velocity[0] = omega;
  std::vector<particles::Particle<2>> cylinder;
  cylinder.emplace_back(0, geometry::Sphere<2>{r1}, 1.0, s, particles::Motion::Fixed);
  typename sim::GhostFluid<2>::Options options;
  options.hybridised = hybridised;
  sim::GhostFluid<2> sharp(g, options);
  sharp.update(cylinder);
  flow.embed(&sharp);
  flow.set_initial([](const Vec<2>& x) { return x.norm() > r1 ? couette(x) : Vec<2>(0, 0); });
  const double dt = 0.5 * g.spacing(0);
  Result res;
  while (flow.time() < end_time - 1e-12) {
    flow.step(dt);
    sharp.accept();
    res.iterations = std::max(res.iterations, sharp.last_iterations());
  }
  double sum = 0;
  int count = 0;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    if (sharp.node(i, j, k) != sim::Node::Fluid && sharp.node(i, j, k) != sim::Node::Hybrid) return;
    const Vec<2> u(flow.velocity(0)(i, j, k), flow.velocity(1)(i, j, k));
    const double e = (u - couette(g.cell_centre(i, j, k))).norm();
    res.linf = std::max(res.linf, e);
    sum += e * e;
    ++count;
  });
  res.l2 = std::sqrt(sum / count);
  // the shear stress μ r d(u_θ/r)/dr = −2μB/r² on the cylinder: a torque −4π μ B per unit length
  const double torque = sharp.surface_loads(cylinder, flow.velocity(), flow.pressure(), nu)[0].torque()[0];
  res.torque_error = std::abs(torque / (-4 * M_PI * nu * B) - 1);
  res.rows = int(sharp.rows().size());
  return res;
}

}  // namespace

TEST_CASE("SIM: circular Couette flow around a rotating cylinder converges at second order", "[convergence][sim]") {
  io::CsvWriter csv(io::results_dir() / "sim_couette.csv",
                    {"hybridised", "n", "h", "u_linf", "u_l2", "torque_error", "rows", "max_iterations"});
  for (bool hybridised : {false, true}) {
    std::vector<double> hs, linf, l2, torque;
    for (int n : {16, 32, 64, 128}) {
      const Result r = run(n, hybridised, 3.0);
      csv.row({double(hybridised), double(n), 2.0 / n, r.linf, r.l2, r.torque_error, double(r.rows), double(r.iterations)});
      fmt::print(
          "SIM Couette ({}), n = {}: |e|inf = {:.3e}, |e|2 = {:.3e}, torque error {:.2e}, {} rows, {} BiCGSTAB "
          "iterations at most\n",
          hybridised ? "hybrid" : "fresh only", n, r.linf, r.l2, r.torque_error, r.rows, r.iterations);
      torque.push_back(r.torque_error);
      hs.push_back(2.0 / n);
      linf.push_back(r.linf);
      l2.push_back(r.l2);
    }
    const double order_inf = test::observed_order(hs, linf), order_2 = test::observed_order(hs, l2);
    fmt::print("SIM Couette ({}): observed order Linf {:.2f}, L2 {:.2f}\n", hybridised ? "hybrid" : "fresh only", order_inf,
               order_2);
    CHECK(order_inf > 1.8);
    CHECK(order_2 > 1.8);
    const double order_torque = test::observed_order(hs, torque);
    fmt::print("SIM Couette ({}): torque error order {:.2f}\n", hybridised ? "hybrid" : "fresh only", order_torque);
    CHECK(torque.back() < 0.01);  // the wall shear from the Dirichlet fit: measured 2.8e-3 / 4.2e-3 at n = 128
    CHECK(order_torque > 1.7);    // measured 1.86 / 1.90
  }
}
