// 3D Ethier–Steinman flow with time-dependent Dirichlet data on every face: spatial order of
// the velocity at Δt ∝ h, and the CHOLMOD and iterative backends against the FFT one.
#include <catch2/catch.hpp>

#include "dfsi/dfsi.hpp"
#ifdef DFSI_HAVE_CHOLMOD
#include "dfsi/linalg/cholmod/cholmod.hpp"
#endif
#include "support/ethier_steinman.hpp"
#include "support/study.hpp"

namespace {

using namespace dfsi;
namespace es = dfsi::test::ethier_steinman;
constexpr double T = 0.1;

template <class Backend>
flow::FractionalStep<3, Backend> run_ethier_steinman(int n, int steps) {
  grid::Grid<3> g({n, n, n}, Vec<3>(-1, -1, -1), Vec<3>(1, 1, 1));
  grid::BoundaryConditions<3> bc;
  const auto exact = grid::BoundaryCondition<3>::dirichlet(es::velocity);
  for (int d = 0; d < 3; ++d) bc.set_axis(d, exact);
  flow::FractionalStep<3, Backend> s(g, bc, es::nu);
  s.set_initial([](const Vec<3>& x) { return es::velocity(x, 0); }, [](const Vec<3>& x) { return es::pressure(x, 0); });
  for (int i = 0; i < steps; ++i) s.step(T / steps);
  return s;
}

template <class Solver>
test::Norms velocity_error(const Solver& s) {
  test::Norms e;
  for (int c = 0; c < 3; ++c)
    e = test::combine(e, test::error_norms(s.grid(), s.velocity(c), [&](const Vec<3>& x) { return es::velocity(x, T)[c]; }));
  return e;
}

}  // namespace

TEST_CASE("Ethier-Steinman 3D: the velocity converges at second order with Dirichlet boundaries",
          "[convergence][ethier-steinman]") {
  io::CsvWriter csv(io::results_dir() / "ethier_steinman_space.csv", {"n", "h", "dt", "u_l2", "u_linf"});
  std::vector<double> hs, l2, linf;
  for (int n : {16, 32, 64, 128}) {
    const int steps = n / 2;  // Δt = T/steps ∝ h
    auto s = run_ethier_steinman<linalg::Fft>(n, steps);
    const auto e = velocity_error(s);
    csv.row({double(n), s.grid().spacing(0), T / steps, e.l2, e.linf});
    hs.push_back(s.grid().spacing(0));
    l2.push_back(e.l2);
    linf.push_back(e.linf);
  }
  // The cell-centred Dirichlet ghost (2b − u0) has an O(1) truncation error in the wall
  // layer that still gives an O(h²) solution; L∞, which sits in that layer, reaches its
  // asymptotic order later than L2 (measured 1.75, 1.89, 1.92 over 16³ … 128³).
  std::vector<double> h16_64(hs.begin(), hs.end() - 1), l2_16_64(l2.begin(), l2.end() - 1),
      linf_16_64(linf.begin(), linf.end() - 1);
  const double o2 = test::observed_order(h16_64, l2_16_64), oinf = test::observed_order(h16_64, linf_16_64);
  const double o2_last = test::last_order(hs, l2), oinf_last = test::last_order(hs, linf);
  fmt::print("Ethier-Steinman: velocity order over 16-64: L2 {:.3f}  Linf {:.3f}; 64-128: L2 {:.3f}  Linf {:.3f}  (csv {})\n", o2,
             oinf, o2_last, oinf_last, csv.path().string());
  CHECK(o2 >= 1.9);
  CHECK(o2_last >= 1.9);
  CHECK(oinf_last >= 1.9);
}

TEST_CASE("Ethier-Steinman 3D: CHOLMOD, conjugate gradients and FFT give the same flow",
          "[convergence][ethier-steinman][backends]") {
  const int n = 24, steps = 12;
  auto fft = run_ethier_steinman<linalg::Fft>(n, steps);
  auto cg = run_ethier_steinman<linalg::EigenIterative>(n, steps);
  const double scale = velocity_error(fft).linf;
  const double cg_diff = test::max_velocity_difference(fft, cg);
  fmt::print("Ethier-Steinman backends: |u_cg - u_fft| = {:.3e} (discretisation error {:.3e})\n", cg_diff, scale);
  CHECK(cg_diff < 1e-8);
#ifdef DFSI_HAVE_CHOLMOD
  auto chol = run_ethier_steinman<linalg::Cholmod>(n, steps);
  const double chol_diff = test::max_velocity_difference(fft, chol);
  fmt::print("Ethier-Steinman backends: |u_cholmod - u_fft| = {:.3e}\n", chol_diff);
  CHECK(chol_diff < 1e-11);
#endif
}
