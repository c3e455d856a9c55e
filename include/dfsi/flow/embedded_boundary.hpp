#pragma once
// What an interface method adds to the fractional-step solver's solves (flow/fractional_step.hpp):
// SPM 1P's penalty in the momentum step, and a sharp embedded boundary (SIM) that replaces rows;
// and the solves' wall time.
#include <functional>

#include "dfsi/grid/field.hpp"
#include "dfsi/linalg/grid_operator.hpp"

namespace dfsi::flow {

// An implicit penalty in the momentum step, (5-3)/(5-4): the coefficient χ ≥ 0 joins α/Δt on
// the diagonal and χ u_target the right-hand side (cell fields without ghosts).
template <int dim, class Real>
struct Penalty {
  const grid::Field<dim, Real>* coefficient = nullptr;    // χ
  const grid::VectorField<dim, Real>* forcing = nullptr;  // χ u_target, per component
  // false: (a + χ − ν∇²) u* = b + χ u_target by conjugate gradients. true: split, the
  // constant-coefficient solve (a − ν∇²) ũ = b and then the penalty pointwise,
  // u* = (a ũ + χ u_target)/(a + χ): one solve of the grid's solver per component.
  bool split = false;

  // b += χ u_target for component comp (the unsplit solve's right-hand side).
  void add_forcing(int comp, Real* b) const {
    const Real* f = (*forcing)[comp].data();
    for (std::ptrdiff_t m = 0; m < coefficient->box().count(); ++m) b[m] += f[m];
  }
  // ũ → (a ũ + χ u_target)/(a + χ) for component comp, pointwise after the split solve.
  void apply_split(int comp, Real a, Real* u) const {
    const Real *f = (*forcing)[comp].data(), *chi = coefficient->data();
    for (std::ptrdiff_t m = 0; m < coefficient->box().count(); ++m) u[m] = (a * u[m] + f[m]) / (a + chi[m]);
  }
};

// A sharp embedded boundary (sim::GhostFluid). It solves the momentum and pressure-increment
// equations with the rows of the nodes near its bodies replaced, the grid's own solver given as
// the preconditioner, and extends velocity and pressure into the bodies' ghost nodes, where the
// stencils of the fluid nodes next to them read. Called once per solve, never per cell.
template <int dim, class Real>
class EmbeddedBoundary {
 public:
  using Precondition = std::function<void(const Real*, Real*)>;
  virtual ~EmbeddedBoundary() = default;
  // op x = rhs for velocity component comp (rhs may be overwritten); x holds the guess.
  virtual int solve_momentum(int comp, const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x,
                             const Precondition& precondition) = 0;
  virtual int solve_increment(const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x,
                              const Precondition& precondition) = 0;
  // Whether the preconditioner of the solves is the FFT backend's exact inverse of op
  // (linalg/fft.hpp), whose columns are then images of one Green's function (linalg/green.hpp).
  virtual void set_fft_preconditioner(bool fft) = 0;
  virtual void extend_velocity(grid::VectorField<dim, Real>& u) const = 0;
  // p's ghost values; u is the latest velocity iterate and ν the viscosity, for a wall condition
  // on the pressure that carries the viscous term of the momentum balance.
  virtual void extend_pressure(grid::Field<dim, Real>& p, const grid::VectorField<dim, Real>& u, Real viscosity) const = 0;
};

// Wall time spent in the linear solves since construction (benchmarks read it).
struct SolveTimes {
  double helmholtz = 0, poisson = 0;
};

}  // namespace dfsi::flow
