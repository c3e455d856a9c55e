#pragma once
// Command-line options for a program's method, with CLI11 (header only; a program that includes
// this needs CLI11, Debian's libcli11-dev): the library's names (dfsi/methods.hpp), refused as
// they are parsed when misspelt, one or a comma-separated list.
#include <CLI/CLI.hpp>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "dfsi/methods.hpp"

namespace dfsi::io {

inline const char* method_help() {
  return "spm-2p, spm-1p, sim or sim-fresh; SPM's with -cal (the calibrated thickness) or -xi<ξ/Δx> (a fixed one), "
         "as spm-2p-cal, spm-1p-xi0.5";
}

inline CLI::Validator method_name() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          dfsi::methods::parse_method(text);
          return std::string();
        } catch (const dfsi::Error& e) {
          return std::string(e.what());
        }
      },
      "METHOD");
}

// --method NAME (or another flag) into `name`.
inline CLI::Option* add_method(CLI::App& app, std::string& name, const std::string& flag = "--method") {
  return app.add_option(flag, name, method_help())->check(method_name())->capture_default_str();
}
// --methods A,B,… into `names`.
inline CLI::Option* add_methods(CLI::App& app, std::vector<std::string>& names) {
  return app.add_option("--methods", names, std::string("a list: ") + method_help())
      ->delimiter(',')
      ->check(method_name())
      ->capture_default_str();
}
// --forcing-cfl C into `value`: SPM's forcing measured over the step of CFL number C
// (spm::Parameters::forcing_time = C Δx / U), whatever the step; 0, each step's own.
inline CLI::Option* add_forcing_cfl(CLI::App& app, double& value) {
  return app
      .add_option("--forcing-cfl", value,
                  "SPM: force as a step of this CFL number would, whatever the step (0: each step's own, the thesis's)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

// --hybrid C_H into `value`: SIM's hybrid blend (sim::GhostFluidOptions::hybrid_cells_a_step),
// inf accepted.
inline CLI::Option* add_hybrid_blend(CLI::App& app, double& value) {
  return app
      .add_option("--hybrid", value,
                  "SIM's hybrid blend C_H: the thesis's where a moving body crosses C_H cells a step or more, fading to the "
                  "spatial one below (0: the thesis's, inf: the spatial)")
      ->check(CLI::Range(0.0, std::numeric_limits<double>::infinity()))
      ->capture_default_str();
}

// --sim-loads tractions|momentum into `value`: what SIM reads its bodies' loads from
// (sim::LoadsFrom).
inline CLI::Option* add_sim_loads(CLI::App& app, sim::LoadsFrom& value) {
  const std::map<std::string, sim::LoadsFrom> names{{"tractions", sim::LoadsFrom::Tractions},
                                                    {"momentum", sim::LoadsFrom::MomentumBalance}};
  return app
      .add_option("--sim-loads", value,
                  "SIM's loads: tractions (at the wall) or momentum (the momentum balance of the fluid around the body)")
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case).description("tractions|momentum"))
      ->default_str(value == sim::LoadsFrom::Tractions ? "tractions" : "momentum");
}

}  // namespace dfsi::io
