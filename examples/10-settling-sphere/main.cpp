// The settling sphere of thesis section 3.2.3.1 (cases/settling_sphere.hpp): writes the fall
// history as CSV and prints the terminal velocity; with --dimension 2 the same for a disk in a
// channel, whose net weight balances the given C_D at U = 1.
//   settling_sphere [--cells 6] [--method spm-2p] [--coupling explicit] [--width 15] [--height 40] [--end 40]
//                   [--cfl 0.2] [--forcing-cfl 0] [--hybrid 0.5] [--checkpoint-minutes 0] [--average 0]
//                   [--dimension 3] [--reynolds 30] [--density-ratio 10] [--drag-coefficient 0]   (--help lists them)
//   with checkpoints (results/checkpoints/) a run that dies goes on from its last one when started
//   again, and may be given a later end
#include <CLI/CLI.hpp>
#include <string>

#include "dfsi/cases/settling_sphere.hpp"
#include "dfsi/io/command_line.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  using namespace settling_sphere;
  Case c;
  const double default_blend = c.hybrid_cells_a_step;
  std::string method = "spm-2p", coupling_name = "explicit";
  double checkpoint_minutes = 0, average = 0;
  CLI::App app{"The settling sphere of thesis section 3.2.3.1: its terminal velocity"};
  app.add_option("--dimension", c.dimension, "3: a sphere, 2: a disk")->check(CLI::IsMember({2, 3}))->capture_default_str();
  app.add_option("--reynolds", c.reynolds, "Re = U d / ν at U = 1")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--density-ratio", c.density_ratio, "ρs / ρf")->check(CLI::Range(1.0001, 1e6))->capture_default_str();
  app.add_option("--drag-coefficient", c.drag_coefficient,
                 "the C_D the net weight balances at U = 1 (0: (3-28)'s; a disk needs one)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--average", average, "the terminal velocity as the mean fall speed over this last time (0: the last)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::Range(2, 256))->capture_default_str();
  dfsi::io::add_method(app, method);
  app.add_option("--coupling", coupling_name, "explicit or aitken")
      ->check(CLI::IsMember({"explicit", "aitken"}))
      ->capture_default_str();
  app.add_option("--width", c.width, "the box's width in d")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--height", c.height, "the box's height in d")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--end", c.end_time, "the end time in d / U")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--cfl", c.cfl, "the CFL number")->check(CLI::Range(1e-6, 1.0))->capture_default_str();
  dfsi::io::add_forcing_cfl(app, c.forcing_cfl);
  dfsi::io::add_hybrid_blend(app, c.hybrid_cells_a_step);
  dfsi::io::add_sim_loads(app, c.sim_loads);
  app.add_option("--checkpoint-minutes", checkpoint_minutes, "checkpoints every so many minutes (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  c.method = dfsi::methods::parse_method(method);
  c.coupling = dfsi::coupling::parse_method(coupling_name);
  const std::string tag = std::string(c.coupling == coupling::Method::Aitken ? "_aitken" : "") +
                          (c.cfl == 0.2 ? "" : fmt::format("_cfl{:g}", c.cfl)) +
                          (c.forcing_cfl == 0 ? "" : fmt::format("_forcing{:g}", c.forcing_cfl)) +
                          (c.hybrid_cells_a_step == default_blend ? "" : fmt::format("_ch{:g}", c.hybrid_cells_a_step)) +
                          (c.sim_loads == sim::LoadsFrom::MomentumBalance ? "" : "_tractions");
  const std::string body = c.dimension == 3 && c.reynolds == 30 && c.density_ratio == 10 && c.drag_coefficient == 0
                               ? "settling_sphere"
                               : fmt::format("settling_{}_re{:g}_ratio{:g}_cd{:g}", c.dimension == 2 ? "disk" : "sphere",
                                             c.reynolds, c.density_ratio, c.drag_coefficient);
  const std::string name = fmt::format("{}_{}_{}{}", body, c.cells_per_diameter, dfsi::methods::name(c.method), tag);
  const auto out = io::results_dir() / "settling_sphere";
  c.csv = out / (name + ".csv");
  if (checkpoint_minutes > 0)
    c.checkpoint = {io::results_dir() / "checkpoints" / (name + ".checkpoint"), 60 * checkpoint_minutes};
  const Result r = run(c);
  fmt::print("{} steps, {:.1f} sub-iterations a step, {:.1f} s\n", r.steps, r.subiterations_a_step, r.wall_seconds);
  const Sample& last = r.history.back();
  const Terminal terminal = terminal_velocity(r.history, average);
  const std::string blend =
      (c.method.interface == dfsi::methods::Interface::Sim ? fmt::format(", hybrid blend C_H {:g}", c.hybrid_cells_a_step) : "") +
      (!dfsi::methods::is_sharp(c.method.interface)     ? ""
       : c.sim_loads == sim::LoadsFrom::MomentumBalance ? ", loads by momentum balance"
                                                        : ", loads from the tractions");
  fmt::print(
      "settling {}, Re {:g}, density ratio {:g}, d/dx = {}, {}, {} coupling, CFL {:g}{}{}: fall speed {:.4f} at t = {:.2f} "
      "({:+.1f}% from 1, still changing by {:.2e} per unit time{}), {:.3f} d off the axis; CSV in {}\n",
      c.dimension == 2 ? "disk" : "sphere", c.reynolds, c.density_ratio, c.cells_per_diameter, dfsi::methods::label(c.method),
      c.coupling == coupling::Method::Aitken ? "Aitken" : "explicit", c.cfl,
      c.forcing_cfl > 0 ? fmt::format(", forcing CFL {:g}", c.forcing_cfl) : "", blend, terminal.speed, last.t,
      100 * (terminal.speed - 1), terminal.change,
      average > 0 ? fmt::format("; the mean over the last {:g}, where the last is {:.4f}", average, last.w) : "", last.off_axis,
      out.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "settling_sphere: {}\n", e.what());
  return 1;
}
