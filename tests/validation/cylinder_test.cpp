// Fixed cylinder at Re 20 and 40 with SPM (two projections): drag at three resolutions against
// Dennis & Chang (1970), and the trends of the thesis's Figures 3-3b (drag grows with ξ) and
// 3-5 (drag falls with CFL), written as tables.
#include <catch2/catch.hpp>

#include <map>

#include "dfsi/cases/bluff_body.hpp"
#include "dfsi/cases/moving_frame.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

// The lateral free-stream boundaries at ±8 D confine the flow (blockage 1/16): SPM 2P converges
// to about 6% above the unbounded drag, so the gate is 10% against Dennis & Chang, and the two
// SPM forms must agree with each other within 3% on the finest grid.
TEST_CASE("Cylinder drag with SPM 1P and 2P at three resolutions is within 10 percent of Dennis and Chang (1970)",
          "[validation][cylinder]") {
  std::map<std::pair<bool, double>, double> finest;
  dfsi::io::CsvWriter csv(dfsi::io::results_dir() / "cylinder_spm_drag.csv",
                          {"projections", "reynolds", "cells_per_diameter", "dx", "dt", "xi_over_dx", "cd", "cd_reference",
                           "relative_error", "wall_seconds"});
  for (bool one : {false, true})
    for (double re : {20.0, 40.0}) {
      std::vector<double> errors;
      for (int ppd : {8, 12, 16}) {
        bluff_body::Case c;
        c.reynolds = re;
        c.cells_per_diameter = ppd;
        c.method = one ? dfsi::methods::Interface::Spm1P : dfsi::methods::Interface::Spm2P;
        const auto r = bluff_body::run(c);
        const double ref = bluff_body::reference_cd(re), error = r.cd / ref - 1;
        csv.row({one ? 1.0 : 2.0, re, double(ppd), 1.0 / ppd, c.cfl / ppd, r.xi_over_dx, r.cd, ref, error, r.wall_seconds});
        fmt::print("cylinder SPM {}P Re {:g} D/dx {:2d}: C_D {:.4f} (reference {:.3f}, {:+.1f}%) in {:.1f} s\n", one ? 1 : 2, re,
                   ppd, r.cd, ref, 100 * error, r.wall_seconds);
        errors.push_back(std::abs(error));
        finest[{one, re}] = r.cd;
      }
      CHECK(errors.back() < 0.10);
    }
  for (double re : {20.0, 40.0}) CHECK(std::abs(finest[{true, re}] / finest[{false, re}] - 1) < 0.03);
}

TEST_CASE("SPM drag grows with the interface thickness and falls with the CFL number", "[validation][cylinder]") {
  dfsi::io::CsvWriter csv(dfsi::io::results_dir() / "cylinder_spm2p_trends.csv",
                          {"study", "reynolds", "cfl", "xi_over_dx", "cd"});
  std::vector<double> by_xi, by_cfl;
  for (double xi : {0.25, 0.5, 1.0, 2.0}) {
    bluff_body::Case c;
    c.cells_per_diameter = 10;
    c.end_time = 25;
    c.method.xi_over_dx = xi;
    by_xi.push_back(bluff_body::run(c).cd);
    csv.row({0, c.reynolds, c.cfl, xi, by_xi.back()});
    fmt::print("xi/dx {:.2f}: C_D {:.4f}\n", xi, by_xi.back());
  }
  for (double cfl : {0.1, 0.2, 0.4, 0.8}) {
    bluff_body::Case c;
    c.cells_per_diameter = 10;
    c.end_time = 25;
    c.cfl = cfl;
    c.method.xi_over_dx = 1.0;
    by_cfl.push_back(bluff_body::run(c).cd);
    csv.row({1, c.reynolds, cfl, 1.0, by_cfl.back()});
    fmt::print("CFL {:.2f}: C_D {:.4f}\n", cfl, by_cfl.back());
  }
  for (std::size_t i = 1; i < by_xi.size(); ++i) CHECK(by_xi[i] > by_xi[i - 1]);
  CHECK(by_cfl.back() < by_cfl.front());
}

// The trend of Figure 3-5 is the forcing's: forcing each step as a whole, C_D rises by 0.04–0.05
// for each halving of CFL 0.4 → 0.1 (D/Δx 8, Re 20, ξ = 0.25 Δx). Measured over the step of
// CFL 0.4 (spm::Parameters::forcing_time), it converges at first order (0.44 for 2P, 0.49 for
// 1P measured to t = 40) and moves a third as far.
TEST_CASE("With a forcing time SPM's cylinder drag converges in the step", "[validation][cylinder]") {
  for (auto form : {dfsi::methods::Interface::Spm2P, dfsi::methods::Interface::Spm1P}) {
    auto drag = [&](double cfl, double forcing_cfl) {
      bluff_body::Case c;
      c.cells_per_diameter = 8;
      c.end_time = 25;
      c.cfl = cfl;
      c.forcing_cfl = forcing_cfl;
      c.method = dfsi::methods::Method(form, false, 0.25);
      return bluff_body::run(c).cd;
    };
    const double own = drag(0.1, 0), start = drag(0.4, 0.4), half = drag(0.2, 0.4), quarter = drag(0.1, 0.4);
    const double ratio = (quarter - half) / (half - start);
    fmt::print(
        "{}: C_D at CFL 0.4, 0.2, 0.1 with the forcing of CFL 0.4: {:.4f} {:.4f} {:.4f} (ratio {:.2f}); "
        "each step its own at 0.1: {:.4f}\n",
        dfsi::methods::name(dfsi::methods::Method(form)), start, half, quarter, ratio, own);
    CHECK(ratio > 0);
    CHECK(ratio < 0.6);
    CHECK(std::abs(quarter - start) < 0.5 * std::abs(own - start));
  }
}

// SIM on the same cylinder (D/Δx = 8, Re 20): the drag (its default loads, the momentum
// balance) within 4% of the converged drag in this domain, confined at ±8 D (SPM 2P's limit,
// about 2.20; Dennis & Chang's unconfined 2.045), and the tractions' pressure and viscous parts,
// which read less.
TEST_CASE("SIM cylinder drag: pressure and viscous parts", "[validation][sim]") {
  bluff_body::Case c;
  c.reynolds = 20;
  c.cells_per_diameter = 8;
  c.method = dfsi::methods::Interface::Sim;
  const auto r = bluff_body::run(c);
  const double confined = 2.20;  // examples/04-cylinder/README.md
  const double tractions = r.cd_pressure + r.cd_viscous;
  fmt::print("cylinder SIM Re 20 D/dx 8: C_D {:.4f} (tractions {:.4f}: pressure {:.4f}, viscous {:.4f}) in {:.1f} s\n", r.cd,
             tractions, r.cd_pressure, r.cd_viscous, r.wall_seconds);
  CHECK(std::abs(r.cd / confined - 1) < 0.04);  // measured 2.2560, +2.5%
  CHECK(tractions < r.cd);                      // 2.1118
  CHECK(r.cd_pressure > 0);
  CHECK(r.cd_viscous > 0.2 * tractions);  // measured 0.33 of the total
}

// The drag as the momentum the flow loses through the faces of a box of cells around the body,
// at steady state: −∮ (u u_x + p e_x − ν (∇u_x + ∂u/∂x)) · n dS (ρ = 1), by face averages and
// differences, independent of sim/momentum_balance.hpp's region and weights.
template <class Flow>
double box_drag(const Flow& flow, double up, double down, double side) {
  const auto& g = flow.grid();
  const auto& u = flow.velocity();
  const auto& p = flow.pressure();
  const double h = g.spacing(0), nu = flow.viscosity();
  auto face = [&](int axis, double x) { return int(std::lround((x - g.lower(axis)) / h)); };
  const int lo[2] = {face(0, -up), face(1, -side)}, hi[2] = {face(0, down), face(1, side)};
  double F = 0;
  // the face between (i, j) − e_axis and (i, j), outward normal sign e_axis
  auto outflow = [&](int axis, int i, int j, int sign) {
    const int di = axis == 0, dj = axis == 1;
    auto mean = [&](const auto& f) { return (f(i, j) + f(i - di, j - dj)) / 2; };
    const double dux_dn = (u[0](i, j) - u[0](i - di, j - dj)) / h;
    const double dun_dx =
        axis == 0 ? dux_dn : (u[1](i + 1, j) - u[1](i - 1, j) + u[1](i + 1, j - 1) - u[1](i - 1, j - 1)) / (4 * h);
    return sign * (mean(u[0]) * mean(u[axis]) + (axis == 0 ? mean(p) : 0) - nu * (dux_dn + dun_dx)) * h;
  };
  for (int j = lo[1]; j < hi[1]; ++j) F -= outflow(0, lo[0], j, -1) + outflow(0, hi[0], j, 1);
  for (int i = lo[0]; i < hi[0]; ++i) F -= outflow(1, i, lo[1], -1) + outflow(1, i, hi[1], 1);
  return 2 * F;  // C_D on D = 1, U = 1
}

// SIM's loads by momentum balance (sim/momentum_balance.hpp) are the momentum its fluid loses:
// a box of cells 1 D off the cylinder reads the same drag, with or without hybrid nodes. The
// tractions at the wall read less on this grid, most with hybrid nodes (docs/sim.md, Findings).
TEST_CASE("SIM's drag by momentum balance is the momentum its flow loses", "[validation][sim]") {
  for (auto interface : {dfsi::methods::Interface::Sim, dfsi::methods::Interface::SimFresh}) {
    bluff_body::Case c;
    c.reynolds = 40;
    c.cells_per_diameter = 8;
    c.method = interface;
    c.sim_loads = dfsi::sim::LoadsFrom::MomentumBalance;
    double box = 0;
    const auto r = bluff_body::run(c, NoObserver{}, [&](const auto& flow) { box = box_drag(flow, 1, 2, 1); });
    const double tractions = r.cd_pressure + r.cd_viscous;
    fmt::print("cylinder Re 40 D/dx 8, {}: C_D {:.4f}, through a box {:.4f}, tractions {:.4f}; drift {:+.1e}\n",
               dfsi::methods::name(c.method), r.cd, box, tractions, r.drift);
    CHECK(std::abs(r.drift) < 1e-3);
    CHECK(r.cd == Approx(box).epsilon(0.005));  // measured 0.05% and 0.14%
    CHECK(tractions < 0.97 * r.cd);             // measured 7.9% and 4.9% less
  }
}

// The Galilean check of moving_frame.hpp at D/Δx 16: the cylinder moving half a cell a step
// through fluid at rest feels the drag of the fixed one in the moving stream, up to the spurious
// force of its nodes changing type, with the wall-momentum pressure ghost; the plain
// extrapolated ghost blows up there, and without hybrid nodes the spurious force is larger.
TEST_CASE("SIM moving body: the Galilean check, and what keeps it stable", "[validation][sim]") {
  moving_frame::Case c;
  c.cells_per_step = 0.5;
  const auto wall_momentum = moving_frame::run(c);
  c.pressure_ghost = dfsi::sim::PressureGhost::Extrapolated;
  const auto extrapolated = moving_frame::run(c);
  c.pressure_ghost = dfsi::sim::PressureGhost::WallMomentum;
  c.cells_per_step = 0.25;
  const auto hybridised = moving_frame::run(c);
  c.method = dfsi::methods::Interface::SimFresh;
  const auto fresh_only = moving_frame::run(c);
  fmt::print(
      "moving frame D/dx 16: 0.5 cells a step, mean difference {:+.4f}, spurious RMS {:.4f} (extrapolated ghost: {}); "
      "0.25 cells a step, spurious RMS {:.4f} hybridised, {:.4f} fresh only\n",
      wall_momentum.mean_difference, wall_momentum.spurious_rms, extrapolated.ran() ? "runs" : "blows up",
      hybridised.spurious_rms, fresh_only.spurious_rms);
  REQUIRE(wall_momentum.ran());
  CHECK(std::abs(wall_momentum.mean_difference) < 0.1);  // measured −0.039 (C_D about 1.5)
  CHECK(wall_momentum.spurious_rms < 0.35);              // measured 0.210
  CHECK_FALSE(extrapolated.ran());
  CHECK(fresh_only.spurious_rms > 3 * hybridised.spurious_rms);
}

// The same check of a sphere at D/Δx 8, half a cell a step: by SIM its tractions read the fixed
// sphere's drag within 1% of it and its spurious force a third of SPM 2P's or less. Its flow
// does not: the fluid about the moving sphere gains more momentum than about the fixed one, an
// error of the moving interface that falls with the grid (docs/sim.md, findings), and the
// momentum balance, SIM's default loads, reads that gain.
TEST_CASE("SIM moving sphere: the Galilean check", "[validation][sim]") {
  moving_frame::Case c;
  c.dimension = 3;
  c.cells_per_diameter = 8;
  c.cells_per_step = 0.5;
  const auto balance = moving_frame::run(c);
  fmt::print("moving sphere D/dx 8, 0.5 cells a step, SIM by momentum balance: mean {:+.4f}; the fluid's momentum gain {:+.4f}\n",
             balance.mean_difference, balance.fluid_momentum_difference);
  CHECK(balance.fluid_momentum_difference > 0.1 * balance.fixed_at_end());  // measured 0.308 of 1.341
  CHECK(std::abs(balance.mean_difference - balance.fluid_momentum_difference) <
        0.15 * balance.fluid_momentum_difference);  // 0.340
  c.sim_loads = dfsi::sim::LoadsFrom::Tractions;
  const auto sharp = moving_frame::run(c);
  c.method = dfsi::methods::Method{dfsi::methods::Interface::Spm2P};
  const auto diffuse = moving_frame::run(c);
  fmt::print(
      "moving sphere D/dx 8, 0.5 cells a step: SIM mean {:+.4f}, spurious RMS {:.4f} (fixed C_D {:.4f}); SPM 2P RMS {:.4f}\n",
      sharp.mean_difference, sharp.spurious_rms, sharp.fixed_at_end(), diffuse.spurious_rms);
  REQUIRE(sharp.ran());
  CHECK(std::abs(sharp.mean_difference) < 0.01 * sharp.fixed_at_end());  // measured −0.0086 of 1.024
  CHECK(sharp.spurious_rms < 0.05);                                      // measured 0.033
  CHECK(2 * sharp.spurious_rms < diffuse.spurious_rms);                  // 2P's measured 0.177
}

// A fixed body's drag must not depend on the step. With the thesis's hybrid blend its tractions
// do: each step relaxes the hybrid band a fraction α_H towards its extrapolation, so a smaller
// step extrapolates it more (GhostFluid::Options::hybrid_cells_a_step, 0 for the thesis's
// blend), and the fit's wall gradients read that band. The flow's drag, the momentum balance,
// does not move with the step under either blend.
TEST_CASE("SIM hybrid nodes: a fixed cylinder's drag does not depend on the step", "[validation][sim]") {
  moving_frame::Case c;
  c.cells_per_diameter = 8;
  const double balance_large = [&] {
    c.cells_per_step = 0.1, c.hybrid_cells_a_step = 0;
    double seconds = 0;
    std::vector<double> momentum;
    return moving_frame::drag_history(c, false, seconds, momentum).back();
  }();
  c.cells_per_step = 0.025;
  double seconds = 0;
  std::vector<double> momentum;
  const double balance_small = moving_frame::drag_history(c, false, seconds, momentum).back();
  fmt::print(
      "fixed cylinder, Re 100, D/dx 8, the thesis's blend by momentum balance at 0.1 and 0.025 cells a step: {:.4f}, {:.4f}\n",
      balance_large, balance_small);
  CHECK(std::abs(balance_small / balance_large - 1) < 0.02);  // measured 1.5482, 1.5622
  c.sim_loads = dfsi::sim::LoadsFrom::Tractions;
  auto final_cd = [&](double cells_per_step, double hybrid_cells_a_step) {
    c.cells_per_step = cells_per_step;
    c.hybrid_cells_a_step = hybrid_cells_a_step;
    double seconds = 0;
    std::vector<double> momentum;
    return moving_frame::drag_history(c, false, seconds, momentum).back();
  };
  const double blend = dfsi::sim::GhostFluid<2>::Options{}.hybrid_cells_a_step;
  const double blend_large = final_cd(0.1, blend);
  const double blend_small = final_cd(0.025, blend);
  const double per_step_large = final_cd(0.1, 0);
  const double per_step_small = final_cd(0.025, 0);
  fmt::print(
      "fixed cylinder, Re 100, D/dx 8, C_D at t = 2 for 0.1 and 0.025 cells a step: the library's blend {:.4f}, {:.4f}; "
      "the thesis's {:.4f}, {:.4f}\n",
      blend_large, blend_small, per_step_large, per_step_small);
  CHECK(std::abs(blend_small / blend_large - 1) < 0.02);        // measured 1.404, 1.401 (spatial alone)
  CHECK(std::abs(per_step_small / per_step_large - 1) > 0.15);  // measured 1.571, 2.039
}

// ... nor a moving one's: at D/Δx 16 the moving cylinder's mean drag minus the fixed one's
// settles as the step shrinks from a tenth to a fortieth of a cell a step, where a blend of a
// fixed strength for moving bodies drifts on and the thesis's blend (C_H = 0) drifts above it.
TEST_CASE("SIM hybrid nodes: a moving cylinder's drag converges in the step to the fixed one's", "[validation][sim]") {
  moving_frame::Case c;
  c.sim_loads = dfsi::sim::LoadsFrom::Tractions;  // by momentum balance: +0.0235, +0.0270, +0.0290; the thesis's +0.0020
  std::vector<double> differences;
  for (double cells_per_step : {0.1, 0.05, 0.025}) {
    c.cells_per_step = cells_per_step;
    differences.push_back(moving_frame::run(c).mean_difference);
  }
  c.cells_per_step = 0.05;
  c.hybrid_cells_a_step = 0;
  const double thesis = moving_frame::run(c).mean_difference;
  fmt::print(
      "moving frame D/dx 16, mean difference at 0.1, 0.05, 0.025 cells a step: {:+.4f}, {:+.4f}, {:+.4f} (the thesis's blend "
      "at 0.05: {:+.4f})\n",
      differences[0], differences[1], differences[2], thesis);
  for (double d : differences) CHECK(std::abs(d) < 0.03);  // C_D about 1.46
  CHECK(std::abs(differences[2] - differences[1]) < 0.5 * std::abs(differences[1] - differences[0]));
  CHECK(thesis > 0.1);  // measured +0.130
}
