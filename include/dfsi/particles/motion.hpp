#pragma once
// Prescribed motions for Particle's trajectory constructor: the in-line oscillation of
// (3-30)/(3-31) and the plunging of (4-28)–(4-32), each along one axis from a start state.
#include <cmath>

#include "dfsi/rigid/integrator.hpp"

namespace dfsi::particles {

// (3-30)/(3-31): x(t) = x0 − U/(2πf) (1 − cos 2πft), u(t) = −U sin 2πft along `axis`.
template <int dim, class Real = double>
auto inline_oscillation(rigid::State<dim, Real> start, int axis, Real speed, Real frequency) {
  return [=](Real t) {
    const Real w = 2 * Real(M_PI) * frequency;
    rigid::State<dim, Real> s = start;
    s.position[axis] -= speed / w * (1 - std::cos(w * t));
    s.velocity = Vec<dim, Real>::Zero();
    s.velocity[axis] = -speed * std::sin(w * t);
    return s;
  };
}

// (4-28)/(4-29) with the ramp (4-32): held at the start until `hold`, then
// h = h̄0(τ) sin 2πfτ with h̄0 = h0 (1 − exp(−ramp τ)), τ = t − hold (the thesis holds the plate
// for one cycle and ramps with 9.2, which reaches 99% of h0 in a quarter cycle at f = 0.5).
template <int dim, class Real = double>
auto plunging(rigid::State<dim, Real> start, int axis, Real amplitude, Real frequency, Real hold = 0, Real ramp = Real(9.2)) {
  return [=](Real t) {
    rigid::State<dim, Real> s = start;
    s.velocity = Vec<dim, Real>::Zero();
    const Real tau = t - hold;
    if (tau <= 0) return s;
    const Real w = 2 * Real(M_PI) * frequency, grow = 1 - std::exp(-ramp * tau);
    s.position[axis] += amplitude * grow * std::sin(w * tau);
    s.velocity[axis] = amplitude * (ramp * std::exp(-ramp * tau) * std::sin(w * tau) + grow * w * std::cos(w * tau));
    return s;
  };
}

}  // namespace dfsi::particles
