// The settling sphere (settling_sphere.hpp): writes the fall history as CSV and prints the
// terminal velocity.
//   usage: settling_sphere [cells per diameter = 6] [2p|1p|sim|sim-fresh|2p-cal|1p-cal|2p-xi<ξ/Δx>|1p-xi<ξ/Δx>] [explicit|aitken]
//   [width = 15] [height = 40]
//                          [end time = 40] [CFL = 0.2] [SIM's hybrid blend C_H = 0.25; 0 the thesis's, inf the spatial]
//                          [checkpoint minutes = 0: none; with them (results/checkpoints/) a run that dies goes
//                          on from its last one when started again, and may be given a later end]
#include <cstdlib>
#include <string>

#include "settling_sphere.hpp"

int main(int argc, char** argv) try {
  using namespace settling_sphere;
  Case c;
  if (argc > 1) c.cells_per_diameter = std::atoi(argv[1]);
  const examples::Method method = argc > 2 ? examples::parse_method(argv[2]) : examples::Method{};
  c.interface = method.interface;
  c.calibrated = method.calibrated;
  c.xi_over_dx = method.xi_over_dx;
  if (argc > 3 && std::string(argv[3]) == "aitken") c.coupling = coupling::Method::Aitken;
  if (argc > 4) c.width = std::atof(argv[4]);
  if (argc > 5) c.height = std::atof(argv[5]);
  if (argc > 6) c.end_time = std::atof(argv[6]);
  if (argc > 7) c.cfl = std::atof(argv[7]);
  if (!(c.cfl > 0 && c.cfl <= 1)) fail("settling_sphere: the CFL number is in (0, 1], not {}", c.cfl);
  const double default_blend = c.hybrid_cells_a_step;
  if (argc > 8) c.hybrid_cells_a_step = std::atof(argv[8]);
  const double checkpoint_minutes = argc > 9 ? std::atof(argv[9]) : 0;
  if (!(checkpoint_minutes >= 0)) fail("settling_sphere: the checkpoint interval is minutes >= 0, not '{}'", argv[9]);
  const std::string tag = std::string(c.coupling == coupling::Method::Aitken ? "_aitken" : "") +
                          (c.cfl == 0.2 ? "" : fmt::format("_cfl{:g}", c.cfl)) +
                          (c.hybrid_cells_a_step == default_blend ? "" : fmt::format("_ch{:g}", c.hybrid_cells_a_step));
  const std::string name = fmt::format("settling_sphere_{}_{}{}", c.cells_per_diameter, examples::name(method), tag);
  const auto out = io::results_dir() / "settling_sphere";
  c.csv = out / (name + ".csv");
  if (checkpoint_minutes > 0) {
    c.checkpoint = io::results_dir() / "checkpoints" / (name + ".checkpoint");
    c.checkpoint_seconds = 60 * checkpoint_minutes;
  }
  const Result r = run(c);
  fmt::print("{} steps, {:.1f} sub-iterations a step, {:.0f} s\n", r.steps, r.subiterations_a_step, r.wall_seconds);
  // terminal velocity: the speed at the end, with its change over the last 2 time units
  const Sample& last = r.history.back();
  std::size_t i = r.history.size() - 1;
  while (i > 0 && r.history[i].t > last.t - 2) --i;
  const double change = (last.w - r.history[i].w) / (last.t - r.history[i].t);
  const std::string blend =
      c.interface == examples::Interface::Sim ? fmt::format(", hybrid blend C_H {:g}", c.hybrid_cells_a_step) : "";
  fmt::print(
      "settling sphere, d/dx = {}, {}, {} coupling, CFL {:g}{}: fall speed {:.4f} at t = {:.2f} ({:+.1f}% from 1, "
      "still changing by {:.2e} per unit time); CSV in {}\n",
      c.cells_per_diameter, examples::label(method), c.coupling == coupling::Method::Aitken ? "Aitken" : "explicit", c.cfl, blend,
      last.w, last.t, 100 * (last.w - 1), change, out.string());
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
