// Steady flow past a fixed cylinder with SPM (two projections or one) or SIM (hybridised or with
// fresh nodes alone): drag against Dennis & Chang (1970).
//   usage: cylinder [Re = 20] [cells per diameter = 16] [CFL = 0.5] [xi/dx, 0 = (3-29)] [2p|1p|sim|sim-fresh|2p-cal|1p-cal]
//                   [SIM's pressure ghost: extrapolated|neumann|wall-momentum] [end time = 40]
//          cylinder impulsive [cells per diameter = 32] [2p|1p|sim|sim-fresh] [CFL = 0.2] [T = Ut/R to 4.9]
//                   the cylinder started impulsively at Re 1000 against Koumoutsakos & Leonard
//                   (1995), C_D history (with SIM's pressure and friction parts) as CSV
//          cylinder moving-frame [cells per diameter = 16] [cells crossed a step = 0.25] [2p|1p|sim|sim-fresh]
//                   [SIM's pressure ghost = wall-momentum] [SIM's hybrid C_H = 0.25; 0 the thesis's, inf]:
//                   the Galilean check of moving_frame.hpp
//          cylinder moving-frame sweep: D/dx 16, 32 × 0.05, 0.1, 0.25, 0.5 cells a step × SIM with the
//                   wall-momentum ghost and the hybrid blends C_H = 0.25, 0, inf, with the
//                   extrapolated ghost, fresh-only SIM and SPM, as CSV
#include <cstdlib>
#include <string>

#include "bluff_body.hpp"
#include "dfsi/io/reference_curve.hpp"
#include "moving_frame.hpp"

namespace {

using namespace dfsi;

// Koumoutsakos & Leonard's curves for Re 1000 beside this file, in their time T = U t / R.
dfsi::io::ReferenceCurve koumoutsakos_leonard(const char* part) {
  return dfsi::io::ReferenceCurve(std::filesystem::path(DFSI_SOURCE_DIR) / "examples/04-cylinder" /
                                  fmt::format("kl1995_cylinder_cd{}_Re1000.dat", part));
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

int impulsive(int argc, char** argv) {
  bluff_body::Case c;
  c.reynolds = 1000;
  c.cells_per_diameter = argc > 2 ? std::atoi(argv[2]) : 32;
  c.method = argc > 3 ? examples::parse_interface(argv[3]) : examples::Interface::Spm2P;
  // The extrapolated central convection is stable to CFL 0.2 here and not at 0.25 (D/dx 32,
  // 2P): at Re 1000 viscosity no longer damps what it excites near the body, where |u| ≈ 2 U.
  c.cfl = argc > 4 ? std::atof(argv[4]) : 0.2;
  const double end_T = argc > 5 ? std::atof(argv[5]) : 4.9;
  c.end_time = end_T / 2;  // t U / D = T / 2
  // Short times: the wake is some 2.5 D long at T = 5, so a 12 × 12 D box (blockage 1/12) does.
  c.upstream = 4;
  c.downstream = 8;
  c.half_height = 6;
  const auto total = koumoutsakos_leonard(""), pressure = koumoutsakos_leonard("_pressure"),
             friction = koumoutsakos_leonard("_friction");
  io::CsvWriter csv(io::results_dir() /
                        fmt::format("impulsive_cylinder_{}_{}.csv", examples::command_name(c.method), c.cells_per_diameter),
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
      c.cells_per_diameter, c.cfl, examples::command_name(c.method), end_T, r.cd, total(end_T), d_total.largest,
      d_total.root_mean_square());
  if (d_pressure.points > 0)
    fmt::print("; pressure part largest {:.4f}, RMS {:.4f}; friction part largest {:.4f}, RMS {:.4f}", d_pressure.largest,
               d_pressure.root_mean_square(), d_friction.largest, d_friction.root_mean_square());
  fmt::print("; {} steps in {:.0f} s\nCSV in {}\n", r.steps, r.wall_seconds, csv.path().string());
  return 0;
}

void print(const moving_frame::Case& c, const moving_frame::Result& r) {
  const std::string variant = c.method == examples::Interface::Sim
                                  ? fmt::format(", {}, hybrid C_H {:g}", sim::name(c.pressure_ghost), c.hybrid_cells_a_step)
                              : c.method == examples::Interface::SimFresh ? fmt::format(", {}", sim::name(c.pressure_ghost))
                                                                          : "";
  fmt::print(
      "moving frame Re {:g}, D/dx = {}, {:g} cells a step, {}{}: moving − fixed C_D mean {:+.4f}, spurious RMS {:.4f}, "
      "largest {:.4f}; fixed C_D at the end {:.4f}; {:.0f} s\n",
      c.reynolds, c.cells_per_diameter, c.cells_per_step, examples::command_name(c.method), variant, r.mean_difference,
      r.spurious_rms, r.largest_difference, r.fixed_at_end(), r.wall_seconds);
}

int moving(int argc, char** argv) {
  moving_frame::Case c;
  if (argc > 2 && std::string(argv[2]) == "sweep") {
    io::CsvWriter csv(io::results_dir() / "moving_frame.csv",
                      {"cells_per_diameter", "cells_per_step", "method", "pressure_ghost", "hybrid_cells_a_step",
                       "mean_difference", "spurious_rms", "largest_difference", "fixed_cd_end", "wall_seconds"});
    using examples::Interface;
    using Ghost = sim::PressureGhost;
    const double thesis = 0, spatial = INFINITY, bounded = sim::GhostFluid<2>::Options{}.hybrid_cells_a_step;
    struct Variant {
      Interface method;
      Ghost ghost;
      double hybrid_cells_a_step;
    };
    const std::vector<Variant> variants{{Interface::Sim, Ghost::WallMomentum, bounded},
                                        {Interface::Sim, Ghost::WallMomentum, thesis},
                                        {Interface::Sim, Ghost::WallMomentum, spatial},
                                        {Interface::Sim, Ghost::Extrapolated, bounded},
                                        {Interface::SimFresh, Ghost::WallMomentum, bounded},
                                        {Interface::Spm2P, Ghost::WallMomentum, bounded},
                                        {Interface::Spm1P, Ghost::WallMomentum, bounded}};
    for (int cells : {16, 32})
      for (double per_step : {0.05, 0.1, 0.25, 0.5})  // at 0.75 the fixed run's convection blows up too
        for (const Variant& v : variants) {
          c.cells_per_diameter = cells;
          c.cells_per_step = per_step;
          c.method = v.method;
          c.pressure_ghost = v.ghost;
          c.hybrid_cells_a_step = v.hybrid_cells_a_step;
          const auto r = moving_frame::run(c);
          print(c, r);
          csv.row({double(cells), per_step, double(int(v.method)), double(int(v.ghost)), v.hybrid_cells_a_step, r.mean_difference,
                   r.spurious_rms, r.largest_difference, r.fixed_at_end(), r.wall_seconds});
        }
    fmt::print("CSV in {} (method: 0 2P, 1 1P, 2 SIM, 3 SIM fresh only; pressure ghost: 1 extrapolated, 3 wall momentum)\n",
               csv.path().string());
    return 0;
  }
  if (argc > 2) c.cells_per_diameter = std::atoi(argv[2]);
  if (argc > 3) c.cells_per_step = std::atof(argv[3]);
  if (argc > 4) c.method = examples::parse_interface(argv[4]);
  if (argc > 5) c.pressure_ghost = sim::parse_pressure_ghost(argv[5]);
  if (argc > 6) c.hybrid_cells_a_step = std::atof(argv[6]);
  print(c, moving_frame::run(c));
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc > 1 && std::string(argv[1]) == "impulsive") return impulsive(argc, argv);
  if (argc > 1 && std::string(argv[1]) == "moving-frame") return moving(argc, argv);
  bluff_body::Case c;
  if (argc > 1) c.reynolds = std::atof(argv[1]);
  if (argc > 2) c.cells_per_diameter = std::atoi(argv[2]);
  if (argc > 3) c.cfl = std::atof(argv[3]);
  if (argc > 4) c.xi_over_dx = std::atof(argv[4]);
  const examples::Method method = argc > 5 ? examples::parse_method(argv[5]) : examples::Method{};
  c.method = method.interface;
  c.calibrated = method.calibrated;
  if (method.xi_over_dx > 0) c.xi_over_dx = method.xi_over_dx;
  if (argc > 6) c.pressure_ghost = dfsi::sim::parse_pressure_ghost(argv[6]);
  if (argc > 7) c.end_time = std::atof(argv[7]);
  const auto r = bluff_body::run(c);
  const double ref = bluff_body::reference_cd(c.reynolds);
  fmt::print("cylinder Re {:g}, D/dx = {}, CFL {:g}, {}: C_D = {:.4f}", c.reynolds, c.cells_per_diameter, c.cfl,
             examples::name(method), r.cd);
  if (!std::isnan(ref)) fmt::print(" (Dennis & Chang {:.3f}, {:+.1f}%)", ref, 100 * (r.cd / ref - 1));
  fmt::print(", C_L = {:.1e}, drift {:+.1e}", r.cl, r.drift);
  if (std::isfinite(r.cd_pressure)) fmt::print(" (pressure {:.4f}, viscous {:.4f})", r.cd_pressure, r.cd_viscous);
  if (r.xi_over_dx > 0) fmt::print(", xi/dx = {:.3f}", r.xi_over_dx);
  fmt::print(", {} steps in {:.1f} s\n", r.steps, r.wall_seconds);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
