// The relaxations of coupling::Relaxation on a linear fixed point x = A x + b whose iteration
// diverges unrelaxed (spectral radius > 1, as with strong added mass): constant relaxation
// converges only for a small enough factor, Aitken's single factor for the whole vector needs
// many passes, and the quasi-Newton update solves it in about as many passes as unknowns.
#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "dfsi/coupling/relaxation.hpp"

using namespace dfsi;

namespace {
int passes(coupling::Method method, double factor) {
  Eigen::Matrix3d A;
  A << -3.0, 0.5, 0.0, 0.2, -1.5, 0.1, 0.0, 0.3, -0.5;  // eigenvalues about −3.0, −1.5, −0.5
  const Eigen::Vector3d b(1, -2, 0.5);
  const Eigen::Vector3d exact = (Eigen::Matrix3d::Identity() - A).partialPivLu().solve(b);
  coupling::Options o;
  o.method = method;
  o.relaxation = factor;
  coupling::Relaxation relaxation(o);
  relaxation.reset();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  for (int k = 1; k <= 200; ++k) {
    const Eigen::VectorXd unrelaxed = A * x + b;
    x = relaxation.relax(x, unrelaxed);
    if ((x - exact).norm() < 1e-10) return k;
    if (!std::isfinite(x.norm()) || x.norm() > 1e12) return -1;
  }
  return 201;
}
}  // namespace

TEST_CASE("Quasi-Newton relaxation solves a diverging linear fixed point in a few passes", "[coupling]") {
  const int quasi_newton = passes(coupling::Method::QuasiNewton, 0.1);
  const int aitken = passes(coupling::Method::Aitken, 0.1);
  const int constant = passes(coupling::Method::Constant, 0.2);
  INFO("passes: quasi-Newton " << quasi_newton << ", Aitken " << aitken << ", constant 0.2 " << constant);
  CHECK(quasi_newton > 0);
  CHECK(quasi_newton <= 6);                            // n + 1 secant passes plus the first, relaxed one
  CHECK(passes(coupling::Method::Explicit, 1) == -1);  // the unrelaxed iteration diverges
  CHECK(constant > 0);                                 // 0.2 < 2 / (1 + 3): converges, slowly
  CHECK(constant > quasi_newton);
  CHECK(passes(coupling::Method::Constant, 0.6) == -1);  // too large a factor diverges
}

TEST_CASE("The convergence test (4-27) scales with the step squared, down to a floor above round-off", "[coupling]") {
  coupling::Options o;
  o.epsilon = 0.01;
  o.velocity_scale = 2;
  o.length_scale = 0.5;
  CHECK(o.velocity_tolerance(0.01) == Approx(0.01 * 0.04 * 0.04 * 2));  // Δt̂ = 0.04
  CHECK(o.velocity_tolerance(1e-9) == Approx(1e-10 * 2));               // a sliver's would be 3e-19
}
