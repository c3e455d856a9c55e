// A body meeting a wall and moving on it (thesis 6.5.1.3 and 6.5.1.5, cases/body_on_wall.hpp):
// the copper block standing on the floor of a channel in a stream, with or without friction, or
// the ellipse falling on a frictionless floor at Re 20 or 2000. Writes the centre, the angle and
// their rates against time as CSV and prints the speed at the end, when it stopped, its first
// bounce and how far it turned.
//   body_on_wall [--case block|ellipse] [--law soft-sphere|sscm] [--friction] [--re 20] [--spacing h] [--end T]
#include <CLI/CLI.hpp>
#include <string>

#include "dfsi/cases/body_on_wall.hpp"
#include "dfsi/io/command_line.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/io/files.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

int main(int argc, char** argv) try {
  using namespace body_on_wall;
  std::string which = "block", law = "soft-sphere", method = dfsi::methods::name(Case{}.method);
  bool friction = false;
  double reynolds = 20, spacing = 0, end = 0, course = Case{}.spring.course, epsilon = 0;
  CLI::App app{"a body meets a wall and moves on it: the copper block in a stream, or the falling ellipse"};
  app.add_option("--case", which, "block (thesis 6.5.1.5) or ellipse (6.5.1.3)")
      ->check(CLI::IsMember({"block", "ellipse"}))
      ->capture_default_str();
  app.add_option("--law", law, "the collision law: the soft sphere (e = 0.5) or the thesis's SSCM")
      ->check(CLI::IsMember({"soft-sphere", "sscm"}))
      ->capture_default_str();
  app.add_flag("--friction", friction, "block: copper on steel, μ_s = 0.53, μ_k = 0.36 (else frictionless)");
  app.add_option("--re", reynolds, "ellipse: Reynolds number on the major diameter (the thesis's 20 and 2000)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--spacing", spacing, "the grid spacing (0: the thesis's, 0.05 for the block, 0.0375 for the ellipse)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--end", end, "the end time (0: 10 for the block, 14 for the ellipse)")->check(CLI::NonNegativeNumber);
  app.add_option("--course", course, "SSCM: the collision course σ, a fraction of the body's size")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--epsilon", epsilon, "the coupling's ε of (4-27) (0: the case's, 0.2 for the block, 0.1 for the ellipse)")
      ->check(CLI::NonNegativeNumber);
  dfsi::io::add_method(app, method);
  CLI11_PARSE(app, argc, argv);
  Case c = which == "block" ? copper_block(friction) : falling_ellipse(reynolds);
  if (spacing > 0) c.spacing = spacing;
  if (end > 0) c.end_time = end;
  c.spring.course = course;
  if (epsilon > 0) c.epsilon = epsilon;
  if (law == "sscm") c.law = Case::Law::SimplifiedSpring;
  c.method = dfsi::methods::parse_method(method);
  const std::string variant = which == "block" ? (friction ? "friction" : "frictionless") : fmt::format("re{:g}", reynolds);
  const std::string tag = fmt::format("{}_{}_{}_h{:g}", which, variant, law, c.spacing);
  const auto file = dfsi::io::results_dir() / "body_on_wall" / (tag + ".csv");
  c.output = dfsi::io::results_dir() / "body_on_wall" / tag;  // the runner's series, kept if the run fails
  const Result r = run(c);
  dfsi::io::CsvWriter csv(file, {"t", "x", "y", "angle", "u", "v", "spin"});
  for (const Sample& x : r.samples) csv.row({x.t, x.x, x.y, x.angle, x.u, x.v, x.spin});
  const Sample& last = r.samples.back();
  fmt::print(
      "{} {}, {}, h {:g}, {}: at t = {:.2f} at ({:.2f}, {:.3f}), angle {:.3f}; speed over the last unit {:.3f}; stopped at "
      "t = {:.2f}; first rebound at t = {:.2f}, rising {:.4f}; largest turn {:.3f}; {:.0f} s; {}\n",
      which, variant, law, c.spacing, dfsi::methods::label(c.method), last.t, last.x, last.y, last.angle, r.final_speed,
      r.stop_time, r.rebound_time, r.bounce, r.largest_turn, r.wall_seconds, file.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
