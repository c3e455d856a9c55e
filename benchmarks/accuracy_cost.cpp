// Accuracy against cost for SPM with one and two projections, side by side in one run:
//   disk       the settling disk (examples/05) at 12, 16 and 24 cells per diameter, Aitken:
//              largest |y − y_Bergmann| against wall time;
//   sphere     the fixed sphere at Re 50 (examples/07) at 5, 6 and 8 cells per diameter:
//              |C_D / C_D(Johnson & Patel) − 1| against wall time;
//   couplings  the settling disk at 16 cells per diameter with explicit, constant, Aitken and
//              quasi-Newton coupling: mean sub-iterations, wall time and error.
// Every configuration runs `reps` times, interleaved, so that the machine's noise falls on all
// alike; the plot script takes medians.
//   usage: accuracy_cost <disk|sphere|couplings> [reps = 3] [csv file]
#include <cstdlib>
#include <string>

#include "04-cylinder/bluff_body.hpp"
#include "05-settling-disk/settling_disk.hpp"

namespace {

using namespace dfsi;

struct Row {
  std::string study, form, coupling;
  int cells = 0, rep = 0;
  double error = 0, wall_seconds = 0, mean_subiterations = 0;
  std::string status = "ok";
};

Row settling_disk_row(const std::string& study, int cells, bool one, coupling::Method method, int rep) {
  settling_disk::Case c;
  c.cells_per_diameter = cells;
  c.one_projection = one;
  c.method = method;
  Row row{study, one ? "1P" : "2P", coupling::name(method), cells, rep};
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

Row sphere_row(int cells, bool one, int rep) {
  const auto c = bluff_body::sphere_case(50, cells, 0.4, one ? bluff_body::Method::Spm1P : bluff_body::Method::Spm2P, 30);
  const double reference = bluff_body::johnson_patel_cd(c.reynolds);
  const auto r = bluff_body::run<3>(c);
  return {"sphere", one ? "1P" : "2P", "fixed", cells, rep, std::abs(r.cd / reference - 1), r.wall_seconds, 1};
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
    fmt::print("{} SPM {} {} d/dx {} (rep {}): error {:.4g}, {:.1f} s, {:.1f} sub-iterations{}\n", r.study, r.form,
               r.coupling, r.cells, r.rep, r.error, r.wall_seconds, r.mean_subiterations,
               r.status == "ok" ? "" : " — " + r.status);
  };
  for (int rep = 0; rep < reps; ++rep)
    for (bool one : {false, true}) {
      if (study == "disk")
        for (int cells : {12, 16, 24}) record(settling_disk_row(study, cells, one, coupling::Method::Aitken, rep));
      else if (study == "sphere")
        for (int cells : {5, 6, 8}) record(sphere_row(cells, one, rep));
      else if (study == "couplings")
        for (auto m : {coupling::Method::Explicit, coupling::Method::Constant, coupling::Method::Aitken,
                       coupling::Method::QuasiNewton})
          record(settling_disk_row(study, 16, one, m, rep));
      else
        fail("accuracy_cost: the study is disk, sphere or couplings, not '{}'", study);
    }
  fmt::print("CSV in {}\n", path.string());
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
