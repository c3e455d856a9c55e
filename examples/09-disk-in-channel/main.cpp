// A free disk (d = 1) released from rest in a uniform stream (U = 1) between two walls that move
// with the stream, Re = 400 (thesis section 4.2.3). With a light disk the added mass dominates;
// the stability map finds, by bisection, the smallest density ratio ρs/ρf at which each
// coupling (explicit, constant, Aitken, quasi-Newton) with each SPM form (2P; 1P as the thesis
// has it; 1P with the loads' damping) still runs through the start-up transient (the thesis:
// 0.009 for SPM, 0.025 for SIM).
//   disk_in_channel map [--cells 8] [--end 3] [--sim] [--penalty η]   the map (--sim: of SIM alone)
//   disk_in_channel run --ratio 0.001 --coupling quasi-newton --method spm-1p [--cells 8] [--end 3]
//            one run; the methods are spm-2p, spm-1p, spm-1p-lagged (the thesis's 1P) and sim
#include <CLI/CLI.hpp>
#include <string>

#include "dfsi/cases/disk_in_channel.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

using namespace disk_in_channel;

int main(int argc, char** argv) try {
  CLI::App app{"A free disk released in a uniform stream between moving walls, Re 400: the stability map of the couplings"};
  app.require_subcommand(1);
  int cells = 8;
  double end_time = 3, gamma = 1, penalty = spm::Parameters<2>{}.penalty;
  bool sim_only = false;
  std::string coupling_name = "aitken", form_name = "spm-1p";
  auto common = [&](CLI::App* c) {
    c->add_option("--cells", cells, "cells per diameter")->check(CLI::Range(2, 256))->capture_default_str();
    c->add_option("--end", end_time, "the end time in d / U")->check(CLI::PositiveNumber)->capture_default_str();
    c->add_option("--penalty", penalty, "SPM 1P's penalty η")->check(CLI::PositiveNumber)->capture_default_str();
  };
  CLI::App* map_app = app.add_subcommand("map", "the smallest density ratio each coupling and method runs at, by bisection");
  common(map_app);
  map_app->add_flag("--sim", sim_only, "the map of SIM alone");
  CLI::App* run_app = app.add_subcommand("run", "one run");
  common(run_app);
  run_app->add_option("--ratio", gamma, "the density ratio ρs/ρf")->required()->check(CLI::PositiveNumber);
  run_app->add_option("--coupling", coupling_name, "explicit, constant, aitken or quasi-newton")->capture_default_str();
  run_app->add_option("--method", form_name, "spm-2p, spm-1p, spm-1p-lagged or sim")
      ->check(CLI::IsMember({"spm-2p", "spm-1p", "spm-1p-lagged", "sim"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto out = io::results_dir() / "disk_in_channel";
  if (run_app->parsed()) {
    const auto method = coupling::parse_method(coupling_name);
    const Form form = parse_form(form_name);
    const Run r = run(gamma, method, form, cells, end_time, penalty);
    fmt::print("ρs/ρf {:g}, {} {}: {}; V = {:.4f} at the end, {:.1f} sub-iterations, {:.0f} s\n", gamma, label(form),
               coupling::name(method), r.stable ? "runs" : r.failure, r.final_velocity, r.mean_subiterations, r.wall_seconds);
    return r.stable ? 0 : 1;
  }
  const std::string suffix = sim_only ? "_sim" : "";
  io::CsvWriter runs(out / fmt::format("stability_runs_{}{}.csv", cells, suffix),
                     {"coupling", "form", "density_ratio", "stable", "failed_at", "mean_subiterations", "wall_seconds"});
  io::CsvWriter map(out / fmt::format("stability_map_{}{}.csv", cells, suffix),
                    {"coupling", "form", "lowest_stable_ratio", "highest_unstable_ratio", "runs"});
  const std::vector<Form> forms = sim_only
                                      ? std::vector<Form>{Form::SharpInterface}
                                      : std::vector<Form>{Form::TwoProjection, Form::OneProjectionLagged, Form::OneProjection};
  for (Form form : forms)
    for (auto method :
         {coupling::Method::Explicit, coupling::Method::Constant, coupling::Method::Aitken, coupling::Method::QuasiNewton}) {
      const Threshold t = bisect(method, form, cells, end_time, runs, penalty);
      map.row(std::vector<std::string>{coupling::name(method), label(form), fmt::format("{:.6g}", t.stable),
                                       fmt::format("{:.6g}", t.unstable), std::to_string(t.runs)});
      fmt::print("{} {}: runs at ρs/ρf = {:.4g}, fails at {:.4g}\n", label(form), coupling::name(method), t.stable, t.unstable);
    }
  fmt::print("CSV in {}\n", out.string());
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "disk_in_channel: {}\n", e.what());
  return 1;
}
