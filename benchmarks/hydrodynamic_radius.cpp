// The hydrodynamic radius of a body in a periodic array (cases/hydrodynamic_radius.hpp): a_h/a − 1,
// the interface's error in radius.
//   hydrodynamic_radius radius --dim 2 --cells 8 --method spm-2p --xi 0.1,0.25 --sigma 0.01,0.1
//            SPM, for each interface thickness ξ/Δx (0: calibrated) and viscous Courant number
//            σ = ν Δt / Δx², the number through which the step enters a diffuse interface's error
//            (Luo et al.: √(ν Δt)/ξ); appends to build/results/hydrodynamic_radius.csv
//   hydrodynamic_radius drag --dim 3 --cells 8,16 --methods spm-2p,spm-2p-cal,sim --sigma 0.5
//            each method at the particle Reynolds number Re = U d / ν (--reynolds, 0.1): the drag's
//            error against the array's Stokes drag on the exact body; appends to build/results/array_drag.csv
//   both take --box (L/d, 3) and --penalty (SPM 1P's η); --help lists the options.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dfsi/cases/hydrodynamic_radius.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

namespace {

using namespace dfsi;
using hydrodynamic_radius::Result;
using hydrodynamic_radius::run;

struct Options {
  int dim = 2;
  std::vector<int> cells{8};
  std::vector<std::string> methods{"spm-2p"};
  std::vector<double> xis{0}, sigmas{0.1};
  double reynolds = 0.1, side = 3;
  double penalty = spm::Parameters<2>{}.penalty;  // SPM 1P's η
  std::string csv;
};

// Each method's drag at Re on each grid, against the array's Stokes drag.
void drag(const Options& o) {
  io::CsvWriter csv(io::results_dir() / "array_drag.csv",
                    {"dim", "method", "cells_per_diameter", "box", "sigma", "reynolds", "penalty", "mean_velocity", "drag_error",
                     "radius_error", "steps", "wall_seconds"},
                    true);
  const double sigma = o.sigmas.front(), reynolds = o.reynolds, side = o.side;
  for (int n : o.cells)
    for (const auto& text : o.methods) {
      const auto method = dfsi::methods::parse_method(text);
      const Result r =
          o.dim == 2 ? run<2>(n, method, sigma, side, reynolds, o.penalty) : run<3>(n, method, sigma, side, reynolds, o.penalty);
      csv.row(std::vector<std::string>{std::to_string(o.dim), dfsi::methods::name(method), std::to_string(n),
                                       fmt::format("{:g}", side), fmt::format("{:g}", sigma), fmt::format("{:g}", reynolds),
                                       fmt::format("{:g}", o.penalty), fmt::format("{:.10g}", r.mean_velocity),
                                       fmt::format("{:.6f}", r.drag_error), fmt::format("{:.6f}", r.radius_error),
                                       std::to_string(r.steps), fmt::format("{:.1f}", r.wall_seconds)});
      fmt::print(stderr, "{}D {} d/dx {} sigma {:g} Re {:g}: drag {:+.2f}% from the array's Stokes drag ({} steps, {:.1f} s)\n",
                 o.dim, dfsi::methods::label(method), n, sigma, reynolds, 100 * r.drag_error, r.steps, r.wall_seconds);
    }
}

// The radius error for each ξ/Δx and σ of one SPM form in Stokes flow.
void radius(const Options& o) {
  const auto form = dfsi::methods::parse_interface(o.methods.front());
  if (dfsi::methods::is_sharp(form)) fail("hydrodynamic_radius radius: SPM forms only (spm-2p, spm-1p); 'drag' compares SIM");
  const int cells = o.cells.front();
  const auto path = o.csv.empty() ? io::results_dir() / "hydrodynamic_radius.csv" : std::filesystem::path(o.csv);
  io::CsvWriter csv(path,
                    {"dim", "form", "cells_per_diameter", "box", "xi_over_dx", "sigma", "penalty", "mean_velocity",
                     "radius_error", "steps", "wall_seconds"},
                    true);
  for (double sigma : o.sigmas)
    for (double xi : o.xis) {
      const dfsi::methods::Method method{form, !(xi > 0), xi > 0 ? xi : 0};  // 0: calibrated
      const Result r =
          o.dim == 2 ? run<2>(cells, method, sigma, o.side, 0, o.penalty) : run<3>(cells, method, sigma, o.side, 0, o.penalty);
      csv.row(std::vector<std::string>{std::to_string(o.dim), dfsi::methods::name(form), std::to_string(cells),
                                       fmt::format("{:g}", o.side), fmt::format("{:g}", xi), fmt::format("{:g}", sigma),
                                       fmt::format("{:g}", o.penalty), fmt::format("{:.10g}", r.mean_velocity),
                                       fmt::format("{:.6f}", r.radius_error), std::to_string(r.steps),
                                       fmt::format("{:.1f}", r.wall_seconds)});
      fmt::print(stderr, "{}D {} d/dx {} xi/dx {:g} sigma {:g}: a_h/a - 1 = {:+.4f} ({} steps, {:.1f} s)\n", o.dim,
                 dfsi::methods::name(form), cells, xi, sigma, r.radius_error, r.steps, r.wall_seconds);
    }
}

}  // namespace

int main(int argc, char** argv) try {
  CLI::App app{"The hydrodynamic radius and the drag of a body in a periodic array"};
  app.require_subcommand(1);
  Options o;
  auto common = [&](CLI::App* c) {
    c->add_option("--dim", o.dim, "2 or 3")->check(CLI::IsMember({2, 3}));
    c->add_option("--cells", o.cells, "cells per diameter (drag: a list)")->delimiter(',');
    c->add_option("--box", o.side, "the array's period L/d")->check(CLI::PositiveNumber);
    c->add_option("--penalty", o.penalty, "SPM 1P's penalty η")->check(CLI::PositiveNumber)->capture_default_str();
  };
  CLI::App* r = app.add_subcommand("radius", "SPM's error in radius against ξ/Δx and σ (Stokes flow)");
  common(r);
  r->add_option("--method", o.methods, "spm-2p or spm-1p")->expected(1);
  r->add_option("--xi", o.xis, "ξ/Δx, a list (0: the calibrated thickness)")->delimiter(',');
  r->add_option("--sigma", o.sigmas, "σ = ν Δt / Δx², a list")->delimiter(',');
  r->add_option("--csv", o.csv, "the CSV appended to (build/results/hydrodynamic_radius.csv)");
  CLI::App* d = app.add_subcommand("drag", "each method's drag against the array's Stokes drag");
  common(d);
  d->add_option("--methods", o.methods, "a list: spm-2p, spm-1p, spm-2p-cal, spm-1p-xi0.5, sim, sim-fresh")->delimiter(',');
  d->add_option("--sigma", o.sigmas, "σ = ν Δt / Δx²")->expected(1)->check(CLI::PositiveNumber);
  d->add_option("--reynolds", o.reynolds, "the particle Reynolds number U d / ν")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  if (r->parsed()) radius(o);
  else drag(o);
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "hydrodynamic_radius: {}\n", e.what());
  return 1;
}
