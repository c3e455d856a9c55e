// Steady flow past a fixed cylinder with SPM (two projections or one) or SIM (hybridised or with
// fresh nodes alone): drag against Dennis & Chang (1970); and two more cases of a cylinder, as
// subcommands (--help lists the options of each):
//   cylinder [--reynolds 20] [--cells 16] [--cfl 0.5] [--forcing-cfl 0] [--method spm-2p] [--pressure-ghost …] [--end 40]
//            [--upstream 8] [--downstream 24] [--half-height 8]
//   cylinder impulsive [--cells 32] [--method spm-2p] [--cfl 0.2] [--until 4.9]
//            the cylinder started impulsively at Re 1000 against Koumoutsakos & Leonard (1995),
//            C_D history (with SIM's pressure and friction parts) as CSV
//   cylinder moving-frame [--dim 2] [--cells 16] [--cells-a-step 0.25] [--reynolds 100] [--method sim] [--pressure-ghost
//   wall-momentum]
//            [--hybrid 0.5; 0 the thesis's blend, inf]: the Galilean check of cases/moving_frame.hpp;
//            moving-frame --sweep: D/dx 16, 32 × 0.05, 0.1, 0.25, 0.5 cells a step × SIM with the
//            wall-momentum ghost and the hybrid blends C_H = 0.5, 0, inf, with the extrapolated
//            ghost, fresh-only SIM and SPM, as CSV; with --dim 3 (a sphere) D/dx 8, 16 × 0.25, 0.5
//            cells a step × SIM, SPM 2P, SPM 1P
#include <string>

#include "dfsi/cases/bluff_body.hpp"
#include "dfsi/cases/moving_frame.hpp"
#include "dfsi/io/command_line.hpp"
#include "dfsi/io/reference_curve.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

namespace {

using namespace dfsi;

// Koumoutsakos & Leonard's curves for Re 1000 beside this file, in their time T = U t / R.
dfsi::io::ReferenceCurve koumoutsakos_leonard(const char* part) {
  return dfsi::io::ReferenceCurve(data_file(fmt::format("04-cylinder/kl1995_cylinder_cd{}_Re1000.dat", part)));
}

// Deviation of a history from a reference over the reference's range from T = 1 (before it the
// drag of an impulsive start is singular, C_D ~ T^(-1/2), and resolves no grid): largest and RMS.
struct Deviation {
  double largest = 0, rms = 0;
  int points = 0;
  void add(double value, double reference) {
    if (std::isnan(reference)) return;
    if (!std::isfinite(value)) value = INFINITY;  // a run that blew up
    largest = std::max(largest, std::abs(value - reference));
    rms += (value - reference) * (value - reference);
    ++points;
  }
  double root_mean_square() const { return points > 0 ? std::sqrt(rms / points) : NAN; }
};

// The cylinder started impulsively at Re 1000 until T = U t / R = until.
int impulsive(bluff_body::Case c, double end_T) {
  c.reynolds = 1000;
  c.end_time = end_T / 2;  // t U / D = T / 2
  // Short times: the wake is some 2.5 D long at T = 5, so a 12 × 12 D box (blockage 1/12) does.
  c.upstream = 4;
  c.downstream = 8;
  c.half_height = 6;
  const auto total = koumoutsakos_leonard(""), pressure = koumoutsakos_leonard("_pressure"),
             friction = koumoutsakos_leonard("_friction");
  io::CsvWriter csv(io::results_dir() /
                        fmt::format("impulsive_cylinder_{}_{}.csv", dfsi::methods::name(c.method), c.cells_per_diameter),
                    {"T", "cd", "cd_pressure", "cd_friction", "cd_kl", "cd_pressure_kl", "cd_friction_kl"});
  Deviation d_total, d_pressure, d_friction;
  const auto r = bluff_body::run(c, [&](double t, const bluff_body::Result& now) {
    const double T = 2 * t;
    csv.row({T, now.cd, now.cd_pressure, now.cd_viscous, total(T), pressure(T), friction(T)});
    if (T < 1) return;
    d_total.add(now.cd, total(T));
    if (std::isnan(now.cd_pressure) && std::isnan(now.cd_viscous)) return;  // SPM's volume integral has no parts
    d_pressure.add(now.cd_pressure, pressure(T));
    d_friction.add(now.cd_viscous, friction(T));
  });
  fmt::print(
      "impulsive cylinder Re 1000, D/dx = {}, CFL {:g}, {}: C_D(T = {:g}) = {:.4f} (K&L {:.4f}); from T = 1, |C_D - K&L| "
      "largest {:.4f}, RMS {:.4f}",
      c.cells_per_diameter, c.cfl, dfsi::methods::name(c.method), end_T, r.cd, total(end_T), d_total.largest,
      d_total.root_mean_square());
  if (d_pressure.points > 0)
    fmt::print("; pressure part largest {:.4f}, RMS {:.4f}; friction part largest {:.4f}, RMS {:.4f}", d_pressure.largest,
               d_pressure.root_mean_square(), d_friction.largest, d_friction.root_mean_square());
  fmt::print("; {} steps in {:.0f} s\nCSV in {}\n", r.steps, r.wall_seconds, csv.path().string());
  return 0;
}

void print(const moving_frame::Case& c, const moving_frame::Result& r) {
  std::string variant = c.method.interface == dfsi::methods::Interface::Sim
                            ? fmt::format(", {}, hybrid C_H {:g}", sim::name(c.pressure_ghost), c.hybrid_cells_a_step)
                        : c.method.interface == dfsi::methods::Interface::SimFresh
                            ? fmt::format(", {}", sim::name(c.pressure_ghost))
                            : "";
  if (dfsi::methods::is_sharp(c.method.interface))
    variant += c.sim_loads == sim::LoadsFrom::MomentumBalance ? ", loads by momentum balance" : ", loads from the tractions";
  fmt::print(
      "moving frame, {}, Re {:g}, D/dx = {}, {:g} cells a step, {}{}: moving − fixed C_D mean {:+.4f} (median {:+.4f}), "
      "spurious RMS {:.4f}, largest {:.4f}; fixed C_D at the end {:.4f}; the fluid's momentum gain, moving − fixed, {:+.4f}; "
      "{:.0f} s\n",
      c.dimension == 2 ? "cylinder" : "sphere", c.reynolds, c.cells_per_diameter, c.cells_per_step, dfsi::methods::name(c.method),
      variant, r.mean_difference, r.median_difference, r.spurious_rms, r.largest_difference, r.fixed_at_end(),
      r.fluid_momentum_difference, r.wall_seconds);
}

int moving(moving_frame::Case c, bool sweep) {
  if (sweep) {
    io::CsvWriter csv(io::results_dir() / (c.dimension == 2 ? "moving_frame.csv" : "moving_frame_sphere.csv"),
                      {"cells_per_diameter", "cells_per_step", "method", "pressure_ghost", "hybrid_cells_a_step",
                       "mean_difference", "median_difference", "spurious_rms", "largest_difference", "fixed_cd_end",
                       "wall_seconds"});
    using dfsi::methods::Interface;
    using Ghost = sim::PressureGhost;
    // the default blend, the thesis's and the spatial one
    const double blend = sim::GhostFluid<2>::Options{}.hybrid_cells_a_step, thesis = 0, spatial = INFINITY;
    struct Variant {
      Interface method;
      Ghost ghost;
      double hybrid_cells_a_step;
    };
    std::vector<Variant> variants{{Interface::Sim, Ghost::WallMomentum, blend},
                                  {Interface::Sim, Ghost::WallMomentum, thesis},
                                  {Interface::Sim, Ghost::WallMomentum, spatial},
                                  {Interface::Sim, Ghost::Extrapolated, blend},
                                  {Interface::SimFresh, Ghost::WallMomentum, blend},
                                  {Interface::Spm2P, Ghost::WallMomentum, blend},
                                  {Interface::Spm1P, Ghost::WallMomentum, blend}};
    std::vector<int> grids{16, 32};
    std::vector<double> steps{0.05, 0.1, 0.25, 0.5};  // at 0.75 the fixed run's convection blows up too
    if (c.dimension == 3) {  // the sphere: each method as it runs by default, on what fits in minutes a run
      variants = {variants[0], variants[5], variants[6]};
      grids = {8, 16};
      steps = {0.25, 0.5};
    }
    for (int cells : grids)
      for (double per_step : steps)
        for (const Variant& v : variants) {
          c.cells_per_diameter = cells;
          c.cells_per_step = per_step;
          c.method = v.method;
          c.pressure_ghost = v.ghost;
          c.hybrid_cells_a_step = v.hybrid_cells_a_step;
          const auto r = moving_frame::run(c);
          print(c, r);
          csv.row({double(cells), per_step, double(int(v.method)), double(int(v.ghost)), v.hybrid_cells_a_step, r.mean_difference,
                   r.median_difference, r.spurious_rms, r.largest_difference, r.fixed_at_end(), r.wall_seconds});
        }
    std::string codes;
    for (Interface m : dfsi::methods::all_interfaces) codes += fmt::format("{} {}, ", int(m), dfsi::methods::name(m));
    fmt::print("CSV in {} (method: {}pressure ghost: {} {}, {} {})\n", csv.path().string(), codes, int(Ghost::Extrapolated),
               sim::name(Ghost::Extrapolated), int(Ghost::WallMomentum), sim::name(Ghost::WallMomentum));
    return 0;
  }
  print(c, moving_frame::run(c));
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  CLI::App app{"Flow past a cylinder: steady drag against Dennis & Chang (1970), and two more cases as subcommands"};
  bluff_body::Case c;
  std::string method = "spm-2p", ghost = sim::name(c.pressure_ghost);
  app.add_option("--reynolds", c.reynolds, "Re = U D / ν")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::Range(2, 4096))->capture_default_str();
  app.add_option("--cfl", c.cfl, "U Δt / Δx")->check(CLI::PositiveNumber)->capture_default_str();
  dfsi::io::add_forcing_cfl(app, c.forcing_cfl);
  dfsi::io::add_method(app, method);
  auto add_ghost = [](CLI::App& a, std::string& name) {
    a.add_option("--pressure-ghost", name, "SIM's pressure ghost: by-motion, extrapolated, neumann or wall-momentum")
        ->check(CLI::IsMember({"by-motion", "extrapolated", "neumann", "wall-momentum"}))
        ->capture_default_str();
  };
  add_ghost(app, ghost);
  dfsi::io::add_sim_loads(app, c.sim_loads);
  app.add_option("--end", c.end_time, "the end time in D / U")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--upstream", c.upstream, "the inflow's distance from the centre, in D")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--downstream", c.downstream, "the outflow's distance from the centre, in D")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--half-height", c.half_height, "the lateral faces' distance from the centre, in D (they move with the stream)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  CLI::App* impulsive_app =
      app.add_subcommand("impulsive", "the cylinder started impulsively at Re 1000 (Koumoutsakos & Leonard 1995)");
  bluff_body::Case start;
  start.cells_per_diameter = 32;
  // The extrapolated central convection is stable to CFL 0.2 here and not at 0.25 (D/dx 32,
  // 2P): at Re 1000 viscosity no longer damps what it excites near the body, where |u| ≈ 2 U.
  start.cfl = 0.2;
  double until = 4.9;
  impulsive_app->add_option("--cells", start.cells_per_diameter, "cells per diameter")
      ->check(CLI::Range(2, 4096))
      ->capture_default_str();
  impulsive_app->add_option("--cfl", start.cfl, "U Δt / Δx")->check(CLI::PositiveNumber)->capture_default_str();
  impulsive_app->add_option("--until", until, "the end in T = U t / R")->check(CLI::PositiveNumber)->capture_default_str();
  dfsi::io::add_method(*impulsive_app, method);

  CLI::App* moving_app =
      app.add_subcommand("moving-frame",
                         "the Galilean check: a cylinder moving through fluid at rest and a fixed one in a stream");
  moving_frame::Case frame;
  std::string frame_method = "sim", frame_ghost = sim::name(frame.pressure_ghost);
  bool sweep = false;
  moving_app->add_option("--dim", frame.dimension, "2: a cylinder, 3: a sphere (in an 8 × 4 × 4 box)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  moving_app->add_option("--cells", frame.cells_per_diameter, "cells per diameter")
      ->check(CLI::Range(2, 4096))
      ->capture_default_str();
  moving_app->add_option("--cells-a-step", frame.cells_per_step, "V Δt / Δx")->check(CLI::PositiveNumber)->capture_default_str();
  moving_app->add_option("--reynolds", frame.reynolds, "V D / ν")->check(CLI::PositiveNumber)->capture_default_str();
  dfsi::io::add_method(*moving_app, frame_method);
  add_ghost(*moving_app, frame_ghost);
  dfsi::io::add_hybrid_blend(*moving_app, frame.hybrid_cells_a_step);
  dfsi::io::add_sim_loads(*moving_app, frame.sim_loads);
  moving_app->add_flag("--sweep", sweep, "the whole check over grids, steps and methods, as CSV");
  CLI11_PARSE(app, argc, argv);

  const auto parsed = dfsi::methods::parse_method(method);
  if (impulsive_app->parsed()) {
    start.method = parsed;
    return impulsive(start, until);
  }
  if (moving_app->parsed()) {
    frame.method = dfsi::methods::parse_method(frame_method);
    frame.pressure_ghost = sim::parse_pressure_ghost(frame_ghost);
    return moving(frame, sweep);
  }
  c.method = parsed;
  c.pressure_ghost = sim::parse_pressure_ghost(ghost);
  const auto r = bluff_body::run(c);
  const double ref = bluff_body::reference_cd(c.reynolds);
  fmt::print("cylinder Re {:g}, D/dx = {}, CFL {:g}{}, {}: C_D = {:.4f}", c.reynolds, c.cells_per_diameter, c.cfl,
             c.forcing_cfl > 0 ? fmt::format(" (forcing CFL {:g})", c.forcing_cfl) : "", dfsi::methods::name(c.method), r.cd);
  if (!std::isnan(ref)) fmt::print(" (Dennis & Chang {:.3f}, {:+.1f}%)", ref, 100 * (r.cd / ref - 1));
  fmt::print(", C_L = {:.1e}, drift {:+.1e}, mean C_D over the last quarter {:.4f}", r.cl, r.drift, r.cd_mean);
  if (std::isfinite(r.cd_pressure))
    fmt::print(" (tractions {:.4f}: pressure {:.4f}, viscous {:.4f})", r.cd_pressure + r.cd_viscous, r.cd_pressure, r.cd_viscous);
  if (r.xi_over_dx > 0) fmt::print(", xi/dx = {:.3f}", r.xi_over_dx);
  fmt::print(", {} steps in {:.1f} s\n", r.steps, r.wall_seconds);
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "cylinder: {}\n", e.what());
  return 1;
}
