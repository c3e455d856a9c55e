// 100 disks poured into a closed box of fluid settle into a pile that comes to rest
// (cases/disk_pile.hpp): writes the pile's history as CSV (time, kinetic energy, deepest
// overlap, fastest body, top of the pile), VTI frames every 2 time units, and prints a summary.
//   disk_pile [--cells 8] [--method spm-2p-cal] [--end 120] [--course 0.0025]   (--help lists them)
#include <CLI/CLI.hpp>
#include <string>

#include "dfsi/cases/disk_pile.hpp"
#include "dfsi/io/command_line.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/io/files.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  using namespace disk_pile;
  Case c;
  std::string method = dfsi::methods::name(c.method);
  CLI::App app{"100 disks poured into a box of fluid settle into a pile at rest"};
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::Range(4, 64))->capture_default_str();
  dfsi::io::add_method(app, method);
  app.add_option("--end", c.end_time, "the end time in √(d/g)")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--course", c.contact.max_overlap, "the collision course, a fraction of d")
      ->check(CLI::Range(1e-4, 0.1))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  c.method = dfsi::methods::parse_method(method);
  c.output = dfsi::io::results_dir() / "disk_pile";
  const Result r = run(c);
  dfsi::io::CsvWriter csv(c.output / "pile.csv", {"t", "kinetic_energy", "deepest_overlap", "fastest", "top"});
  Summary s = summarise(r);
  for (const Sample& x : r.samples) csv.row({x.t, x.kinetic_energy, x.deepest, x.fastest, x.highest});
  fmt::print(
      "disk pile, d/dx = {}, {}: deepest overlap {:.2f}% of d (at rest {:.2f}%), kinetic energy {:.3g} at t = {:g} after a "
      "peak of {:.3g}, fastest body {:.3g}, top of the pile at y = {:.2f}; {:.1f} sub-iterations a step, {:.0f} s; output in "
      "{}\n",
      c.cells_per_diameter, dfsi::methods::label(c.method), 100 * s.deepest, 100 * r.samples.back().deepest, s.end_energy,
      r.samples.back().t, s.peak_energy, r.samples.back().fastest, r.samples.back().highest, r.mean_subiterations, r.wall_seconds,
      c.output.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
