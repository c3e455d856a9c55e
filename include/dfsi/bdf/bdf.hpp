#pragma once
// Variable-step backward differences and Adams–Bashforth extrapolation, from the Lagrange
// polynomial through the last q + 1 time levels. For q = 3 these are (4-5), for q = 2 (4-11)
// and the (α, β) of (3-5); with equal steps they reduce to (4-7)/(4-8) and (4-9).
#include <array>

#include "dfsi/core/error.hpp"

namespace dfsi::bdf {

constexpr int max_order = 3;

// Coefficients c_j with dφ/dt(t_{n+1}) ≈ Σ_{j=0}^{q} c_j φ^{n+1-j}.
// steps[j] = t_{n+1-j} - t_{n-j}: steps[0] is the step being taken, steps[1] the one before.
template <class Real = double>
std::array<Real, max_order + 1> derivative(int order, const Real* steps) {
  if (order < 1 || order > max_order) fail("bdf: order {} is not one of 1, 2, 3", order);
  // h[m] = t_{n+1} - t_{n+1-m}
  std::array<Real, max_order + 1> h{}, c{};
  for (int m = 1; m <= order; ++m) h[m] = h[m - 1] + steps[m - 1];
  for (int m = 1; m <= order; ++m) c[0] += 1 / h[m];
  for (int j = 1; j <= order; ++j) {
    Real product = -1 / h[j];
    for (int m = 1; m <= order; ++m)
      if (m != j) product *= h[m] / (h[m] - h[j]);
    c[j] = product;
  }
  return c;
}

// Coefficients e_j with φ(t_{n+1}) ≈ Σ_{j=0}^{q-1} e_j φ^{n-j}: the extrapolation used for the
// explicit convection (Adams–Bashforth in (4-1)); exact on polynomials of degree q - 1.
// steps as in derivative(): steps[0] = t_{n+1} - t_n.
template <class Real = double>
std::array<Real, max_order> extrapolation(int order, const Real* steps) {
  if (order < 1 || order > max_order) fail("bdf: extrapolation order {} is not 1, 2 or 3", order);
  // node j sits at t_n - s[j] relative to t_n; target at t_n + steps[0]
  std::array<Real, max_order> s{}, e{};
  for (int j = 1; j < order; ++j) s[j] = s[j - 1] + steps[j];
  for (int j = 0; j < order; ++j) {
    Real l = 1;
    for (int m = 0; m < order; ++m)
      if (m != j) l *= (steps[0] + s[m]) / (s[m] - s[j]);
    e[j] = l;
  }
  return e;
}

}  // namespace dfsi::bdf
