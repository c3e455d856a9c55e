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
  // min(a, r), a = 3/(2Δt) the time derivative's part of the diagonal and r = 3/(2Δt_H) that of
  // the step Δt_H = C_H Δx / V in which the body (fastest wall speed V) crosses C_H cells. This
  // is C_H: 0 is the thesis's S = D (whole diagonal), which relaxes the band at a rate that
  // grows as 1/Δt so that the answer moves with the step; infinity the spatial diagonal alone
  // (also a fixed body's, whatever C_H > 0). docs/sim.md, Findings, has the measurements
  // behind ¼.
  Real hybrid_cells_a_step = Real(0.25);
  PressureGhost pressure_ghost = PressureGhost::ByMotion;
  ExtrapolationOptions extrapolation;                             // basis degree and cloud radius
  typename linalg::ReplacedRowSolver<dim, Real>::Options solver;  // tolerance, direct solves and their memory
};

}  // namespace dfsi::sim
