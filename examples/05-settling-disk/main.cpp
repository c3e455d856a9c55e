// The settling disk of Glowinski et al. (2001): writes VTI frames and the trajectory as CSV, and
// prints the largest deviation of its height from Bergmann et al. (2014).
//   settling_disk [--cells 16] [--coupling aitken (SPM), explicit (SIM)] [--method spm-1p-cal] [--output DIR] ...   (--help lists
//   them)
// The default method is the library's (DefaultPolicies, the calibrated thickness): SPM 1P.
#include <CLI/CLI.hpp>

#include "dfsi/cases/settling_disk.hpp"
#include "dfsi/io/command_line.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  settling_disk::Case c;
  c.lands = true;
  std::string coupling, method_name = "spm-1p-cal";  // the library's default
  std::filesystem::path out = dfsi::io::results_dir() / "settling_disk";
  CLI::App app{"The settling disk of Glowinski et al. (2001) against the trajectory of Bergmann et al. (2014)"};
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::Range(2, 4096))->capture_default_str();
  app.add_option("--coupling", coupling,
                 "aitken, quasi-newton, constant or explicit; by default aitken (SPM) or explicit (SIM, whose strongly "
                 "coupled contact gains energy, docs/collision.md)");
  dfsi::io::add_method(app, method_name);
  app.add_option("--output", out, "the folder of the frames and the trajectory")->capture_default_str();
  app.add_option("--penalty", c.penalty, "SPM 1P's penalty η")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--thickness-factor", c.thickness_factor, "ξ as a multiple of (3-29); 0: the form's own (1 for 2P, 1.3 for 1P)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--cfl", c.cfl, "the disk's CFL number")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--restitution", c.contact.restitution, "of the contact with the floor (collision/soft_sphere.hpp)")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  c.method = dfsi::methods::parse_method(method_name);
  if (coupling.empty()) coupling = dfsi::methods::is_sharp(c.method.interface) ? "explicit" : "aitken";
  c.coupling = dfsi::coupling::parse_method(coupling);

  std::unique_ptr<dfsi::io::VtiWriter<2>> vti;
  auto frame = [&](const dfsi::flow::FractionalStep<2>& flow, int n) {
    if (!vti) vti = std::make_unique<dfsi::io::VtiWriter<2>>(flow.grid());
    vti->clear();
    vti->add("velocity", flow.velocity()).add("pressure", flow.pressure());
    vti->write(out / fmt::format("settling_disk_{:04d}.vti", n), flow.time());
  };
  // row by row, so that a run that dies leaves its trajectory up to there
  dfsi::io::CsvWriter csv(out / "settling_disk_trajectory.csv", {"t", "x", "y", "vx", "vy"});
  const auto r = settling_disk::run(c, frame, 0.05, [&](const settling_disk::Sample& s) {
    csv.row({s.t, s.x, s.y, s.vx, s.vy});
  });
  const auto d = settling_disk::compare(r);
  fmt::print(
      "settling disk, {}, d/dx = {}: peak fall speed {:.2f} cm/s (Re = {:.0f}); {:.1f} sub-iterations per step; largest "
      "|y - y_Bergmann| = {:.4f} cm at t = {:.3f} s over the fall ({} reference points), {:.4f} cm at t = {:.3f} s over the "
      "whole run; at t = {:.3f} s y = {:.4f} cm, Bergmann {:.4f} cm; {:.0f} s; output in {}\n",
      dfsi::methods::label(c.method), c.cells_per_diameter, r.peak_fall_speed,
      r.peak_fall_speed * settling_disk::diameter / settling_disk::nu, r.mean_subiterations, d.max_dy, d.at, d.points,
      d.max_dy_all, d.at_all, r.trajectory.back().t, d.end_y, d.reference_end_y, r.wall_seconds, out.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
