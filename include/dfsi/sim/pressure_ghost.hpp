#pragma once
// The pressure ghost of the sharp-interface method (sim/ghost_fluid.hpp).
#include <string>

#include "dfsi/core/error.hpp"

namespace dfsi::sim {

// How the pressure is extended into the ghost nodes for the pressure gradient of the fluid nodes
// next to a body, and read at the wall for its loads (the same fit, so that the loads read the
// condition the flow was solved with). WallMomentum is the thesis's condition (3-11), the normal
// momentum balance at the wall, ∂p/∂n = −a·n + ν ∇²u·n (a the wall's acceleration, ∇²u from the
// quadratic Dirichlet fit of the velocity), imposed on pⁿ since the increment has ∂φ/∂n = 0;
// Neumann drops the viscous term. Extrapolated is the plain least-squares fit of the fluid values,
// with no condition. ByMotion (the default) takes Extrapolated for fixed bodies, where the
// Neumann conditions lose a sphere's recirculation, and WallMomentum for the others, which blow
// up with Extrapolated (docs/sim.md, Findings, has the measurements).
enum class PressureGhost { ByMotion, Extrapolated, Neumann, WallMomentum };

inline const char* name(PressureGhost g) {
  switch (g) {
    case PressureGhost::ByMotion: return "by-motion";
    case PressureGhost::Extrapolated: return "extrapolated";
    case PressureGhost::Neumann: return "neumann";
    case PressureGhost::WallMomentum: return "wall-momentum";
  }
  return "?";
}
inline PressureGhost parse_pressure_ghost(const std::string& text) {
  for (PressureGhost g :
       {PressureGhost::ByMotion, PressureGhost::Extrapolated, PressureGhost::Neumann, PressureGhost::WallMomentum})
    if (text == name(g)) return g;
  fail("sim: the pressure ghost is by-motion, extrapolated, neumann or wall-momentum, not '{}'", text);
}

}  // namespace dfsi::sim
