// 2D Taylor–Green vortex, periodic, Re = 100: spatial order at fixed CFL on 32² … 256², and
// temporal order on a fixed grid with constant and with randomly varying steps.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dfsi/dfsi.hpp"
#include "dfsi/diagnostics/mass.hpp"
#include "support/study.hpp"

namespace {

using namespace dfsi;
constexpr double pi = M_PI, nu = 0.01;  // U = 1, L = 1: Re = 100

Vec<2> exact_u(const Vec<2>& x, double t) {
  const double f = std::exp(-2 * nu * t);
  return Vec<2>(-std::cos(x[0]) * std::sin(x[1]) * f, std::sin(x[0]) * std::cos(x[1]) * f);
}
double exact_p(const Vec<2>& x, double t) { return -0.25 * (std::cos(2 * x[0]) + std::cos(2 * x[1])) * std::exp(-4 * nu * t); }

using Solver = flow::FractionalStep<2>;

Solver make_solver(int n) {
  grid::Grid<2> g({n, n}, Vec<2>(0, 0), Vec<2>(2 * pi, 2 * pi));
  grid::BoundaryConditions<2> bc;
  bc.set_axis(0, grid::BoundaryCondition<2>::periodic()).set_axis(1, grid::BoundaryCondition<2>::periodic());
  Solver s(g, bc, nu);
  s.set_initial([](const Vec<2>& x) { return exact_u(x, 0); }, [](const Vec<2>& x) { return exact_p(x, 0); });
  return s;
}

double mean(const grid::Field<2>& f) {
  double m = 0;
  for_each_cell(f.box(), [&](int i, int j, int k) { m += f(i, j, k); });
  return m / double(f.box().count());
}

void run_steps(Solver& s, const std::vector<double>& steps) {
  for (double dt : steps) s.step(dt);
}

// Steps whose successive ratios are uniform in [0.7, 1.3] (reflected to stay near `base`),
// then scaled together to end exactly at T.
std::vector<double> random_steps(double base, double T, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ratio(0.7, 1.3);
  std::vector<double> steps;
  double dt = base, sum = 0;
  while (sum < T) {
    steps.push_back(dt);
    sum += dt;
    double r = ratio(rng);
    if ((dt * r > 1.6 * base) || (dt * r < 0.6 * base)) r = 1 / r;
    dt *= r;
  }
  for (double& s : steps) s *= T / sum;
  return steps;
}

}  // namespace

TEST_CASE("Taylor-Green 2D: velocity and pressure converge at second order in space", "[convergence][taylor-green]") {
  const double T = 1.0, cfl = 0.25;
  io::CsvWriter csv(io::results_dir() / "taylor_green_space.csv", {"n", "h", "dt", "u_l2", "u_linf", "p_l2", "p_linf"});
  std::vector<double> hs, ul2, ulinf, pl2, plinf;
  for (int n : {32, 64, 128, 256}) {
    Solver s = make_solver(n);
    const double h = s.grid().spacing(0);
    const int steps = int(std::ceil(T / (cfl * h)));
    run_steps(s, std::vector<double>(steps, T / steps));
    test::Norms u;
    for (int c = 0; c < 2; ++c)
      u = test::combine(u, test::error_norms(s.grid(), s.velocity(c), [&](const Vec<2>& x) { return exact_u(x, T)[c]; }));
    const test::Norms p = test::error_norms(
        s.grid(), s.pressure(), [&](const Vec<2>& x) { return exact_p(x, T); }, mean(s.pressure()));
    csv.row({double(n), h, T / steps, u.l2, u.linf, p.l2, p.linf});
    hs.push_back(h);
    ul2.push_back(u.l2);
    ulinf.push_back(u.linf);
    pl2.push_back(p.l2);
    plinf.push_back(p.linf);
    CHECK(diagnostics::max_divergence(s) < 1e-9);
  }
  const double o_ul2 = test::observed_order(hs, ul2), o_ulinf = test::observed_order(hs, ulinf);
  const double o_pl2 = test::observed_order(hs, pl2), o_plinf = test::observed_order(hs, plinf);
  fmt::print("Taylor-Green space: order u L2 {:.3f}  u Linf {:.3f}  p L2 {:.3f}  p Linf {:.3f}  (csv {})\n", o_ul2, o_ulinf,
             o_pl2, o_plinf, csv.path().string());
  CHECK(o_ul2 >= 1.9);
  CHECK(o_ulinf >= 1.9);
  CHECK(o_pl2 >= 1.5);
  CHECK(o_plinf >= 1.5);
}

TEST_CASE("Taylor-Green 2D: second order in time with constant and with random steps", "[convergence][taylor-green]") {
  const double T = 2.0;
  const int n = 64;
  Solver reference = make_solver(n);
  run_steps(reference, std::vector<double>(3200, T / 3200));
  io::CsvWriter csv(io::results_dir() / "taylor_green_time.csv", {"variable_steps", "n", "h", "dt", "u_linf_vs_reference"});
  for (bool variable : {false, true}) {
    std::vector<double> dts, errors;
    for (int steps : {50, 100, 200, 400}) {
      const double dt = T / steps;
      Solver s = make_solver(n);
      run_steps(s, variable ? random_steps(dt, T, 7u + steps) : std::vector<double>(steps, dt));
      dts.push_back(dt);
      errors.push_back(test::max_velocity_difference(s, reference));
      csv.row({double(variable), double(n), s.grid().spacing(0), dt, errors.back()});
    }
    const double order = test::observed_order(dts, errors);
    fmt::print("Taylor-Green time ({} steps): order {:.3f}, errors {:.3e} … {:.3e}\n", variable ? "random" : "constant", order,
               errors.front(), errors.back());
    CHECK(order >= 1.9);
  }
}
