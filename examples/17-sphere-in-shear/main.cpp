// A sphere on the floor of a Couette flow (thesis 6.5.1.4, cases/sphere_in_shear.hpp): released
// at T = 0.01, it rolls or slides downstream. Writes the centre's x, the gap under the sphere,
// its speed u and its rolling speed −a ω_z against time as CSV, and prints their means over the
// last fifth of the run: u equal to −a ω_z is rolling without slip, u above it sliding.
//   sphere_in_shear [--re 10|50] [--law sscm|soft-sphere] [--cells 8] [--end 1]
#include <CLI/CLI.hpp>
#include <string>

#include "dfsi/cases/sphere_in_shear.hpp"
#include "dfsi/io/command_line.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/io/files.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  using namespace sphere_in_shear;
  Case c;
  std::string law = "sscm", method = dfsi::methods::name(c.method);
  CLI::App app{"a sphere on the floor of a Couette flow rolls or slides (thesis 6.5.1.4)"};
  app.add_option("--re", c.reynolds, "Re_w = u_w H / ν (the thesis's 10 and 50)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--law", law, "the collision law: the thesis's SSCM (μ_s 0.8, μ_k 0.15) or the soft sphere (μ 0.15)")
      ->check(CLI::IsMember({"sscm", "soft-sphere"}))
      ->capture_default_str();
  app.add_option("--static-friction", c.static_friction, "μ_s (SSCM)")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--kinetic-friction", c.kinetic_friction, "μ_k")->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--end", c.end_time, "the end time, in H / u_w")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--cfl", c.cfl, "the CFL number")->check(CLI::PositiveNumber)->capture_default_str();
  bool aitken = false;
  app.add_flag("--aitken", aitken, "Aitken's sub-iterations instead of explicit coupling (one pass a step)");
  dfsi::io::add_method(app, method);
  CLI11_PARSE(app, argc, argv);
  if (law == "soft-sphere") c.law = Case::Law::SoftSphere;
  c.method = dfsi::methods::parse_method(method);
  if (aitken) c.coupling = dfsi::coupling::Method::Aitken;
  const std::string tag = fmt::format("re{:g}_{}_d{}", c.reynolds, law, c.cells_per_diameter);
  const auto file = dfsi::io::results_dir() / "sphere_in_shear" / (tag + ".csv");
  c.output = dfsi::io::results_dir() / "sphere_in_shear" / tag;  // the runner's series, kept if the run fails
  const Result r = run(c);
  dfsi::io::CsvWriter csv(file, {"t", "x", "gap", "u", "rolling"});
  for (const Sample& x : r.samples) csv.row({x.t, x.x, x.gap, x.u, x.rolling});
  const Sample& last = r.samples.back();
  fmt::print(
      "Re_w {:g}, {}, D/dx {}, {}: at t = {:.2f} x = {:.4f}, gap {:.2e}; over the last fifth u = {:.4f}, rolling -a w_z = "
      "{:.4f}, "
      "slip {:.1f}% of u; {:.1f} sub-iterations a step; {:.0f} s; {}\n",
      c.reynolds, law, c.cells_per_diameter, dfsi::methods::label(c.method), last.t, last.x, last.gap, r.final_u, r.final_rolling,
      100 * (r.final_u - r.final_rolling) / r.final_u, r.mean_subiterations, r.wall_seconds, file.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
