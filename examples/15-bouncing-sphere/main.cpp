// A steel sphere bouncing on a wall in oil (thesis 6.5.1.1, Gondret et al. 2002, St = 152), by
// the wet simplified spring collision law or the lubricated soft sphere
// (cases/bouncing_sphere.hpp): writes the gap against time as CSV and prints the first impact
// and rebound against the experiment's.
//   bouncing_sphere [--cells 8] [--law wet-sscm] [--course 0.1] [--end 14]   (--help lists them)
#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "dfsi/cases/bouncing_sphere.hpp"
#include "dfsi/io/command_line.hpp"
#include "dfsi/io/files.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  using namespace bouncing_sphere;
  Case c;
  std::string method = dfsi::methods::name(c.method);
  CLI::App app{"a steel sphere bouncing on a wall in oil, against Gondret et al. (2002)"};
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::Range(4, 32))->capture_default_str();
  app.add_option("--course", c.course, "the collision course σ, a fraction of d")
      ->check(CLI::Range(0.01, 0.5))
      ->capture_default_str();
  const std::map<std::string, Law> laws{{name(Law::WetSimplifiedSpring), Law::WetSimplifiedSpring},
                                        {name(Law::LubricatedSoftSphere), Law::LubricatedSoftSphere}};
  app.add_option("--law", c.law, "the contact: the wet simplified spring, or the soft sphere dry with the lubrication film")
      ->transform(CLI::CheckedTransformer(laws))
      ->default_str(name(c.law));
  app.add_option("--restitution", c.dry_restitution, "the soft sphere's dry restitution")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  app.add_option("--film-cells", c.film_cells, "the soft sphere's lubrication below this gap, in cells")
      ->check(CLI::Range(0.1, 8.0))
      ->capture_default_str();
  app.add_option("--end", c.end_time, "the end time in √(d/g)")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--width", c.width, "the box's width in d")->check(CLI::Range(2.0, 20.0))->capture_default_str();
  dfsi::io::add_method(app, method);
  CLI11_PARSE(app, argc, argv);
  c.method = dfsi::methods::parse_method(method);
  const std::string contact = c.law == Law::WetSimplifiedSpring
                                  ? fmt::format("course{:g}", c.course)
                                  : fmt::format("lubricated{:g}e{:g}", c.film_cells, c.dry_restitution);
  const std::string tag = fmt::format("gap_{}cells_{}_{}", c.cells_per_diameter, contact, dfsi::methods::name(c.method));
  const auto file = dfsi::io::results_dir() / "bouncing_sphere" / (tag + ".csv");
  c.output = dfsi::io::results_dir() / "bouncing_sphere" / tag;  // the runner's series, kept if the run fails
  const Result r = run(c);
  dfsi::io::CsvWriter csv(file, {"t_s", "gap_over_d", "vertical_velocity"});
  for (const Sample& x : r.samples) csv.row({x.t, x.gap, x.w});
  const Comparison k = compare(r);
  const double approach = k.measured.impact_t - (-0.0156);  // from the first measured gap to the impact
  fmt::print(
      "bouncing sphere, {} cells per d, {} {}, {}: first impact at {:.2f} ms (measured {:.2f}: {:+.1f}% of the "
      "{:.1f} ms approach); rebound apex {:.3f} d at {:.1f} ms (measured {:.3f} d at {:.1f}: {:+.1f}%); {:.1f} "
      "sub-iterations a step, {:.0f} s; {}\n",
      c.cells_per_diameter, name(c.law), contact, dfsi::methods::label(c.method), 1e3 * k.simulated.impact_t,
      1e3 * k.measured.impact_t, 100 * (k.simulated.impact_t - k.measured.impact_t) / approach, 1e3 * approach,
      k.simulated.apex_gap, 1e3 * k.simulated.apex_t, k.measured.apex_gap, 1e3 * k.measured.apex_t,
      100 * (k.simulated.apex_gap - k.measured.apex_gap) / k.measured.apex_gap, r.mean_subiterations, r.wall_seconds,
      file.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
