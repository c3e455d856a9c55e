#pragma once
// The node types of the sharp-interface method, Table 3-1 (section 3.1.4.1), and the blending
// coefficient α_H (3-26) between the fluid and the ghost treatment of a node.
#include <algorithm>
#include <cstdint>

namespace dfsi::sim {

// Fluid: ψ > ψ_fluid. Hybrid: 0 < ψ ≤ ψ_fluid (a buffer, only with hybridisation). Fresh: in the
// fluid now, in the body a step ago. Ghost: in the body, next to the fluid along an axis. Solid:
// the rest of the body, outside every stencil.
enum class Node : std::uint8_t { Fluid, Hybrid, Fresh, Ghost, Solid };

inline const char* name(Node n) {
  switch (n) {
    case Node::Fluid: return "fluid";
    case Node::Hybrid: return "hybrid";
    case Node::Fresh: return "fresh";
    case Node::Ghost: return "ghost";
    case Node::Solid: return "solid";
  }
  return "?";
}

// The hybrid threshold ψ_fluid: √2 Δx with hybridisation (the thesis's choice), 0 without, when
// only fresh nodes get the ghost treatment.
template <class Real>
Real hybrid_threshold(bool hybridised, Real h) {
  return hybridised ? std::sqrt(Real(2)) * h : Real(0);
}

// Table 3-1 for one node: its level ψ now and a step ago, and whether a cardinal neighbour has
// ψ > 0. A node on the surface (ψ = 0) belongs to the body.
template <class Real>
Node classify(Real level, Real previous_level, bool fluid_neighbour, Real threshold) {
  if (level > 0) {
    if (previous_level <= 0) return Node::Fresh;
    return level > threshold ? Node::Fluid : Node::Hybrid;
  }
  return fluid_neighbour ? Node::Ghost : Node::Solid;
}

// (3-26): α_H = max(1 − ψ/ψ_fluid, 0) at hybrid nodes, 0 at fluid nodes, 1 at fresh nodes (their
// value is the interpolation alone) and at ghost nodes.
template <class Real>
Real blending(Node n, Real level, Real threshold) {
  switch (n) {
    case Node::Fluid: return 0;
    case Node::Hybrid: return std::max(1 - level / threshold, Real(0));
    default: return 1;
  }
}

}  // namespace dfsi::sim
