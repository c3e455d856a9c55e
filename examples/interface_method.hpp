#pragma once
// The interface methods the examples compare, by name on their command lines, and the one place
// that builds each: SPM with two projections or one (thesis chapter 3; ξ from (3-29), ×1.3 for
// one projection as section 5.3 has it), and SIM, hybridised or with fresh-node interpolation
// alone (section 3.1.4).
#include <cstdlib>
#include <string>
#include <type_traits>

#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace examples {

// The interface methods of the library's table (dfsi/methods.hpp). On the examples' command
// lines SPM's names are short, and mean ξ from (3-29): 2p, 1p; sim and sim-fresh as the table.
using Interface = dfsi::methods::Interface;
using dfsi::methods::label;

inline const char* command_name(Interface m) {
  switch (m) {
    case Interface::Spm2P: return "2p";
    case Interface::Spm1P: return "1p";
    default: return dfsi::methods::name(m);
  }
}
inline bool is_sim(Interface m) { return dfsi::methods::is_sharp(m); }
inline Interface parse_interface(const std::string& text) {
  for (Interface m : {Interface::Spm2P, Interface::Spm1P, Interface::Sim, Interface::SimFresh})
    if (text == command_name(m)) return m;
  dfsi::fail(
      "the interface method is 2p, 1p, sim or sim-fresh (SPM with -cal: the calibrated thickness; -xi0.25: ξ = 0.25 Δx), not "
      "'{}'",
      text);
}

// A method as the examples' command lines name it: the interface method, and for SPM whether ξ
// is the form's calibrated thickness (spm/indicator.hpp) instead of (3-29), "2p-cal", "1p-cal",
// or a fixed number of cells, "2p-xi0.25".
struct Method {
  Interface interface = Interface::Spm2P;
  bool calibrated = false;
  double xi_over_dx = 0;  // > 0: ξ/Δx fixed
};
inline std::string name(const Method& m) {
  return std::string(command_name(m.interface)) + (m.calibrated ? "-cal" : "") +
         (m.xi_over_dx > 0 ? fmt::format("-xi{:g}", m.xi_over_dx) : "");
}
inline std::string label(const Method& m) {
  return std::string(label(m.interface)) + (m.calibrated ? " calibrated" : "") +
         (m.xi_over_dx > 0 ? fmt::format(" xi/dx {:g}", m.xi_over_dx) : "");
}
inline Method parse_method(const std::string& text) {
  const auto dash = text.find('-', 1);
  const std::string suffix = dash == std::string::npos ? "" : text.substr(dash + 1);
  Method m;
  if (suffix == "cal") {
    m = {parse_interface(text.substr(0, dash)), true};
  } else if (suffix.rfind("xi", 0) == 0) {
    char* end = nullptr;
    m = {parse_interface(text.substr(0, dash)), false, std::strtod(suffix.c_str() + 2, &end)};
    if (*end != '\0' || !(m.xi_over_dx > 0)) dfsi::fail("'{}': a fixed thickness is -xi<ξ/Δx > 0>, as in 2p-xi0.25", text);
  } else {
    m.interface = parse_interface(text);  // sim-fresh has a dash of its own
  }
  if ((m.calibrated || m.xi_over_dx > 0) && is_sim(m.interface))
    dfsi::fail("'{}': the calibrated or a fixed thickness is SPM's (2p-cal, 1p-xi0.25)", text);
  return m;
}

template <class Form>
struct IsSharp : std::false_type {};
template <int dim, class Real>
struct IsSharp<dfsi::sim::SharpInterface<dim, Real>> : std::true_type {};
// Whether an interface policy (the type f of with_interface() is called with) is SIM.
template <class Form>
constexpr bool is_sharp = IsSharp<std::decay_t<Form>>::value;

// An observer of a run's steps that looks at nothing: the default of the examples' on_step.
struct NoObserver {
  template <class... Args>
  void operator()(const Args&...) const {}
};

// What an example sets for either family; the interface thickness is filled in per SPM form.
template <int dim>
struct InterfaceSettings {
  double length = 1;               // the body's diameter: the length scale of (3-29)
  double reynolds = 0;             // of (3-29), which needs it > 0, and of the calibrated thickness (0: Stokes flow)
  double cfl = 0.5;                // of (3-29)
  double thickness_factor = 0;     // ξ as a multiple of (3-29); 0: the form's own (1 for 2P, 1.3 for 1P)
  double xi_over_dx = 0;           // ξ in cells instead, if > 0
  bool calibrated = false;         // the form's calibrated thickness instead (spm/indicator.hpp)
  dfsi::spm::Parameters<dim> spm;  // density, gravity, penalty, …
  dfsi::sim::Parameters<dim> sim;  // density, gravity, ghost options; hybridisation is set by the method
};

// The CFL number of the step just taken, and a clear stop if the flow blew up: the examples'
// fixed-step loops would otherwise run on in NaN (a direct capacitance solve does not notice),
// and a study report the deviations of the steps before it.
template <class Flow>
double cfl_or_stop(const Flow& flow, double dt, double limit = 5) {
  const double cfl = flow.cfl(dt);
  if (!(cfl <= limit))
    dfsi::fail("the run blew up: CFL {:.3g} at t = {:.6g} (step {}), the limit is {:g}", cfl, flow.time(), flow.steps(), limit);
  return cfl;
}

// The parameters of method m's interface policy Form on grid g: SPM's with the thickness the
// settings ask for, or SIM's, hybridised or not by the method.
template <class Form, int dim>
auto interface_parameters(Interface m, const dfsi::grid::Grid<dim>& g, const InterfaceSettings<dim>& s) {
  if constexpr (is_sharp<Form>) {
    auto parameters = s.sim;
    parameters.ghost.hybridised = m == Interface::Sim;
    return parameters;
  } else {
    const double h = g.min_spacing();
    auto parameters = s.spm;
    parameters.reynolds = s.reynolds;  // the calibrated thickness's; (3-29) is given its own below
    parameters.interface_thickness = s.calibrated       ? 0.0
                                     : s.xi_over_dx > 0 ? s.xi_over_dx * h
                                                        : (s.thickness_factor > 0 ? s.thickness_factor : Form::thickness_factor) *
                                                              dfsi::spm::interface_thickness(h, s.length, s.reynolds, s.cfl);
    return parameters;
  }
}

// Calls f(form) with the interface policy of method m built on grid g, and returns its result.
template <int dim, class F>
decltype(auto) with_interface(Interface m, const dfsi::grid::Grid<dim>& g, const InterfaceSettings<dim>& s, F&& f) {
  return dfsi::methods::with_policies(m, [&](auto bundle) -> decltype(auto) {
    using Form = typename decltype(bundle)::type::template interface<dim>;
    Form form(g, interface_parameters<Form>(m, g, s));
    return f(form);
  });
}

// Calls f(solver) with a dfsi::Solver of method m on grid g, and returns its result.
template <int dim, class F>
decltype(auto) with_solver(Interface m, const dfsi::grid::Grid<dim>& g, const dfsi::grid::BoundaryConditions<dim>& boundaries,
                           double viscosity, const InterfaceSettings<dim>& s, F&& f) {
  return dfsi::methods::with_policies(m, [&](auto bundle) -> decltype(auto) {
    using Policies = typename decltype(bundle)::type;
    using Form = typename Policies::template interface<dim>;
    dfsi::Solver<dim, Policies> solver(g, boundaries, viscosity, interface_parameters<Form>(m, g, s));
    return f(solver);
  });
}

}  // namespace examples
