#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "dfsi/bdf/bdf.hpp"

using dfsi::bdf::derivative;
using dfsi::bdf::extrapolation;

namespace {
// Times t_{n+1}, t_n, … for steps drawn with ratios in [0.5, 2].
std::vector<double> random_steps(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> ratio(0.5, 2.0), first(0.01, 0.2);
  std::vector<double> steps{first(rng)};
  for (int i = 1; i < count; ++i) steps.push_back(steps.back() * ratio(rng));
  return steps;
}
}  // namespace

TEST_CASE("BDF derivative is exact on polynomials up to its order, for random step ratios", "[bdf]") {
  std::mt19937 rng(42);
  for (int order = 1; order <= 3; ++order)
    for (int trial = 0; trial < 50; ++trial) {
      const auto steps = random_steps(rng, order);
      std::vector<double> t{1.3};  // t_{n+1}
      for (double s : steps) t.push_back(t.back() - s);
      const auto c = derivative(order, steps.data());
      for (int degree = 0; degree <= order; ++degree) {
        double approx = 0;
        for (int j = 0; j <= order; ++j) approx += c[j] * std::pow(t[j], degree);
        const double exact = degree == 0 ? 0.0 : degree * std::pow(t[0], degree - 1);
        REQUIRE(approx == Approx(exact).margin(1e-9 * (1 + std::abs(c[0]))));
      }
      if (order < 3) {  // and not exact one degree higher
        double approx = 0;
        const int degree = order + 1;
        for (int j = 0; j <= order; ++j) approx += c[j] * std::pow(t[j], degree);
        REQUIRE(std::abs(approx - degree * std::pow(t[0], degree - 1)) > 1e-8);
      }
    }
}

TEST_CASE("BDF with constant steps gives the classical coefficients (4-7) and (4-9)", "[bdf]") {
  const double dt = 0.1, steps[3] = {dt, dt, dt};
  const auto c1 = derivative(1, steps);
  CHECK(c1[0] * dt == Approx(1.0));
  CHECK(c1[1] * dt == Approx(-1.0));
  const auto c3 = derivative(3, steps);
  CHECK(c3[0] * dt == Approx(11.0 / 6));
  CHECK(c3[1] * dt == Approx(-3.0));
  CHECK(c3[2] * dt == Approx(1.5));
  CHECK(c3[3] * dt == Approx(-1.0 / 3));
}

TEST_CASE("BDF2 with variable steps gives alpha and beta of (3-5)", "[bdf]") {
  for (double r : {0.5, 0.8, 1.0, 1.3, 2.0}) {
    const double dt_old = 0.02, dt = r * dt_old, steps[2] = {dt, dt_old};
    const auto c = derivative(2, steps);
    CHECK(c[0] * dt == Approx((2 * r + 1) / (1 + r)));
    CHECK(c[1] * dt == Approx(-(1 + r)));
    CHECK(c[2] * dt == Approx(r * r / (1 + r)));
  }
}

TEST_CASE("Extrapolation is exact on polynomials of degree order - 1", "[bdf]") {
  std::mt19937 rng(7);
  for (int order = 1; order <= 3; ++order)
    for (int trial = 0; trial < 50; ++trial) {
      const auto steps = random_steps(rng, order);
      std::vector<double> t{0.7};  // t_{n+1}
      for (double s : steps) t.push_back(t.back() - s);
      const auto e = extrapolation(order, steps.data());
      for (int degree = 0; degree < order; ++degree) {
        double approx = 0;
        for (int j = 0; j < order; ++j) approx += e[j] * std::pow(t[j + 1], degree);
        REQUIRE(approx == Approx(std::pow(t[0], degree)).margin(1e-12));
      }
    }
  const double r = 1.25, steps[2] = {r, 1.0};
  const auto ab2 = extrapolation(2, steps);  // Adams–Bashforth: (1 + r), −r
  CHECK(ab2[0] == Approx(1 + r));
  CHECK(ab2[1] == Approx(-r));
}

TEST_CASE("BDF rejects orders it does not provide", "[bdf]") {
  const double steps[4] = {1, 1, 1, 1};
  CHECK_THROWS_WITH(derivative(4, steps), Catch::Contains("order 4"));
  CHECK_THROWS_WITH(extrapolation(0, steps), Catch::Contains("order 0"));
}
