#pragma once
// The settings of the sharp-interface method's ghost-fluid boundary (sim/ghost_fluid.hpp).
#include "dfsi/linalg/replaced_rows.hpp"
#include "dfsi/sim/least_squares.hpp"
#include "dfsi/sim/pressure_ghost.hpp"

namespace dfsi::sim {

template <int dim, class Real = double>
struct GhostFluidOptions {
  bool hybridised = true;  // false: fresh nodes alone get the ghost treatment
  // The strength S of a hybrid row's blend (3-26): the spatial operator's diagonal +
  // a min(1, (r/a)²), a = 3/(2Δt) the time derivative's part of the diagonal and r = 3/(2Δt_H)
  // that of the step Δt_H = C_H Δx / V in which the body (fastest wall speed V) crosses C_H
  // cells. This is C_H. Where the body crosses C_H cells a step or more it is the thesis's
  // S = D; below, the extra strength falls as Δt, so that a moving body tends to the blend of a
  // fixed one (the spatial diagonal alone, whatever C_H) and its drag converges in the step to
  // the fixed body's. The thesis's blend alone (C_H = 0) relaxes the band at a rate that grows
  // as 1/Δt; the spatial one alone (infinity) lets a moving body's spurious force grow at half
  // a cell a step and more. docs/sim.md, Findings, has the measurements behind ½.
  Real hybrid_cells_a_step = Real(0.5);
  PressureGhost pressure_ghost = PressureGhost::ByMotion;
  ExtrapolationOptions extrapolation;                             // basis degree and cloud radius
  typename linalg::ReplacedRowSolver<dim, Real>::Options solver;  // tolerance, direct solves and their memory
};

}  // namespace dfsi::sim
