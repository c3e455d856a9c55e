#pragma once
// A free disk (d = 1) released from rest in a uniform stream (U = 1) between two walls that move
// with the stream, Re = 400 (thesis section 4.2.3), and the bisection on its density ratio that
// finds where a coupling stops running.
#include <cmath>
#include <map>
#include <string>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::disk_in_channel {

using namespace dfsi;

// The interface methods the map compares: SPM with two projections; SPM with one as the thesis
// has it, each sub-iteration solving the body for the loads of the previous one alone
// ("lagged"); SPM with one projection and the loads' damping (spm::Parameters::
// linearised_loads, the library's default); and the sharp-interface method (hybridised).
enum class Form { TwoProjection, OneProjectionLagged, OneProjection, SharpInterface };
inline const char* label(Form f) {
  switch (f) {
    case Form::TwoProjection: return "2P";
    case Form::OneProjectionLagged: return "1P lagged";
    case Form::OneProjection: return "1P";
    case Form::SharpInterface: return "SIM";
  }
  return "?";
}
inline Form parse_form(const std::string& text) {
  if (text == "spm-2p") return Form::TwoProjection;
  if (text == "spm-1p-lagged") return Form::OneProjectionLagged;
  if (text == "spm-1p") return Form::OneProjection;
  if (text == "sim") return Form::SharpInterface;
  fail("disk in channel: the form is spm-2p, spm-1p, spm-1p-lagged or sim, not '{}'", text);
}

struct Run {
  bool stable = true;
  double failed_at = -1, mean_subiterations = 0, wall_seconds = 0, final_velocity = 0;
  std::string failure;
};

// The channel is 20 × 12 (the thesis's is 50 long; the start-up transient, where the coupling
// fails if it does, is over long before the disk has moved a few diameters downstream).
// penalty: 1P's η (spm::Parameters::penalty).
inline Run run(double density_ratio, coupling::Method method, Form form, int cells, double end_time,
               double penalty = spm::Parameters<2>{}.penalty) {
  constexpr double length = 20, height = 12, reynolds = 400, cfl = 0.3;
  const double h = 1.0 / cells;
  grid::Grid<2> g({int(length * cells), int(height * cells)}, Vec<2>(0, 0), Vec<2>(length, height));
  const auto stream = grid::BoundaryCondition<2>::dirichlet([](const Vec<2>&, double) { return Vec<2>(1, 0); });
  grid::BoundaryConditions<2> bc;
  bc.set(0, 0, stream).set(0, 1, grid::BoundaryCondition<2>::convective_outflow()).set_axis(1, stream);
  methods::Settings<2> settings;
  settings.reynolds = reynolds;
  settings.cfl = cfl;
  settings.spm.linearised_loads = form != Form::OneProjectionLagged;
  settings.spm.penalty = penalty;
  const methods::Method interface {
    form == Form::TwoProjection    ? methods::Interface::Spm2P
    : form == Form::SharpInterface ? methods::Interface::Sim
                                   : methods::Interface::Spm1P
  };
  Run r;
  methods::with_solver(interface, g, bc, 1.0 / reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    solver.flow().set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });  // the stream everywhere, the disk at rest
    rigid::State<2> start;
    start.position = Vec<2>(6, 6);
    solver.add(
        particles::Particle<2>(0, geometry::Sphere<2>{0.5}, density_ratio, start, particles::Motion::Free, rigid::Scheme::Bdf3));
    coupling::Options& options = solver.options();
    options.method = method;
    options.converge_fluid = false;
    options.max_subiterations = 100;

    RunSettings<Solver> run;
    run.end_time = end_time;
    run.progress_seconds = 10;
    run.step = [h](const Solver& s) { return cfl / std::max(1.0 / h, flow::speed_over_spacing(s.flow())); };
    run.observe = [](const Solver& s) {
      const auto& state = s.particles()[0].state();
      // the disk is carried up to the stream's speed: anything far beyond it is the coupling's
      if (!std::isfinite(state.velocity.norm()) || state.velocity.norm() > 3 || std::abs(state.angular_velocity[0]) > 20)
        fail("disk in channel: the particle velocity diverged (|V| = {:.3g}, ω = {:.3g}) at t = {:.4g}", state.velocity.norm(),
             state.angular_velocity[0], s.time());
    };
    {
      ScopedTimer timer(r.wall_seconds);
      try {
        dfsi::run(solver, run);
      } catch (const dfsi::Error& e) {
        r.stable = false;
        r.failed_at = solver.time();
        r.failure = e.what();
      }
    }
    r.mean_subiterations = solver.mean_subiterations();
    r.final_velocity = solver.particles()[0].state().velocity[0];
  });
  return r;
}

// The critical density ratio between 1e-6 and 10, by bisection on log ρs/ρf to a factor of 1.1.
// Near a limit runs and failures can interleave, so a bracket counts only once the four ratios
// above its stable end (each 1.1 times the last) run too; a failure among them moves the
// bracket up and the bisection goes on from there. The result: the lowest ratio found above
// which every ratio tried runs.
struct Threshold {
  double stable = 0, unstable = 0;  // 0: not bracketed on that side
  int runs = 0;
};

inline Threshold bisect(coupling::Method method, Form form, int cells, double end_time, io::CsvWriter& runs,
                        double penalty = spm::Parameters<2>{}.penalty) {
  constexpr double lightest = 1e-6, heaviest = 10, factor = 1.1;
  constexpr int confirmations = 4;
  Threshold t;
  std::map<double, bool> tried;  // ratio → runs
  auto trial = [&](double gamma) {
    if (auto it = tried.find(gamma); it != tried.end()) return it->second;
    const Run r = run(gamma, method, form, cells, end_time, penalty);
    ++t.runs;
    runs.row(std::vector<std::string>{coupling::name(method), label(form), fmt::format("{:.6g}", gamma), r.stable ? "1" : "0",
                                      fmt::format("{:.6g}", r.failed_at), fmt::format("{:.3f}", r.mean_subiterations),
                                      fmt::format("{:.2f}", r.wall_seconds)});
    fmt::print("  {} {} ρs/ρf = {:.4g}: {} ({:.1f} sub-iterations, {:.0f} s)\n", label(form), coupling::name(method), gamma,
               r.stable ? "runs" : fmt::format("fails at T = {:.3f}", r.failed_at), r.mean_subiterations, r.wall_seconds);
    return tried[gamma] = r.stable;
  };
  if (!trial(heaviest)) return t;  // unstable even when heavy
  t.stable = heaviest;
  if (trial(lightest)) {  // stable at the lightest ratio tried
    t.stable = lightest;
    return t;
  }
  t.unstable = lightest;
  for (;;) {
    while (t.stable / t.unstable > factor) {
      const double mid = std::sqrt(t.stable * t.unstable);
      (trial(mid) ? t.stable : t.unstable) = mid;
    }
    double failed = 0;
    for (int j = 1; j <= confirmations && t.stable * std::pow(factor, j) < heaviest && failed == 0; ++j)
      if (!trial(t.stable * std::pow(factor, j))) failed = t.stable * std::pow(factor, j);
    if (failed == 0) return t;
    t.unstable = failed;  // the new bracket: up to the nearest ratio tried above it that runs
    auto it = tried.upper_bound(failed);
    for (; !it->second; ++it) t.unstable = it->first;  // ends: the heaviest ratio runs
    t.stable = it->first;
  }
}

}  // namespace dfsi::cases::disk_in_channel
