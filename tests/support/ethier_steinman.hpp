#pragma once
// Ethier & Steinman (1994) exact 3D Navier–Stokes solution (a Beltrami flow), ν = 1 on [−1, 1]³.
#include <cmath>

#include "dfsi/core/box.hpp"

namespace dfsi::test::ethier_steinman {

constexpr double a = M_PI / 4, d = M_PI / 2, nu = 1.0;

inline Vec<3> velocity(const Vec<3>& p, double t) {
  const double x = p[0], y = p[1], z = p[2], f = -a * std::exp(-nu * d * d * t);
  return Vec<3>(f * (std::exp(a * x) * std::sin(a * y + d * z) + std::exp(a * z) * std::cos(a * x + d * y)),
                f * (std::exp(a * y) * std::sin(a * z + d * x) + std::exp(a * x) * std::cos(a * y + d * z)),
                f * (std::exp(a * z) * std::sin(a * x + d * y) + std::exp(a * y) * std::cos(a * z + d * x)));
}

inline double pressure(const Vec<3>& p, double t) {
  const double x = p[0], y = p[1], z = p[2];
  return -a * a / 2 * std::exp(-2 * nu * d * d * t) *
         (std::exp(2 * a * x) + std::exp(2 * a * y) + std::exp(2 * a * z) +
          2 * std::sin(a * x + d * y) * std::cos(a * z + d * x) * std::exp(a * (y + z)) +
          2 * std::sin(a * y + d * z) * std::cos(a * x + d * y) * std::exp(a * (z + x)) +
          2 * std::sin(a * z + d * x) * std::cos(a * y + d * z) * std::exp(a * (x + y)));
}

}  // namespace dfsi::test::ethier_steinman
