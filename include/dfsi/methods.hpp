#pragma once
// The library's table of interface methods: the policy bundle of dfsi::Solver for each, by the
// names scenes give them (spm-1p, spm-2p, sim, sim-fresh). A runtime choice of method is made
// here, once, by with_policies(); a new interface method is a new bundle and a row below.
#include <string>
#include <type_traits>

#include "dfsi/core/error.hpp"
#include "dfsi/sim/sharp_interface.hpp"
#include "dfsi/solver.hpp"
#include "dfsi/spm/one_projection.hpp"
#include "dfsi/spm/two_projection.hpp"

namespace dfsi::methods {

struct OneProjection : DefaultPolicies {};
struct TwoProjection : DefaultPolicies {
  template <int d>
  using interface = spm::TwoProjection<d>;
};
// SIM; hybridised or with fresh nodes alone by its parameters (sim::Parameters::ghost).
struct SharpInterface : DefaultPolicies {
  template <int d>
  using interface = sim::SharpInterface<d>;
};

enum class Interface { Spm1P, Spm2P, Sim, SimFresh };

inline const char* name(Interface m) {
  switch (m) {
    case Interface::Spm1P: return "spm-1p";
    case Interface::Spm2P: return "spm-2p";
    case Interface::Sim: return "sim";
    case Interface::SimFresh: return "sim-fresh";
  }
  return "?";
}
// "SPM 2P", "SIM fresh only": for tables and plots.
inline const char* label(Interface m) {
  switch (m) {
    case Interface::Spm1P: return "SPM 1P";
    case Interface::Spm2P: return "SPM 2P";
    case Interface::Sim: return "SIM";
    case Interface::SimFresh: return "SIM fresh only";
  }
  return "?";
}
inline Interface parse_interface(const std::string& text) {
  for (Interface m : {Interface::Spm1P, Interface::Spm2P, Interface::Sim, Interface::SimFresh})
    if (text == name(m)) return m;
  fail("the interface method is spm-1p, spm-2p, sim or sim-fresh, not '{}'", text);
}
inline bool is_sharp(Interface m) { return m == Interface::Sim || m == Interface::SimFresh; }

// Calls f(std::common_type<Bundle>{}) with the policy bundle of method m.
template <class F>
decltype(auto) with_policies(Interface m, F&& f) {
  switch (m) {
    case Interface::Spm1P: return f(std::common_type<OneProjection>{});
    case Interface::Spm2P: return f(std::common_type<TwoProjection>{});
    default: return f(std::common_type<SharpInterface>{});
  }
}

}  // namespace dfsi::methods
