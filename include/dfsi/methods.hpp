#pragma once
// The library's table of interface methods: the policy bundle of dfsi::Solver for each, by the
// names that scenes, command lines and docs share (spm-1p, spm-2p, sim, sim-fresh), and the one
// place that builds each method's parameters. A runtime choice of method is made here, once, by
// with_policies(); a new interface method is a new bundle and a row below.
#include <cstdlib>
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
constexpr Interface all_interfaces[] = {Interface::Spm1P, Interface::Spm2P, Interface::Sim, Interface::SimFresh};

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
  for (Interface m : all_interfaces)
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

template <class Form>
struct IsSharpPolicy : std::false_type {};
template <int dim, class Real>
struct IsSharpPolicy<sim::SharpInterface<dim, Real>> : std::true_type {};
// Whether an interface policy is SIM (it then reports surface loads and has no thickness).
template <class Form>
constexpr bool is_sharp_policy = IsSharpPolicy<std::decay_t<Form>>::value;

// A method with SPM's rule for the interface thickness ξ, named as a suffix: spm-2p is ξ from the
// correlation (3-29) (× the form's factor, 1.3 for one projection as section 5.3 has it);
// spm-2p-cal the form's calibrated thickness (spm/indicator.hpp); spm-1p-xi0.25 ξ = 0.25 Δx.
struct Method {
  Interface interface = Interface::Spm2P;
  bool calibrated = false;
  double xi_over_dx = 0;  // > 0: ξ/Δx fixed

  Method() = default;
  Method(Interface m, bool calibrated_thickness = false, double fixed_xi_over_dx = 0)  // NOLINT: an interface is a method
      : interface(m), calibrated(calibrated_thickness), xi_over_dx(fixed_xi_over_dx) {}
};
inline std::string name(const Method& m) {
  return std::string(name(m.interface)) + (m.calibrated ? "-cal" : "") +
         (m.xi_over_dx > 0 ? fmt::format("-xi{:g}", m.xi_over_dx) : "");
}
inline std::string label(const Method& m) {
  return std::string(label(m.interface)) + (m.calibrated ? " calibrated" : "") +
         (m.xi_over_dx > 0 ? fmt::format(" xi/dx {:g}", m.xi_over_dx) : "");
}
inline Method parse_method(const std::string& text) {
  for (Interface m : all_interfaces) {
    const std::string base = name(m);
    if (text.rfind(base, 0) != 0) continue;
    const std::string suffix = text.substr(base.size());
    if (suffix.empty()) return {m};
    if (suffix == "-fresh") continue;  // sim-fresh, not sim with a suffix
    if (is_sharp(m)) fail("'{}': the calibrated or a fixed thickness is SPM's (spm-2p-cal, spm-1p-xi0.25)", text);
    if (suffix == "-cal") return {m, true};
    if (suffix.rfind("-xi", 0) == 0) {
      char* end = nullptr;
      const double xi = std::strtod(suffix.c_str() + 3, &end);
      if (*end != '\0' || !(xi > 0)) fail("'{}': a fixed thickness is -xi<ξ/Δx > 0>, as in spm-2p-xi0.25", text);
      return {m, false, xi};
    }
  }
  fail(
      "the method is spm-1p, spm-2p, sim or sim-fresh, SPM's with -cal (the calibrated thickness) or -xi0.25 (ξ = 0.25 Δx), "
      "not '{}'",
      text);
}

// What a case sets for either family; SPM's interface thickness is filled in by parameters().
template <int dim>
struct Settings {
  double length = 1;            // the body's size: the length scale of (3-29)
  double reynolds = 0;          // of (3-29), which needs it > 0, and of the calibrated thickness (0: Stokes flow)
  double cfl = 0.5;             // of (3-29)
  double thickness_factor = 0;  // ξ as a multiple of (3-29); 0: the form's own (1 for 2P, 1.3 for 1P)
  spm::Parameters<dim> spm;     // density, gravity, penalty, …
  sim::Parameters<dim> sim;     // density, gravity, ghost options; hybridisation is set by the method
};

// The parameters of method m's interface policy Form on grid g: SPM's with the thickness the
// method names, or SIM's, hybridised or not.
template <class Form, int dim>
auto parameters(const Method& m, const grid::Grid<dim>& g, const Settings<dim>& s) {
  if constexpr (is_sharp_policy<Form>) {
    auto parameters = s.sim;
    parameters.ghost.hybridised = m.interface == Interface::Sim;
    return parameters;
  } else {
    const double h = g.min_spacing();
    auto parameters = s.spm;
    parameters.reynolds = s.reynolds;                          // the calibrated thickness's; (3-29) is given its own below
    parameters.interface_thickness = m.calibrated       ? 0.0  // the form's calibrated thickness, step by step
                                     : m.xi_over_dx > 0 ? m.xi_over_dx * h
                                                        : (s.thickness_factor > 0 ? s.thickness_factor : Form::thickness_factor) *
                                                              spm::interface_thickness(h, s.length, s.reynolds, s.cfl);
    return parameters;
  }
}

// Calls f(form) with the interface policy of method m built on grid g, and returns its result.
template <int dim, class F>
decltype(auto) with_interface(const Method& m, const grid::Grid<dim>& g, const Settings<dim>& s, F&& f) {
  return with_policies(m.interface, [&](auto bundle) -> decltype(auto) {
    using Form = typename decltype(bundle)::type::template interface<dim>;
    Form form(g, parameters<Form>(m, g, s));
    return f(form);
  });
}

// A method's bundle with a collision law.
template <class Bundle, template <int> class Law>
struct WithCollision : Bundle {
  template <int d>
  using collision = Law<d>;
};

// Calls f(solver) with a dfsi::Solver of method m on grid g, and returns its result; the bodies
// touch by the collision law Law (none by default).
template <template <int> class Law = collision::None, int dim, class F>
decltype(auto) with_solver(const Method& m, const grid::Grid<dim>& g, const grid::BoundaryConditions<dim>& boundaries,
                           double viscosity, const Settings<dim>& s, F&& f) {
  return with_policies(m.interface, [&](auto bundle) -> decltype(auto) {
    using Policies = WithCollision<typename decltype(bundle)::type, Law>;
    using Form = typename Policies::template interface<dim>;
    Solver<dim, Policies> solver(g, boundaries, viscosity, parameters<Form>(m, g, s));
    return f(solver);
  });
}

}  // namespace dfsi::methods
