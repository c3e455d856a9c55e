// The fixed sphere's studies (cases/bluff_body.hpp in 3D: the 24 × 10 × 10 box of thesis section
// 3.2.1 unless a box is given), each appending to a CSV in build/results (--help lists the options):
//   sphere_studies study [--end 30]   Re 10, 50, 100 × D/dx 5, 6, 8 × SPM 2P, 1P
//   sphere_studies wake [--reynolds 50,100,200] [--cells 8] [--methods spm-2p,spm-1p,sim] [--end 25]
//            the steady wake (diagnostics/sphere_wake.hpp) and C_D against Johnson & Patel (Table 3-2)
//   sphere_studies grids --reynolds 3|150 [--cells 4,6,8] [--methods spm-2p,spm-1p,sim] [--end 20]
//            [--checkpoint-minutes 0: none] [--box upstream,downstream,half width in D; the thesis's]
//            C_D over grids in the thesis's boxes of Figures 3-8 and 3-9 (or another box, to see
//            its effect), SIM's parts apart; with checkpoints (results/checkpoints/) a run that
//            was stopped goes on where it was
//   sphere_studies reynolds [--reynolds 10,100,300] [--cells 8] [--methods spm-2p,spm-2p-cal,spm-1p,spm-1p-cal,sim]
//            [--end 30] [--box 6,18,5]   C_D against Johnson & Patel or (3-28)
#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "dfsi/cases/bluff_body.hpp"
#include "dfsi/diagnostics/drag_law.hpp"
#include "dfsi/diagnostics/sphere_wake.hpp"
#include "dfsi/io/command_line.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

namespace {

using namespace dfsi;

bluff_body::Result drag(bluff_body::Case c) {
  const auto r = bluff_body::run<3>(c);
  fmt::print("{}\n", bluff_body::sphere_summary(c, r));
  return r;
}

// The box around the sphere's centre, in diameters.
struct Box {
  double upstream, downstream, half_width;
};

// What a study runs: its Reynolds numbers, grids and methods, the end time and the box.
struct Study {
  std::vector<double> reynolds;
  std::vector<int> cells;
  std::vector<std::string> methods;
  double end_time = 30;
  std::vector<double> box;  // upstream, downstream, half width; empty: the study's own
  double checkpoint_minutes = 0;
  sim::LoadsFrom sim_loads = sim::Parameters<3>{}.loads;

  Box box_or(Box otherwise) const { return box.empty() ? otherwise : Box{box[0], box[1], box[2]}; }
};

// Table 3-2: the wake at each Re for each method against Johnson & Patel, from the sphere's centre.
int wake(const Study& s) {
  const int cells = s.cells.front();
  std::map<double, std::vector<double>> reference;  // Re → x_c, r_c, separation angle, length
  for (const auto& row : io::read_table(data_file("07-sphere/johnson_patel_1999_sphere_wake.csv")))
    reference[row[0]] = {row[1], row[2], row[3], row[4]};
  io::CsvWriter csv(io::results_dir() / "sphere_wake.csv",
                    {"reynolds", "cells_per_diameter", "method", "cd", "cd_johnson_patel", "centre_x", "centre_x_jp", "centre_r",
                     "centre_r_jp", "separation_angle", "separation_angle_jp", "length", "length_jp", "wall_seconds"},
                    true);
  for (const double re : s.reynolds)
    for (const auto& method_text : s.methods) {
      const auto method = dfsi::methods::parse_method(method_text);
      diagnostics::SphereWake w;
      auto c = bluff_body::sphere_case(re, cells, 0.4, method, s.end_time);
      c.sim_loads = s.sim_loads;
      const auto r = bluff_body::run<3>(c, NoObserver{}, [&](const auto& flow) {
        w = diagnostics::measure_sphere_wake(flow.velocity(), flow.grid(), Vec<3>::Zero());
      });
      const auto ref = reference.count(re) ? reference[re] : std::vector<double>(4, NAN);
      const double jp = bluff_body::johnson_patel_cd(re);
      fmt::print(
          "sphere wake Re {:g}, D/dx = {}, {}: vortex centre ({:.2f}, {:.2f}) [J&P ({:.2f}, {:.2f})], separation {:.1f}° "
          "[{:g}°], length {:.2f} [{:.2f}]; C_D {:.4f} [{:.4f}, {:+.1f}%]; {:.0f} s\n",
          re, cells, dfsi::methods::label(method), w.centre_x, w.centre_r, ref[0], ref[1], w.separation_angle, ref[2], w.length,
          ref[3], r.cd, jp, jp > 0 ? 100 * (r.cd / jp - 1) : NAN, r.wall_seconds);
      csv.row({re, double(cells), double(int(method.interface)), r.cd, jp, w.centre_x, ref[0], w.centre_r, ref[1],
               w.separation_angle, ref[2], w.length, ref[3], r.wall_seconds});
    }
  fmt::print("CSV in {} (appended; method 0 2P, 1 1P, 2 SIM, 3 SIM fresh only)\n", csv.path().string());
  return 0;
}

// Figures 3-8 and 3-9: the drag over grids at Re 3 in a 30 × 20 × 20 box (centre (10, 10, 10))
// and at Re 150 in a 40 × 12 × 12 box (centre (6, 6, 6)). The thesis refines locally from base
// grids of 0.33 and 0.24; these grids are uniform. The drift is the change of C_D over the last
// unit of time: how far from steady the run ended.
int grids(const Study& s) {
  if (s.reynolds.size() != 1 || (s.reynolds[0] != 3 && s.reynolds[0] != 150))
    dfsi::fail("sphere_studies grids: the thesis's boxes are for one Re, 3 or 150");
  const double re = s.reynolds[0];
  const Box box = s.box_or(re == 3 ? Box{10, 20, 10} : Box{6, 34, 6});
  io::CsvWriter csv(io::results_dir() / "sphere_grids.csv",
                    {"reynolds", "cells_per_diameter", "method", "cd", "cd_pressure", "cd_viscous", "drift", "cd_correlation",
                     "cd_johnson_patel", "wall_seconds", "upstream", "downstream", "half_width"},
                    true);
  for (const int cells : s.cells)
    for (const auto& method_text : s.methods) {
      auto c = bluff_body::sphere_case(re, cells, 0.4, dfsi::methods::parse_method(method_text), s.end_time);
      c.upstream = box.upstream;
      c.downstream = box.downstream;
      c.half_height = box.half_width;
      c.sim_loads = s.sim_loads;
      if (s.checkpoint_minutes > 0) {
        c.checkpoint.path = io::results_dir() / "checkpoints" /
                            fmt::format("sphere_grids_re{:g}_dx{}_{}_box{:g}_{:g}_{:g}.checkpoint", re, c.cells_per_diameter,
                                        dfsi::methods::name(c.method), box.upstream, box.downstream, box.half_width);
        c.checkpoint.seconds = 60 * s.checkpoint_minutes;
      }
      const auto r = bluff_body::run<3>(c);
      const double correlation = diagnostics::sphere_drag_coefficient(re), jp = bluff_body::johnson_patel_cd(re);
      fmt::print(
          "sphere grids Re {:g}, D/dx = {}, box {:g} + {:g} × {:g}, {}: C_D = {:.4f} (pressure {:.4f}, viscous {:.4f}), drift "
          "{:+.1e}; "
          "(3-28) {:.4f} ({:+.1f}%); {:.0f} s\n",
          re, c.cells_per_diameter, box.upstream, box.downstream, 2 * box.half_width,
          dfsi::methods::label(c.method) +
              (methods::is_sharp(c.method.interface) && c.sim_loads == sim::LoadsFrom::Tractions ? " (tractions)" : ""),
          r.cd, r.cd_pressure, r.cd_viscous, r.drift, correlation, 100 * (r.cd / correlation - 1), r.wall_seconds);
      csv.row({re, double(c.cells_per_diameter), double(int(c.method.interface)), r.cd, r.cd_pressure, r.cd_viscous, r.drift,
               correlation, jp > 0 ? jp : NAN, r.wall_seconds, box.upstream, box.downstream, box.half_width});
    }
  fmt::print("CSV in {} (appended; method 0 2P, 1 1P, 2 SIM, 3 SIM fresh only)\n", csv.path().string());
  return 0;
}

// The drag over Reynolds numbers, grids and methods (SPM with (3-29) or the calibrated thickness,
// SIM) in one box, against Johnson & Patel where they give C_D and (3-28) below: the study of
// docs/choosing_a_method.md. Appends to sphere_reynolds.csv.
int reynolds_study(const Study& s) {
  const Box box = s.box_or(Box{6, 18, 5});
  io::CsvWriter csv(io::results_dir() / "sphere_reynolds.csv",
                    {"reynolds", "cells_per_diameter", "method", "xi_over_dx", "cd", "cd_pressure", "cd_viscous", "drift",
                     "cd_reference", "error", "steps", "wall_seconds", "upstream", "downstream", "half_width"},
                    true);
  for (const double re : s.reynolds)
    for (const int cells : s.cells)
      for (const auto& method_text : s.methods) {
        const auto method = dfsi::methods::parse_method(method_text);
        auto c = bluff_body::sphere_case(re, cells, 0.4, method, s.end_time);
        c.upstream = box.upstream;
        c.downstream = box.downstream;
        c.half_height = box.half_width;
        c.sim_loads = s.sim_loads;
        const auto r = drag(c);
        const double jp = bluff_body::johnson_patel_cd(re), reference = jp > 0 ? jp : diagnostics::sphere_drag_coefficient(re);
        const auto number = [](double x) { return fmt::format("{:.6g}", x); };
        csv.row(std::vector<std::string>{number(re), std::to_string(cells), dfsi::methods::name(method), number(r.xi_over_dx),
                                         number(r.cd), number(r.cd_pressure), number(r.cd_viscous), number(r.drift),
                                         number(reference), number(r.cd / reference - 1), std::to_string(r.steps),
                                         number(r.wall_seconds), number(box.upstream), number(box.downstream),
                                         number(box.half_width)});
      }
  fmt::print("CSV in {} (appended; the reference is Johnson & Patel where they give C_D, (3-28) elsewhere)\n",
             csv.path().string());
  return 0;
}

// Re 10, 50, 100 × D/dx 5, 6, 8 × SPM 2P, 1P.
int study(const Study& s) {
  io::CsvWriter csv(io::results_dir() / "sphere_study.csv", {"reynolds", "cells_per_diameter", "projections", "cd",
                                                             "cd_correlation", "cd_johnson_patel", "xi_over_dx", "wall_seconds"});
  for (double re : s.reynolds)
    for (int cells : s.cells)
      for (bool one : {false, true}) {
        const auto r =
            drag(bluff_body::sphere_case(re, cells, 0.4, one ? dfsi::methods::Interface::Spm1P : dfsi::methods::Interface::Spm2P,
                                         s.end_time));
        csv.row({re, double(cells), one ? 1.0 : 2.0, r.cd, diagnostics::sphere_drag_coefficient(re),
                 bluff_body::johnson_patel_cd(re), r.xi_over_dx, r.wall_seconds});
      }
  fmt::print("CSV in {}\n", csv.path().string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  CLI::App app{"The fixed sphere's studies: drag and wake over Reynolds numbers, grids and methods"};
  app.require_subcommand(1);
  Study study_runs{{10, 50, 100}, {5, 6, 8}, {"spm-2p", "spm-1p"}, 30, {}, 0};
  Study wake_runs{{50, 100, 200}, {8}, {"spm-2p", "spm-1p", "sim"}, 25, {}, 0};
  Study grid_runs{{}, {4, 6, 8}, {"spm-2p", "spm-1p", "sim"}, 20, {}, 0};
  Study reynolds_runs{{10, 100, 300}, {8}, {"spm-2p", "spm-2p-cal", "spm-1p", "spm-1p-cal", "sim"}, 30, {}, 0};
  auto options = [](CLI::App* c, Study& s, bool box) {
    c->add_option("--reynolds", s.reynolds, "Reynolds numbers, a list")
        ->delimiter(',')
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    c->add_option("--cells", s.cells, "cells per diameter, a list")
        ->delimiter(',')
        ->check(CLI::Range(2, 1024))
        ->capture_default_str();
    dfsi::io::add_methods(*c, s.methods);
    c->add_option("--end", s.end_time, "the end time in D / U")->check(CLI::PositiveNumber)->capture_default_str();
    io::add_sim_loads(*c, s.sim_loads);
    if (box)
      c->add_option("--box", s.box, "upstream,downstream,half width in D")
          ->delimiter(',')
          ->expected(3)
          ->check(CLI::Range(0.5, 1e3));
  };
  CLI::App* study_app = app.add_subcommand("study", "Re 10, 50, 100 × D/dx 5, 6, 8 × SPM 2P, 1P");
  study_app->add_option("--end", study_runs.end_time, "the end time in D / U")->check(CLI::PositiveNumber)->capture_default_str();
  CLI::App* wake_app = app.add_subcommand("wake", "the steady wake and C_D against Johnson & Patel (Table 3-2)");
  options(wake_app, wake_runs, false);
  CLI::App* grids_app = app.add_subcommand("grids", "C_D over grids in the thesis's boxes (Figures 3-8 and 3-9), Re 3 or 150");
  options(grids_app, grid_runs, true);
  grids_app->get_option("--reynolds")->required();
  grids_app->add_option("--checkpoint-minutes", grid_runs.checkpoint_minutes, "checkpoints every so many minutes (0: none)")
      ->check(CLI::NonNegativeNumber);
  CLI::App* reynolds_app = app.add_subcommand("reynolds", "C_D over Reynolds numbers against Johnson & Patel or (3-28)");
  options(reynolds_app, reynolds_runs, true);
  CLI11_PARSE(app, argc, argv);
  if (study_app->parsed()) return study(study_runs);
  if (wake_app->parsed()) return wake(wake_runs);
  if (grids_app->parsed()) return grids(grid_runs);
  return reynolds_study(reynolds_runs);
} catch (const std::exception& e) {
  fmt::print(stderr, "sphere_studies: {}\n", e.what());
  return 1;
}
