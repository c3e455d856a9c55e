// A free disk (d = 1) released from rest in a uniform stream (U = 1) between two walls that move
// with the stream, Re = 400 (thesis section 4.2.3). With a light disk the added mass dominates;
// the stability map finds, by bisection, the smallest density ratio ρs/ρf at which each
// coupling (explicit, constant, Aitken, quasi-Newton) with each SPM form (2P; 1P as the thesis
// has it; 1P with the loads' damping) still runs through the start-up transient (the thesis:
// 0.009 for SPM, 0.025 for SIM).
//   usage: disk_in_channel map [cells per diameter = 8] [end time = 3]
//          disk_in_channel run <ρs/ρf> <explicit|constant|aitken|quasi-newton> <2p|1p|1p-lagged|sim> [cells = 8] [end time = 3]
//          disk_in_channel map [cells] [end time] sim        the map of SIM alone
#include <cstdlib>

#include "disk_in_channel.hpp"

using namespace disk_in_channel;

int main(int argc, char** argv) try {
  const std::string mode = argc > 1 ? argv[1] : "map";
  const auto out = io::results_dir() / "disk_in_channel";
  if (mode == "run") {
    if (argc < 5)
      fail(
          "usage: disk_in_channel run <density ratio> <explicit|constant|aitken|quasi-newton> <2p|1p|1p-lagged|sim> [cells] "
          "[end time]");
    const double gamma = std::atof(argv[2]);
    const auto method = coupling::parse_method(argv[3]);
    const Form form = parse_form(argv[4]);
    const int cells = argc > 5 ? std::atoi(argv[5]) : 8;
    const double end_time = argc > 6 ? std::atof(argv[6]) : 3;
    const Run r = run(gamma, method, form, cells, end_time);
    fmt::print("ρs/ρf {:g}, {} {}: {}; V = {:.4f} at the end, {:.1f} sub-iterations, {:.0f} s\n", gamma, label(form),
               coupling::name(method), r.stable ? "runs" : r.failure, r.final_velocity, r.mean_subiterations, r.wall_seconds);
    return r.stable ? 0 : 1;
  }
  if (mode != "map") fail("disk_in_channel: the mode is map or run, not '{}'", mode);
  const int cells = argc > 2 ? std::atoi(argv[2]) : 8;
  const double end_time = argc > 3 ? std::atof(argv[3]) : 3;
  const bool sim_only = argc > 4 && std::string(argv[4]) == "sim";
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
      const Threshold t = bisect(method, form, cells, end_time, runs);
      map.row(std::vector<std::string>{coupling::name(method), label(form), fmt::format("{:.6g}", t.stable),
                                       fmt::format("{:.6g}", t.unstable), std::to_string(t.runs)});
      fmt::print("{} {}: runs at ρs/ρf = {:.4g}, fails at {:.4g}\n", label(form), coupling::name(method), t.stable, t.unstable);
    }
  fmt::print("CSV in {}\n", out.string());
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
