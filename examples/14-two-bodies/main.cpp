// Two cylinders (2D) or spheres (3D) in a uniform stream collide, the leader catching up the
// body in its wake (thesis 6.5.2, cases/two_bodies.hpp): writes the distance between the centres
// and the relative velocity against time as CSV and prints the contact and the final distance.
//   two_bodies [--dim 2] [--re 20] [--law ppcm|sscm|soft-sphere|repulsion] [--cells 12] [--end 30]
#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "dfsi/cases/two_bodies.hpp"
#include "dfsi/io/command_line.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/io/files.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  using namespace two_bodies;
  Case c;
  int dim = 2;
  std::string method = dfsi::methods::name(c.method);
  const std::map<std::string, Law> laws{{"ppcm", Law::PseudoPressure},
                                        {"sscm", Law::SimplifiedSpring},
                                        {"soft-sphere", Law::SoftSphere},
                                        {"repulsion", Law::Repulsion}};
  CLI::App app{"two bodies in a stream collide, the leader catching up the body in its wake"};
  app.add_option("--dim", dim, "2: cylinders, 3: spheres")->check(CLI::IsMember({2, 3}))->capture_default_str();
  app.add_option("--re", c.reynolds, "Reynolds number U d / ν")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--law", c.law, "collision law")->transform(CLI::CheckedTransformer(laws))->capture_default_str();
  app.add_option("--cells", c.cells_per_diameter, "cells per diameter")->check(CLI::Range(4, 64))->capture_default_str();
  app.add_option("--end", c.end_time, "the end time in d/U")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--length", c.length, "the channel's length")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--width", c.width, "the channel's width")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--stiffness", c.pseudo_pressure.stiffness, "PPCM: ε_P of (6-32)")->capture_default_str();
  app.add_option("--thickness", c.pseudo_pressure.thickness, "PPCM: ξ of (6-4), a length")->capture_default_str();
  app.add_option("--course", c.spring.course, "SSCM: the collision course σ, a fraction of d")->capture_default_str();
  app.add_option("--range", c.repulsion.range, "repulsion: the range ρ of (6-2), a fraction of d")->capture_default_str();
  dfsi::io::add_method(app, method);
  CLI11_PARSE(app, argc, argv);
  c.method = dfsi::methods::parse_method(method);
  const std::string tag = fmt::format("{}_{}_re{:g}_{}cells_{}", dim == 2 ? "cylinders" : "spheres", name(c.law), c.reynolds,
                                      c.cells_per_diameter, dfsi::methods::name(c.method));
  const auto file = dfsi::io::results_dir() / "two_bodies" / (tag + ".csv");
  c.output = dfsi::io::results_dir() / "two_bodies" / tag;  // the runner's series, kept if the run fails
  const Result r = dim == 2 ? run<2>(c) : run<3>(c);
  dfsi::io::CsvWriter csv(file, {"t", "distance", "relative_velocity"});
  for (const Sample& x : r.samples) csv.row({x.t, x.distance, x.relative});
  fmt::print(
      "two {} at Re {:g}, {}, {} cells per d, {}: contact at t = {:.2f}, closest {:.3f}, distance at t = {:g} {:.3f}, "
      "largest relative velocity {:.3f}; {:.0f} s; {}\n",
      dim == 2 ? "cylinders" : "spheres", c.reynolds, name(c.law), c.cells_per_diameter, dfsi::methods::label(c.method),
      r.contact_time, r.closest, r.samples.back().t, r.samples.back().distance, r.largest_relative, r.wall_seconds,
      file.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
