#pragma once
// The run loop of a dfsi::Solver (DESIGN: one run loop in the library, which scenes and examples
// drive): the step rule, the outputs (the bodies' trajectories and loads, probes, as CSV; VTI frames),
// a checkpoint every so many seconds of wall time and the restart from it, blow-up detection
// that stops the run with the step and keeps the outputs and checkpoint of the last good step,
// and the progress line.
//
//   dfsi::RunSettings<decltype(solver)> settings;
//   settings.end_time = 0.3;
//   settings.output = "results/disk";
//   dfsi::run(solver, settings);
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "dfsi/core/progress.hpp"
#include "dfsi/diagnostics/divergence.hpp"
#include "dfsi/diagnostics/probes.hpp"
#include "dfsi/diagnostics/trajectory.hpp"
#include "dfsi/flow/step_size.hpp"
#include "dfsi/io/checkpoint.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/io/vti.hpp"
#include "dfsi/linalg/fft.hpp"

namespace dfsi {

// Whether a run goes on from a checkpoint: never (it starts afresh and removes an old one), one
// that must be there (dfsi-run --restart), or one if there is (a study that is run again until it
// has finished).
enum class Restart { Never, Required, IfFound };

// Where a study keeps its checkpoints (empty: none) and how often, in seconds of wall time.
struct Checkpoints {
  std::filesystem::path path;
  double seconds = 600;
};

struct RunSummary {
  long steps = 0;
  double time = 0, wall_seconds = 0, mean_subiterations = 0;
  bool stopped = false;  // by RunSettings::stop
};

template <class Solver>
struct RunSettings {
  double end_time = 1;
  double cfl = 0.5;  // of Solver::time_step
  double dt_max = std::numeric_limits<double>::infinity();
  std::function<double(const Solver&)> step;   // the step rule instead of the CFL's
  std::function<bool(const Solver&)> stop;     // ends the run early when true
  std::function<void(const Solver&)> observe;  // after each accepted step (and at the start)
  double cfl_limit = 5;                        // above it the run is diverging
  // Output: trajectory.csv and loads.csv (every body, every step), frame_NNNN.vti every
  // frame_interval (0: none); nothing when empty.
  std::filesystem::path output;
  double frame_interval = 0;
  // Points where probes.csv records the velocity or the pressure every step (diagnostics/probes.hpp).
  std::vector<diagnostics::Probe<Solver::dimension>> probes;
  // A checkpoint of the whole run every checkpoint_seconds of wall time, in `checkpoint` (empty:
  // output/checkpoint; none if both are empty), removed when the run ends; key names what it must
  // be of (a restarted run may not differ). A restart cuts the output's series back to its time.
  double checkpoint_seconds = 300;
  std::filesystem::path checkpoint;
  std::string key;
  Restart restart = Restart::Never;
  // The caller's own state between steps (what its observe hook has gathered), kept in the
  // checkpoint beside the solver's: set with keep(), from one visitor of either archive.
  std::function<void(io::CheckpointWriter&)> save_also;
  std::function<void(io::CheckpointReader&)> restore_also;
  template <class Visit>
  void keep(Visit visit) {
    save_also = visit;
    restore_also = visit;
  }
  // A study rerun until it ends: checkpoints as `every` says, of the run `what` names, and a
  // rerun goes on from the one it finds.
  void resume_from(const Checkpoints& every, std::string what) {
    checkpoint = every.path;
    checkpoint_seconds = every.seconds;
    key = std::move(what);
    restart = Restart::IfFound;
  }
  // FFTW's plans (linalg::export_fft_wisdom): empty, output/fftw_wisdom, read on a restart and
  // removed at the end; given, read if there and written, so that runs given it plan alike.
  std::filesystem::path fft_wisdom;
  double progress_seconds = 2;
};

namespace detail {
// Cuts a CSV series back to its header and the rows whose first column (t) is at most t_end.
inline void keep_rows_until(const std::filesystem::path& path, double t_end) {
  std::ifstream in(path);
  if (!in) fail("restart: the series {} is missing", path.string());
  std::string line, kept;
  std::getline(in, line);
  kept = line + '\n';
  while (std::getline(in, line))
    if (std::strtod(line.c_str(), nullptr) <= t_end * (1 + 1e-14)) kept += line + '\n';
  in.close();
  io::write_atomically(path, [&](std::ostream& out) { out << kept; });
}

template <class Solver>
std::filesystem::path wisdom_file(const RunSettings<Solver>& s) {
  return s.fft_wisdom.empty() ? s.output / "fftw_wisdom" : s.fft_wisdom;
}

// A fresh run's folder holds none of an earlier run's files (its frames would lie beside the
// new ones); a run in progress has no summary.toml, which is written last (write_summary).
inline void clear_run_files(const std::filesystem::path& output, bool restarted) {
  if (output.empty() || !std::filesystem::exists(output)) return;
  std::filesystem::remove(output / "summary.toml");
  if (restarted) return;
  for (const auto& entry : std::filesystem::directory_iterator(output)) {
    const std::string name = entry.path().filename().string();
    if ((name.rfind("frame_", 0) == 0 && entry.path().extension() == ".vti") || name == "trajectory.csv" || name == "loads.csv" ||
        name == "probes.csv")
      std::filesystem::remove(entry.path());
  }
}

// summary.toml: how the run ended (finished, stopped by its stop rule, diverged), where, and
// what it cost; written last, so that a folder without it is of a run that was killed.
inline void write_summary(const std::filesystem::path& output, const std::string& status, const std::string& reason,
                          const RunSummary& r) {
  if (output.empty()) return;
  io::write_atomically(output / "summary.toml", [&](std::ostream& out) {
    out << fmt::format("status = \"{}\"\n", status);
    if (!reason.empty()) out << fmt::format("reason = \"{}\"\n", reason);
    out << fmt::format("time = {:.17g}\nsteps = {}\nwall_seconds = {:.3f}\nmean_subiterations = {:.4f}\n", r.time, r.steps,
                       r.wall_seconds, r.mean_subiterations);
  });
}

template <class Solver>
std::filesystem::path checkpoint_file(const RunSettings<Solver>& s) {
  return !s.checkpoint.empty() || s.output.empty() ? s.checkpoint : s.output / "checkpoint";
}

// loads.csv: each body's hydrodynamic force (with buoyancy) and torque of the last pass.
template <int dim>
std::vector<std::string> load_columns() {
  std::vector<std::string> c{"t", "id"};
  for (int d = 0; d < dim; ++d) c.push_back(std::string("f") + "xyz"[d]);
  if (dim == 2) c.push_back("torque_z");
  else c.insert(c.end(), {"torque_x", "torque_y", "torque_z"});
  return c;
}
}  // namespace detail

// Before the solver is built (its FFT plans are made then): the plans of the run before, for a
// restart or for settings that share FFTW's wisdom.
template <class Solver>
void plan_as_before(const RunSettings<Solver>& s) {
  const auto wisdom = detail::wisdom_file(s);
  if ((s.restart != Restart::Never || !s.fft_wisdom.empty()) && !s.output.empty() && std::filesystem::exists(wisdom))
    linalg::import_fft_wisdom(wisdom);
}

// A solver built with its bodies added (after plan_as_before); a restart needs it built as the
// run before was.
template <class Solver>
RunSummary run(Solver& solver, const RunSettings<Solver>& s) {
  constexpr int dim = Solver::dimension;
  const auto& flow = solver.flow();
  const bool writes = !s.output.empty();
  const bool own_wisdom = s.fft_wisdom.empty();
  const auto wisdom = detail::wisdom_file(s);
  if (writes && !own_wisdom) linalg::export_fft_wisdom(wisdom);

  io::CheckpointFile checkpoint(detail::checkpoint_file(s), s.checkpoint_seconds);
  int frame = 0;
  double next_frame = 0;
  const auto visit = [&](auto& archive) {
    constexpr bool saving = std::is_same_v<std::decay_t<decltype(archive)>, io::CheckpointWriter>;
    if constexpr (saving)
      if (writes) linalg::export_fft_wisdom(wisdom);  // with every plan made so far
    archive.same("run.key", s.key);
    solver.checkpoint(archive);
    archive.value("run.frame", frame);
    archive.value("run.next_frame", next_frame);
    if constexpr (saving) {
      if (s.save_also) s.save_also(archive);
    } else if (s.restore_also) {
      s.restore_also(archive);
    }
  };
  bool restarted = false;
  if (s.restart == Restart::Never) {
    checkpoint.remove();  // of an earlier run: this one starts afresh
  } else {
    if (s.restart == Restart::Required && !(checkpoint.enabled() && std::filesystem::exists(checkpoint.path())))
      fail("restart: there is no checkpoint {} to go on from", checkpoint.path().string());
    try {
      restarted = checkpoint.restore(visit);
    } catch (const Error& e) {
      throw io::CheckpointError(
          fmt::format("{}\nTo start afresh, remove {} (dfsi-run: run without --restart).", e.what(), checkpoint.path().string()));
    }
  }
  if (restarted) {
    if (flow.time() > s.end_time * (1 + 1e-12))
      fail("restart: the checkpoint {} is at t = {:.6g}, after this run's end {:.6g}", checkpoint.path().string(), flow.time(),
           s.end_time);
    if (writes)
      for (const char* series : {"trajectory.csv", "loads.csv", "probes.csv"})
        if (std::filesystem::exists(s.output / series)) detail::keep_rows_until(s.output / series, flow.time());
    fmt::print("restarted from {} at t = {:.6g}, step {}\n", checkpoint.path().string(), flow.time(), flow.steps());
    std::fflush(stdout);
  }

  if (writes) {
    std::filesystem::create_directories(s.output);
    detail::clear_run_files(s.output, restarted);
  }
  std::optional<diagnostics::TrajectoryWriter<dim>> trajectory;
  std::optional<io::CsvWriter> loads;
  std::optional<io::VtiWriter<dim>> vti;
  std::optional<io::CsvWriter> probes;
  if (writes) {
    trajectory.emplace(s.output / "trajectory.csv", restarted);
    loads.emplace(s.output / "loads.csv", detail::load_columns<dim>(), restarted);
    loads->set_digits(17);
    if (s.frame_interval > 0) vti.emplace(flow.grid());
    if (!s.probes.empty()) {
      probes.emplace(s.output / "probes.csv", diagnostics::probe_columns(s.probes, flow.grid()), restarted);
      probes->set_digits(17);
    }
  }
  std::vector<double> row;  // one loads row, kept between steps
  const auto write = [&](bool with_loads) {
    if (s.observe) s.observe(solver);
    if (!writes) return;
    const double t = flow.time();
    trajectory->write(t, solver.particles());
    if (with_loads)
      for (std::size_t n = 0; n < solver.particles().size(); ++n) {
        const auto& l = solver.interface().loads()[n];
        row.assign({t, double(solver.particles()[n].id())});
        for (int d = 0; d < dim; ++d) row.push_back(double(l.force[d]));
        for (int i = 0; i < l.torque.size(); ++i) row.push_back(double(l.torque[i]));
        loads->row(row);
      }
    if (probes) {
      row.assign({t});
      diagnostics::append_probe_values(s.probes, flow, row);
      probes->row(row);
    }
    if (vti && t >= next_frame - 1e-12) {
      vti->clear();
      vti->add("velocity", flow.velocity()).add("pressure", flow.pressure());
      vti->write(s.output / fmt::format("frame_{:04d}.vti", frame++), t);
      next_frame += s.frame_interval;
    }
  };
  if (!restarted) write(false);  // no loads before the first step

  RunSummary summary;
  Progress progress(s.end_time, s.progress_seconds);
  progress.set_start_time(flow.time());
  const auto summarise = [&] {
    summary.steps = flow.steps();
    summary.time = flow.time();
    summary.wall_seconds = checkpoint.earlier_seconds() + progress.elapsed();
    summary.mean_subiterations = solver.mean_subiterations();
  };
  // A diverging run stops with the step and the reason; its series end at the state where the
  // growth began, which is kept as the checkpoint, so that no diverged row follows it.
  diagnostics::DivergenceWatch watch(s.cfl_limit, s.cfl, s.end_time);
  long sign_step = -1;
  double sign_time = 0;
  const auto stop = [&](const std::string& what, const std::string& reason) {
    trajectory.reset();
    loads.reset();
    probes.reset();
    std::string kept;
    if (sign_step >= 0) {
      if (writes)
        for (const char* series : {"trajectory.csv", "loads.csv", "probes.csv"})
          if (std::filesystem::exists(s.output / series)) detail::keep_rows_until(s.output / series, sign_time);
      kept = fmt::format("; the state of step {} (t = {:.6g}), where the growth began, is kept", sign_step, sign_time);
      if (checkpoint.enabled()) kept += " in " + checkpoint.path().string();
      if (writes) kept += ", and the series end there";
    } else if (checkpoint.enabled() && std::filesystem::exists(checkpoint.path())) {
      kept = "; the last checkpoint is kept in " + checkpoint.path().string();
    }
    summarise();
    detail::write_summary(s.output, "diverged", reason, summary);
    fail("run: {} at step {} (t = {:.6g}): {}{}", what, flow.steps(), flow.time(), reason, kept);
  };
  for (bool last = !(flow.time() < s.end_time - 1e-12 * std::max(1.0, std::abs(s.end_time))); !last;) {
    if (s.stop && s.stop(solver)) {
      summary.stopped = true;
      break;
    }
    const double rule = std::min(s.step ? s.step(solver) : solver.time_step(s.cfl), s.dt_max);
    const double remaining = s.end_time - flow.time(), dt = flow::step_to_end(rule, remaining);
    last = flow::reaches_end(dt, remaining);
    try {
      solver.step(dt);
    } catch (const Error& e) {  // no convergence, a body leaving the domain: the step was not taken
      stop("stopped", fmt::format("the step to t = {:.6g} failed: {}", flow.time() + dt, e.what()));
    }
    const double speed = flow::speed_over_spacing(flow), cfl = dt * speed;
    const std::string why = watch.after_step(speed, dt, flow.time());
    if (!why.empty()) stop("diverged", why);
    if (watch.growth_began()) {
      sign_step = flow.steps();
      sign_time = flow.time();
      checkpoint.save(visit, progress.elapsed());
    } else if (!watch.growing()) {
      sign_step = -1;  // it grew, and settled: no sign
    }
    write(true);
    progress.update(flow.steps(), flow.time(), dt, cfl, int(solver.mean_subiterations()));
    checkpoint.save_if_due(visit, progress.elapsed());
  }
  progress.update(flow.steps(), flow.time(), 0, 0, 0, true);
  checkpoint.remove();
  if (writes && own_wisdom) std::filesystem::remove(wisdom);
  summarise();
  trajectory.reset();  // closed before the summary says the run is complete
  loads.reset();
  probes.reset();
  detail::write_summary(s.output, summary.stopped ? "stopped" : "finished", "", summary);
  return summary;
}

}  // namespace dfsi
