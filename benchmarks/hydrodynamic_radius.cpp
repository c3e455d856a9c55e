// The hydrodynamic radius of a body in a periodic array (hydrodynamic_radius.hpp): a_h/a − 1,
// the interface's error in radius.
//   usage: hydrodynamic_radius <2|3> <cells per diameter> <2p|1p> <ξ/Δx,… (0: calibrated)> <σ,…> [L/d = 3] [csv]
//            SPM, for each interface thickness ξ/Δx and viscous Courant number σ = ν Δt / Δx², the
//            number through which the step enters a diffuse interface's error (Luo et al.:
//            √(ν Δt)/ξ); appends to build/results/hydrodynamic_radius.csv
//          hydrodynamic_radius drag <2|3> <cells per diameter,…> <methods,…> <σ> [Re = 0.1] [L/d = 3]
//            each method (2p, 1p, 2p-cal, 1p-cal, sim, sim-fresh) at the particle Reynolds number
//            Re = U d / ν: the drag's error against the array's Stokes drag on the exact body;
//            appends to build/results/array_drag.csv
#include <cstdlib>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "hydrodynamic_radius.hpp"

namespace {

using namespace dfsi;
using hydrodynamic_radius::Result;
using hydrodynamic_radius::run;

std::vector<std::string> items(const std::string& text) {
  const auto v = examples::split(text);
  if (v.empty()) fail("hydrodynamic_radius: an empty list '{}'", text);
  return v;
}
std::vector<double> list(const std::string& text) {
  std::vector<double> v;
  for (const auto& item : items(text)) v.push_back(std::atof(item.c_str()));
  return v;
}

// Each method's drag at Re on each grid, against the array's Stokes drag.
int drag(int argc, char** argv) {
  if (argc < 6) fail("usage: hydrodynamic_radius drag <2|3> <cells per diameter,...> <methods,...> <sigma> [Re = 0.1] [L/d = 3]");
  const int dim = std::atoi(argv[2]);
  const auto cells = list(argv[3]);
  const auto methods = items(argv[4]);
  const double sigma = std::atof(argv[5]), reynolds = argc > 6 ? std::atof(argv[6]) : 0.1,
               side = argc > 7 ? std::atof(argv[7]) : 3;
  if (!(reynolds > 0)) fail("hydrodynamic_radius drag: Re > 0, not '{}'", argv[6]);
  io::CsvWriter csv(io::results_dir() / "array_drag.csv",
                    {"dim", "method", "cells_per_diameter", "box", "sigma", "reynolds", "mean_velocity", "drag_error",
                     "radius_error", "steps", "wall_seconds"},
                    true);
  for (double n : cells)
    for (const auto& text : methods) {
      const auto method = examples::parse_method(text);
      const Result r = dim == 2 ? run<2>(int(n), method, sigma, side, reynolds) : run<3>(int(n), method, sigma, side, reynolds);
      csv.row(std::vector<std::string>{std::to_string(dim), examples::name(method), fmt::format("{:g}", n),
                                       fmt::format("{:g}", side), fmt::format("{:g}", sigma), fmt::format("{:g}", reynolds),
                                       fmt::format("{:.10g}", r.mean_velocity), fmt::format("{:.6f}", r.drag_error),
                                       fmt::format("{:.6f}", r.radius_error), std::to_string(r.steps),
                                       fmt::format("{:.1f}", r.wall_seconds)});
      fmt::print(stderr, "{}D {} d/dx {:g} sigma {:g} Re {:g}: drag {:+.2f}% from the array's Stokes drag ({} steps, {:.1f} s)\n",
                 dim, examples::label(method), n, sigma, reynolds, 100 * r.drag_error, r.steps, r.wall_seconds);
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc > 1 && std::string(argv[1]) == "drag") return drag(argc, argv);
  if (argc < 6)
    fail("usage: hydrodynamic_radius <2|3> <cells per diameter> <2p|1p> <xi/dx,... (0: calibrated)> <sigma,...> [L/d = 3] [csv]");
  const int dim = std::atoi(argv[1]), cells = std::atoi(argv[2]);
  const auto form = examples::parse_interface(argv[3]);
  if (examples::is_sim(form)) fail("hydrodynamic_radius: SPM forms only (2p, 1p); 'drag' compares SIM");
  const auto xis = list(argv[4]), sigmas = list(argv[5]);
  const double side = argc > 6 ? std::atof(argv[6]) : 3;
  const auto path = argc > 7 ? std::filesystem::path(argv[7]) : io::results_dir() / "hydrodynamic_radius.csv";
  io::CsvWriter csv(path,
                    {"dim", "form", "cells_per_diameter", "box", "xi_over_dx", "sigma", "mean_velocity", "radius_error", "steps",
                     "wall_seconds"},
                    true);
  for (double sigma : sigmas)
    for (double xi : xis) {
      const examples::Method method{form, !(xi > 0), xi > 0 ? xi : 0};  // 0: calibrated
      const Result r = dim == 2 ? run<2>(cells, method, sigma, side) : run<3>(cells, method, sigma, side);
      csv.row(std::vector<std::string>{std::to_string(dim), examples::command_name(form), std::to_string(cells),
                                       fmt::format("{:g}", side), fmt::format("{:g}", xi), fmt::format("{:g}", sigma),
                                       fmt::format("{:.10g}", r.mean_velocity), fmt::format("{:.6f}", r.radius_error),
                                       std::to_string(r.steps), fmt::format("{:.1f}", r.wall_seconds)});
      fmt::print(stderr, "{}D {} d/dx {} xi/dx {:g} sigma {:g}: a_h/a - 1 = {:+.4f} ({} steps, {:.1f} s)\n", dim,
                 examples::command_name(form), cells, xi, sigma, r.radius_error, r.steps, r.wall_seconds);
    }
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "hydrodynamic_radius: {}\n", e.what());
  return 1;
}
