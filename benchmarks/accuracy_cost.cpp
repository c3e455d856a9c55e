// Accuracy against cost for SPM with two projections, with one, and SIM, side by side in one run
// (the disk and the sphere with SPM's ξ from (3-29) and from its calibrated thickness):
//   disk        the settling disk (examples/05) at 12, 16 and 24 cells per diameter, Aitken:
//               largest |y − y_Bergmann| against wall time;
//   sphere      the fixed sphere at Re 50 (examples/07) at 5, 6 and 8 cells per diameter:
//               |C_D / C_D(Johnson & Patel) − 1| against wall time;
//   oscillating the in-line oscillating cylinder (examples/08) at D/Δx 16 and 24, CFL 0.2:
//               largest |C_D − C_D,Dütsch| over the last cycle against wall time;
//   couplings   the settling disk at 16 cells per diameter with explicit, constant, Aitken and
//               quasi-Newton coupling: mean sub-iterations, wall time and error;
//   efficiency  the three cases of thesis section 5.3 on identical grids: the fixed sphere at
//               Re 50 with explicit coupling (D/Δx 5, T = 20), a heavy free disk (ρs/ρf = 20,
//               the channel of examples/09 at d/Δx 16, Aitken; error: |V − V_ref| at T = 3
//               against SPM 2P at d/Δx 32, run once first) and the settling disk (d/Δx 16,
//               Aitken, the disk's CFL 0.5 of examples/05).
//   columns     a moving SIM body's capacitance columns (sim/ghost_fluid.hpp) from the FFT's
//               Green's function against solved for and kept: the oscillating cylinder, one
//               cycle at CFL 0.4, D/Δx 16 and 32; wall time, and the deviation, which must agree.
// Every configuration runs `reps` times, interleaved, so that the machine's noise falls on all
// alike; the plot script takes medians.
//   usage: accuracy_cost <disk|sphere|oscillating|couplings|efficiency|columns> [reps = 3] [csv file]
#include <cstdlib>
#include <string>

#include "dfsi/cases/bluff_body.hpp"
#include "dfsi/cases/disk_in_channel.hpp"
#include "dfsi/cases/oscillating_cylinder.hpp"
#include "dfsi/cases/settling_disk.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

namespace {

using namespace dfsi;
using dfsi::methods::Interface;

struct Row {
  std::string study, form, coupling;
  int cells = 0, rep = 0;
  double error = 0, wall_seconds = 0, mean_subiterations = 0;
  std::string status = "ok";
};

Row settling_disk_row(const std::string& study, int cells, dfsi::methods::Method form, coupling::Method method, int rep) {
  settling_disk::Case c;
  c.cells_per_diameter = cells;
  c.method = form;
  c.coupling = method;
  Row row{study, dfsi::methods::label(form), coupling::name(method), cells, rep};
  try {
    const auto r = settling_disk::run(c);
    row.error = settling_disk::compare(r).max_dy;
    row.wall_seconds = r.wall_seconds;
    row.mean_subiterations = r.mean_subiterations;
  } catch (const dfsi::Error&) {
    row.status = "diverged";
  }
  return row;
}

Row sphere_row(const std::string& study, int cells, dfsi::methods::Method form, double end_time, int rep) {
  auto c = bluff_body::sphere_case(50, cells, 0.4, form, end_time);
  const double reference = bluff_body::johnson_patel_cd(c.reynolds);
  const auto r = bluff_body::run<3>(c);
  return {study, dfsi::methods::label(form), "explicit", cells, rep, std::abs(r.cd / reference - 1), r.wall_seconds, 1};
}

Row oscillating_row(int cells, Interface form, int rep) {
  oscillating_cylinder::Case c;
  c.cells_per_diameter = cells;
  c.cfl = 0.2;
  c.method = form;
  const auto r = oscillating_cylinder::run(c);
  return {"oscillating", dfsi::methods::label(form), "prescribed", cells, rep, r.max_deviation, r.wall_seconds, 1};
}

Row columns_row(int cells, bool green, int rep) {
  oscillating_cylinder::Case c;
  c.cells_per_diameter = cells;
  c.cfl = 0.4;
  c.cycles = 1;
  c.method = Interface::Sim;
  c.green_columns = green;
  const auto r = oscillating_cylinder::run(c);
  return {"columns",
          green ? "SIM Green's columns" : "SIM solved columns",
          "prescribed",
          cells,
          rep,
          r.max_deviation,
          r.wall_seconds,
          1};
}

disk_in_channel::Form channel_form(Interface form) {
  switch (form) {
    case Interface::Spm2P: return disk_in_channel::Form::TwoProjection;
    case Interface::Spm1P: return disk_in_channel::Form::OneProjection;
    default: return disk_in_channel::Form::SharpInterface;
  }
}

Row heavy_disk_row(Interface form, double reference_velocity, int rep) {
  const auto r = disk_in_channel::run(20, coupling::Method::Aitken, channel_form(form), 16, 3);
  Row row{"heavy disk",   dfsi::methods::label(form), "aitken", 16, rep, std::abs(r.final_velocity - reference_velocity),
          r.wall_seconds, r.mean_subiterations};
  if (!r.stable) row.status = "diverged";
  return row;
}

}  // namespace

int main(int argc, char** argv) try {
  const std::string study = argc > 1 ? argv[1] : "disk";
  const int reps = argc > 2 ? std::atoi(argv[2]) : 3;
  const auto path = argc > 3 ? std::filesystem::path(argv[3]) : io::results_dir() / ("accuracy_cost_" + study + ".csv");
  io::CsvWriter csv(path, {"study", "form", "coupling", "cells_per_diameter", "rep", "error", "wall_seconds",
                           "mean_subiterations", "status"});
  auto record = [&](const Row& r) {
    csv.row({r.study, r.form, r.coupling, std::to_string(r.cells), std::to_string(r.rep), fmt::format("{:.6g}", r.error),
             fmt::format("{:.4g}", r.wall_seconds), fmt::format("{:.3g}", r.mean_subiterations), r.status});
    fmt::print("{} {} {} d/dx {} (rep {}): error {:.4g}, {:.1f} s, {:.1f} sub-iterations{}\n", r.study, r.form, r.coupling,
               r.cells, r.rep, r.error, r.wall_seconds, r.mean_subiterations, r.status == "ok" ? "" : " — " + r.status);
  };
  double heavy_reference = 0;
  if (study == "efficiency") {
    const auto ref = disk_in_channel::run(20, coupling::Method::Aitken, disk_in_channel::Form::TwoProjection, 32, 3);
    if (!ref.stable) fail("accuracy_cost: the heavy disk's reference run failed: {}", ref.failure);
    heavy_reference = ref.final_velocity;
    fmt::print("heavy disk reference (SPM 2P, d/dx 32): V = {:.5f} at T = 3\n", heavy_reference);
  }
  if (study == "columns") {
    for (int rep = 0; rep < reps; ++rep)
      for (int cells : {16, 32})
        for (bool green : {false, true}) record(columns_row(cells, green, rep));
    fmt::print("CSV in {}\n", path.string());
    return 0;
  }
  // SPM with (3-29) and with the calibrated thickness where the case has both, and SIM
  const bool both_thicknesses = study == "disk" || study == "sphere";
  std::vector<dfsi::methods::Method> forms{{Interface::Spm2P}, {Interface::Spm1P}, {Interface::Sim}};
  if (both_thicknesses) forms.insert(forms.begin() + 2, {{Interface::Spm2P, true}, {Interface::Spm1P, true}});
  for (int rep = 0; rep < reps; ++rep)
    for (const dfsi::methods::Method& form : forms) {
      if (study == "disk")
        for (int cells : {12, 16, 24}) record(settling_disk_row(study, cells, form, coupling::Method::Aitken, rep));
      else if (study == "sphere")
        for (int cells : {5, 6, 8}) record(sphere_row(study, cells, form, 30, rep));
      else if (study == "oscillating")
        for (int cells : {16, 24}) record(oscillating_row(cells, form.interface, rep));
      else if (study == "couplings")
        for (auto m :
             {coupling::Method::Explicit, coupling::Method::Constant, coupling::Method::Aitken, coupling::Method::QuasiNewton})
          record(settling_disk_row(study, 16, form, m, rep));
      else if (study == "efficiency") {
        record(sphere_row("fixed sphere", 5, form, 20, rep));
        record(heavy_disk_row(form.interface, heavy_reference, rep));
        record(settling_disk_row("settling disk", 16, form, coupling::Method::Aitken, rep));
      } else fail("accuracy_cost: the study is disk, sphere, oscillating, couplings, efficiency or columns, not '{}'", study);
    }
  fmt::print("CSV in {}\n", path.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
