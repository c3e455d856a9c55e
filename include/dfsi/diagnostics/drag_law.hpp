#pragma once
// Empirical drag of a sphere, the correlation the thesis compares its sphere results with (3-28).
#include <cmath>

namespace dfsi::diagnostics {

// C_D of a sphere in a uniform stream at particle Reynolds number re (3-28).
inline double sphere_drag_coefficient(double re) {
  return 24 / re * std::pow(1 + 0.27 * re, 0.43) + 0.47 * (1 - std::exp(-0.04 * std::pow(re, 0.38)));
}

}  // namespace dfsi::diagnostics
