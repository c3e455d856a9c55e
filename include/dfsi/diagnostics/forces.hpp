#pragma once
// Force coefficients and the Strouhal number from a force history.
#include <cmath>
#include <vector>

#include "dfsi/core/error.hpp"

namespace dfsi::diagnostics {

// C = F / (½ ρ U² A), A the reference length (2D, per unit span) or frontal area (3D).
inline double force_coefficient(double force, double density, double speed, double reference) {
  if (!(density > 0) || !(speed != 0) || !(reference > 0))
    fail("diagnostics: a force coefficient needs ρ > 0, U ≠ 0 and a reference length or area > 0");
  return force / (0.5 * density * speed * speed * reference);
}

// Frequency of an oscillating signal (a lift history) from the mean period between its upward
// crossings of the mean, after discarding the times before t_start (the transient); the
// crossings are located by linear interpolation. St = f D / U.
inline double dominant_frequency(const std::vector<double>& t, const std::vector<double>& signal, double t_start = 0) {
  if (t.size() != signal.size()) fail("diagnostics: {} times but {} samples", t.size(), signal.size());
  double mean = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t_start) {
      mean += signal[i];
      ++n;
    }
  if (n < 3) fail("diagnostics: fewer than 3 samples after t = {}", t_start);
  mean /= n;
  std::vector<double> crossings;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i - 1] < t_start) continue;
    const double a = signal[i - 1] - mean, b = signal[i] - mean;
    if (a < 0 && b >= 0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
  }
  if (crossings.size() < 2)
    fail("diagnostics: the signal crosses its mean upwards {} times after t = {}: no period to measure", crossings.size(),
         t_start);
  return double(crossings.size() - 1) / (crossings.back() - crossings.front());
}

inline double strouhal(const std::vector<double>& t, const std::vector<double>& lift, double diameter, double speed,
                       double t_start = 0) {
  return dominant_frequency(t, lift, t_start) * diameter / speed;
}

}  // namespace dfsi::diagnostics
