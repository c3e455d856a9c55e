// A fixed sphere in the 24 × 10 × 10 box of thesis section 3.2.1 (centre 6 D from the inflow,
// free stream on every boundary but the convective outflow): drag against (3-28) and Johnson &
// Patel (1999). The same template as the cylinder, instantiated in 3D.
//   usage: sphere [Re = 50] [cells per diameter = 8] [CFL = 0.4] [2p|1p|sim|sim-fresh|2p-cal|1p-cal|2p-xi<ξ/Δx>] [end time = 30]
//                 [SIM's hybrid blend C_H = 0.25; 0 the thesis's]
//          sphere study [end time = 30]     Re 10, 50, 100 × D/dx 5, 6, 8 × SPM 2P, 1P, as CSV
//          sphere wake [Re list = 50,100,200] [cells per diameter = 8] [methods = 2p,1p,sim] [end time = 25]
//                 the steady wake (dfsi/diagnostics/sphere_wake.hpp) and C_D against Johnson & Patel (Table 3-2), as CSV
//          sphere grids <Re: 3|150> [cells per diameter list = 4,6,8] [methods = 2p,1p,sim] [end time = 20]
//                 [checkpoint minutes = 0: none] [box = upstream,downstream,half width in D; the thesis's]
//                 C_D over grids in the thesis's boxes of Figures 3-8 and 3-9 (or another box, to see
//                 its effect), SIM's parts apart, as CSV; with checkpoints (results/checkpoints/) a run
//                 that was stopped goes on where it was
//          sphere reynolds [Re list = 10,100,300] [cells per diameter list = 8] [methods = 2p,2p-cal,1p,1p-cal,sim]
//                 [end time = 30] [box = 6,18,5]  C_D against Johnson & Patel or (3-28), as CSV
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "../04-cylinder/bluff_body.hpp"
#include "command_line.hpp"
#include "dfsi/diagnostics/drag_law.hpp"
#include "dfsi/diagnostics/sphere_wake.hpp"

namespace {

using namespace dfsi;

bluff_body::Result drag(bluff_body::Case c) {
  const auto r = bluff_body::run<3>(c);
  const double re = c.reynolds, correlation = diagnostics::sphere_drag_coefficient(re), jp = bluff_body::johnson_patel_cd(re);
  fmt::print("sphere Re {:g}, D/dx = {}, CFL {:g}, {}", re, c.cells_per_diameter, c.cfl,
             examples::label(examples::Method{c.method, c.calibrated, c.xi_over_dx}));
  if (c.method == examples::Interface::Sim) fmt::print(" (hybrid blend C_H {:g})", c.hybrid_cells_a_step);
  if (r.xi_over_dx > 0) fmt::print(" (xi/dx {:.3f})", r.xi_over_dx);
  fmt::print(": C_D = {:.4f}; (3-28) {:.4f} ({:+.1f}%)", r.cd, correlation, 100 * (r.cd / correlation - 1));
  if (!std::isnan(r.cd_pressure)) fmt::print(" (pressure {:.4f}, viscous {:.4f})", r.cd_pressure, r.cd_viscous);
  if (jp > 0) fmt::print("; Johnson & Patel {:.4f} ({:+.1f}%)", jp, 100 * (r.cd / jp - 1));
  fmt::print("; drift {:+.1e}; {} steps in {:.0f} s\n", r.drift, r.steps, r.wall_seconds);
  return r;
}
bluff_body::Result drag(double re, int cells, double cfl, examples::Method method, double end_time,
                        double hybrid_cells_a_step = sim::GhostFluid<3>::Options{}.hybrid_cells_a_step) {
  auto c = bluff_body::sphere_case(re, cells, cfl, method.interface, end_time);
  c.calibrated = method.calibrated;
  c.xi_over_dx = method.xi_over_dx;
  c.hybrid_cells_a_step = hybrid_cells_a_step;
  return drag(c);
}

// Table 3-2: the wake at each Re for each method against Johnson & Patel, from the sphere's centre.
int wake(int argc, char** argv) {
  const auto reynolds = examples::split(argc > 2 ? argv[2] : "50,100,200");
  const int cells = argc > 3 ? std::atoi(argv[3]) : 8;
  const auto methods = examples::split(argc > 4 ? argv[4] : "2p,1p,sim");
  const double end_time = argc > 5 ? std::atof(argv[5]) : 25;
  std::map<double, std::vector<double>> reference;  // Re → x_c, r_c, separation angle, length
  for (const auto& row :
       io::read_table(std::filesystem::path(DFSI_SOURCE_DIR) / "examples/07-sphere/johnson_patel_1999_sphere_wake.csv"))
    reference[row[0]] = {row[1], row[2], row[3], row[4]};
  io::CsvWriter csv(io::results_dir() / "sphere_wake.csv",
                    {"reynolds", "cells_per_diameter", "method", "cd", "cd_johnson_patel", "centre_x", "centre_x_jp", "centre_r",
                     "centre_r_jp", "separation_angle", "separation_angle_jp", "length", "length_jp", "wall_seconds"},
                    true);
  for (const auto& re_text : reynolds)
    for (const auto& method_text : methods) {
      const double re = std::stod(re_text);
      const auto method = examples::parse_interface(method_text);
      diagnostics::SphereWake w;
      const auto r = bluff_body::run<3>(bluff_body::sphere_case(re, cells, 0.4, method, end_time), bluff_body::NoObserver{},
                                        [&](const auto& flow) {
                                          w = diagnostics::measure_sphere_wake(flow.velocity(), flow.grid(), Vec<3>::Zero());
                                        });
      const auto ref = reference.count(re) ? reference[re] : std::vector<double>(4, NAN);
      const double jp = bluff_body::johnson_patel_cd(re);
      fmt::print(
          "sphere wake Re {:g}, D/dx = {}, {}: vortex centre ({:.2f}, {:.2f}) [J&P ({:.2f}, {:.2f})], separation {:.1f}° "
          "[{:g}°], length {:.2f} [{:.2f}]; C_D {:.4f} [{:.4f}, {:+.1f}%]; {:.0f} s\n",
          re, cells, examples::label(method), w.centre_x, w.centre_r, ref[0], ref[1], w.separation_angle, ref[2], w.length,
          ref[3], r.cd, jp, jp > 0 ? 100 * (r.cd / jp - 1) : NAN, r.wall_seconds);
      csv.row({re, double(cells), double(int(method)), r.cd, jp, w.centre_x, ref[0], w.centre_r, ref[1], w.separation_angle,
               ref[2], w.length, ref[3], r.wall_seconds});
    }
  fmt::print("CSV in {} (appended; method 0 2P, 1 1P, 2 SIM, 3 SIM fresh only)\n", csv.path().string());
  return 0;
}

// The box around the sphere's centre, in diameters.
struct Box {
  double upstream, downstream, half_width;
};

// "6,14,4" → {6, 14, 4}.
Box box_from(const std::string& text) {
  std::vector<double> lengths;
  for (const auto& item : examples::split(text)) lengths.push_back(std::atof(item.c_str()));
  if (lengths.size() != 3 || lengths[0] <= 0.5 || lengths[1] <= 0.5 || lengths[2] <= 0.5)
    dfsi::fail("sphere grids: the box is 'upstream,downstream,half width' in diameters, each over 0.5, not '{}'", text);
  return {lengths[0], lengths[1], lengths[2]};
}

// Figures 3-8 and 3-9: the drag over grids at Re 3 in a 30 × 20 × 20 box (centre (10, 10, 10))
// and at Re 150 in a 40 × 12 × 12 box (centre (6, 6, 6)). The thesis refines locally from base
// grids of 0.33 and 0.24; these grids are uniform. The drift is the change of C_D over the last
// unit of time: how far from steady the run ended.
int grids(int argc, char** argv) {
  if (argc < 3)
    dfsi::fail(
        "usage: sphere grids <Re: 3|150> [cells per diameter list] [methods] [end time] [checkpoint minutes] "
        "[box = upstream,downstream,half width]");
  const double re = std::atof(argv[2]);
  if (re != 3 && re != 150) dfsi::fail("sphere grids: the thesis's boxes are for Re 3 and 150, not {}", argv[2]);
  const auto cells_list = examples::split(argc > 3 ? argv[3] : "4,6,8");
  const auto methods = examples::split(argc > 4 ? argv[4] : "2p,1p,sim");
  const double end_time = argc > 5 ? std::atof(argv[5]) : 20;
  const double checkpoint_minutes = argc > 6 ? std::atof(argv[6]) : 0;
  const Box box = argc > 7 ? box_from(argv[7]) : re == 3 ? Box{10, 20, 10} : Box{6, 34, 6};
  io::CsvWriter csv(io::results_dir() / "sphere_grids.csv",
                    {"reynolds", "cells_per_diameter", "method", "cd", "cd_pressure", "cd_viscous", "drift", "cd_correlation",
                     "cd_johnson_patel", "wall_seconds", "upstream", "downstream", "half_width"},
                    true);
  for (const auto& cells_text : cells_list)
    for (const auto& method_text : methods) {
      auto c = bluff_body::sphere_case(re, std::stoi(cells_text), 0.4, examples::parse_interface(method_text), end_time);
      c.upstream = box.upstream;
      c.downstream = box.downstream;
      c.half_height = box.half_width;
      if (checkpoint_minutes > 0) {
        c.checkpoint = io::results_dir() / "checkpoints" /
                       fmt::format("sphere_grids_re{:g}_dx{}_{}_box{:g}_{:g}_{:g}.checkpoint", re, c.cells_per_diameter,
                                   examples::command_name(c.method), box.upstream, box.downstream, box.half_width);
        c.checkpoint_seconds = 60 * checkpoint_minutes;
      }
      const auto r = bluff_body::run<3>(c);
      const double correlation = diagnostics::sphere_drag_coefficient(re), jp = bluff_body::johnson_patel_cd(re);
      fmt::print(
          "sphere grids Re {:g}, D/dx = {}, box {:g} + {:g} × {:g}, {}: C_D = {:.4f} (pressure {:.4f}, viscous {:.4f}), drift "
          "{:+.1e}; "
          "(3-28) {:.4f} ({:+.1f}%); {:.0f} s\n",
          re, c.cells_per_diameter, box.upstream, box.downstream, 2 * box.half_width, examples::label(c.method), r.cd,
          r.cd_pressure, r.cd_viscous, r.drift, correlation, 100 * (r.cd / correlation - 1), r.wall_seconds);
      csv.row({re, double(c.cells_per_diameter), double(int(c.method)), r.cd, r.cd_pressure, r.cd_viscous, r.drift, correlation,
               jp > 0 ? jp : NAN, r.wall_seconds, box.upstream, box.downstream, box.half_width});
    }
  fmt::print("CSV in {} (appended; method 0 2P, 1 1P, 2 SIM, 3 SIM fresh only)\n", csv.path().string());
  return 0;
}

// The drag over Reynolds numbers, grids and methods (SPM with (3-29) or the calibrated thickness,
// SIM) in one box, against Johnson & Patel where they give C_D and (3-28) below: the study of
// docs/choosing_a_method.md. Appends to sphere_reynolds.csv.
int reynolds_study(int argc, char** argv) {
  const auto reynolds = examples::split(argc > 2 ? argv[2] : "10,100,300");
  const auto cells_list = examples::split(argc > 3 ? argv[3] : "8");
  const auto methods = examples::split(argc > 4 ? argv[4] : "2p,2p-cal,1p,1p-cal,sim");
  const double end_time = argc > 5 ? std::atof(argv[5]) : 30;
  const Box box = argc > 6 ? box_from(argv[6]) : Box{6, 18, 5};
  io::CsvWriter csv(io::results_dir() / "sphere_reynolds.csv",
                    {"reynolds", "cells_per_diameter", "method", "xi_over_dx", "cd", "cd_pressure", "cd_viscous", "drift",
                     "cd_reference", "error", "steps", "wall_seconds", "upstream", "downstream", "half_width"},
                    true);
  for (const auto& re_text : reynolds)
    for (const auto& cells_text : cells_list)
      for (const auto& method_text : methods) {
        const double re = std::stod(re_text);
        const auto method = examples::parse_method(method_text);
        auto c = bluff_body::sphere_case(re, std::stoi(cells_text), 0.4, method.interface, end_time);
        c.calibrated = method.calibrated;
        c.xi_over_dx = method.xi_over_dx;
        c.upstream = box.upstream;
        c.downstream = box.downstream;
        c.half_height = box.half_width;
        const auto r = drag(c);
        const double jp = bluff_body::johnson_patel_cd(re), reference = jp > 0 ? jp : diagnostics::sphere_drag_coefficient(re);
        const auto number = [](double x) { return fmt::format("{:.6g}", x); };
        csv.row(std::vector<std::string>{number(re), cells_text, examples::name(method), number(r.xi_over_dx), number(r.cd),
                                         number(r.cd_pressure), number(r.cd_viscous), number(r.drift), number(reference),
                                         number(r.cd / reference - 1), std::to_string(r.steps), number(r.wall_seconds),
                                         number(box.upstream), number(box.downstream), number(box.half_width)});
      }
  fmt::print("CSV in {} (appended; the reference is Johnson & Patel where they give C_D, (3-28) elsewhere)\n",
             csv.path().string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc > 1 && std::string(argv[1]) == "wake") return wake(argc, argv);
  if (argc > 1 && std::string(argv[1]) == "grids") return grids(argc, argv);
  if (argc > 1 && std::string(argv[1]) == "reynolds") return reynolds_study(argc, argv);
  if (argc > 1 && std::string(argv[1]) == "study") {
    const double end_time = argc > 2 ? std::atof(argv[2]) : 30;
    io::CsvWriter csv(io::results_dir() / "sphere_study.csv",
                      {"reynolds", "cells_per_diameter", "projections", "cd", "cd_correlation", "cd_johnson_patel", "xi_over_dx",
                       "wall_seconds"});
    for (double re : {10.0, 50.0, 100.0})
      for (int cells : {5, 6, 8})
        for (bool one : {false, true}) {
          const auto r = drag(re, cells, 0.4, {one ? examples::Interface::Spm1P : examples::Interface::Spm2P}, end_time);
          csv.row({re, double(cells), one ? 1.0 : 2.0, r.cd, diagnostics::sphere_drag_coefficient(re),
                   bluff_body::johnson_patel_cd(re), r.xi_over_dx, r.wall_seconds});
        }
    fmt::print("CSV in {}\n", csv.path().string());
    return 0;
  }
  const double re = argc > 1 ? std::atof(argv[1]) : 50;
  const int cells = argc > 2 ? std::atoi(argv[2]) : 8;
  const double cfl = argc > 3 ? std::atof(argv[3]) : 0.4;
  const auto method = argc > 4 ? examples::parse_method(argv[4]) : examples::Method{};
  const double end_time = argc > 5 ? std::atof(argv[5]) : 30;
  drag(re, cells, cfl, method, end_time, argc > 6 ? std::atof(argv[6]) : sim::GhostFluid<3>::Options{}.hybrid_cells_a_step);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
