#pragma once
// A disk (d = 0.25 cm, ρs/ρf = 1.5) released from rest at (1, 4) in a closed 2 × 6 cm box of
// fluid (ν = 0.01 cm²/s, g = 980 cm/s²): the set-up of Glowinski et al. (2001) and of thesis
// section 4.2.4, compared with the trajectory of Bergmann, Hovnanian & Iollo (2014) for the
// same box. SPM with two projections (or one, or SIM), strongly coupled with Aitken relaxation;
// the disk lands on the floor and rests there by the soft-sphere collision law.
#include <functional>
#include <limits>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::settling_disk {

using namespace dfsi;

struct Case {
  int cells_per_diameter = 16;
  double cfl = 0.5;
  coupling::Method coupling = coupling::Method::Aitken;
  rigid::Scheme scheme = rigid::Scheme::Bdf3;
  double end_time = 0.5;
  // Lands on the floor and rests there until end_time, or stops at stop_height, before the
  // contact (the studies of the fall alone).
  bool lands = false;
  double stop_height = 0.3;
  // the contact with the floor (collision/soft_sphere.hpp): it lands at a Stokes number
  // ρs/ρf Re/9 near 40, where a wet rebound keeps about half the speed (thesis (6-19))
  collision::SoftSphereParameters contact = [] {
    collision::SoftSphereParameters p;
    p.restitution = p.tangential_restitution = 0.5;
    return p;
  }();
  methods::Method method;                         // SPM 2P with ξ from (3-29) unless set
  double penalty = spm::Parameters<2>{}.penalty;  // η (one projection)
  double thickness_factor = 0;                    // ξ as a multiple of (3-29); 0: the form's own (1 for 2P, 1.3 for 1P)
};

struct Sample {
  double t, x, y, vx, vy;
};

struct Result {
  std::vector<Sample> trajectory;
  double mean_subiterations = 0, peak_fall_speed = 0, wall_seconds = 0;
};

constexpr double diameter = 0.25, nu = 0.01, density_ratio = 1.5, gravity = 980;

// frame(flow, n) is called every frame_interval of time, sample(s) after every step (so that a
// run that dies leaves its trajectory up to there).
inline Result run(const Case& c, const std::function<void(const flow::FractionalStep<2>&, int)>& frame = {},
                  double frame_interval = 0.05, const std::function<void(const Sample&)>& sample = {}) {
  const double h = diameter / c.cells_per_diameter;
  grid::Grid<2> g({int(2 / h + 0.5), int(6 / h + 0.5)}, Vec<2>(0, 0), Vec<2>(2, 6));
  methods::Settings<2> settings;
  settings.length = diameter;
  // (3-29) at the particle Reynolds number of the fall (~300; the correlation was fitted below
  // 100, so this is its extrapolation)
  settings.reynolds = 300;
  settings.cfl = c.cfl;
  settings.thickness_factor = c.thickness_factor;
  settings.spm.gravity = settings.sim.gravity = Vec<2>(0, -gravity);
  settings.spm.penalty = c.penalty;
  // a closed box, no-slip walls, fluid at rest
  return methods::with_solver<collision::SoftSphere>(c.method, g, grid::BoundaryConditions<2>{}, nu, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    rigid::State<2> start;
    start.position = Vec<2>(1, 4);
    solver.add(
        particles::Particle<2>(0, geometry::Sphere<2>{diameter / 2}, density_ratio, start, particles::Motion::Free, c.scheme));
    collision::SoftSphereParameters contact = c.contact;
    // SIM's fits need two cells of fluid between the disk and the floor (thesis 4.2.2): there
    // its contact begins, unless the case gives a range (docs/collision.md)
    if (methods::is_sharp(c.method.interface) && contact.range == 0) contact.range = 2 * h;
    solver.collision() = collision::SoftSphere<2>(contact);
    coupling::Options& options = solver.options();
    options.method = c.coupling;
    options.velocity_scale = 10;  // cm/s, the order of the fall speed
    options.length_scale = diameter;
    options.converge_fluid = false;  // see coupling::Options: the particle converges first

    Result r;
    int frames = 0;
    double next_frame = 0;
    RunSettings<Solver> run;
    run.end_time = c.end_time;
    if (!c.lands) run.stop = [&](const Solver& s) { return s.particles()[0].state().position[1] <= c.stop_height; };
    run.progress_seconds = 5;
    // the disk's CFL number, at least that of 1 cm/s, and at most 1 ms; and the fluid's at most
    // twice that (0.86–0.93 during the fall at 0.5). With the disk's alone the fluid's ran away:
    // as the disk lands, the fluid squeezed from under it outruns it (from 24 cells a diameter
    // the run diverged there), and with explicit coupling it passed 5 at t = 0.124 s
    run.step = [&](const Solver& s) {
      const double speed = std::max(1.0, double(s.particles()[0].state().velocity.norm()));
      const double fluid = flow::speed_over_spacing(s.flow());  // max |u|/Δx
      const double fluid_step = fluid > 0 ? 2 * c.cfl / fluid : std::numeric_limits<double>::infinity();
      return std::min({c.cfl * h / speed, fluid_step, 1e-3, double(s.interface().max_time_step(s.flow()))});
    };
    run.observe = [&](const Solver& s) {
      const auto& st = s.particles()[0].state();
      r.trajectory.push_back({s.time(), st.position[0], st.position[1], st.velocity[0], st.velocity[1]});
      if (sample) sample(r.trajectory.back());
      r.peak_fall_speed = std::max(r.peak_fall_speed, -double(st.velocity[1]));
      if (frame && s.time() >= next_frame - 1e-12) {
        frame(s.flow(), frames++);
        next_frame += frame_interval;
      }
    };
    const RunSummary summary = dfsi::run(solver, run);
    r.mean_subiterations = summary.mean_subiterations;
    r.wall_seconds = summary.wall_seconds;
    return r;
  });
}

// Largest |y − y_Bergmann| over the reference times the run covers, and its time: over the fall
// (above 0.3 cm, before the contact) and over the whole run; and the heights at the end.
struct Deviation {
  double max_dy = 0, at = 0;  // the fall
  int points = 0;
  double max_dy_all = 0, at_all = 0;  // the fall, the landing and the rest
  double end_y = 0, reference_end_y = 0;
};

inline Deviation compare(const Result& r) {
  Deviation d;
  const auto ref = io::read_table(data_file("05-settling-disk/bergmann2014_fig19_falling_disk_2x6_y_vs_t.csv"));
  const auto& tr = r.trajectory;
  d.end_y = tr.back().y;
  for (const auto& row : ref) {
    const double t = row[0], y = row[1];
    if (t > tr.back().t) continue;
    std::size_t i = 1;
    while (i < tr.size() && tr[i].t < t) ++i;
    if (i >= tr.size()) break;
    const double w = (t - tr[i - 1].t) / (tr[i].t - tr[i - 1].t);
    const double dy = std::abs((1 - w) * tr[i - 1].y + w * tr[i].y - y);
    d.reference_end_y = y;
    if (dy > d.max_dy_all) d.max_dy_all = dy, d.at_all = t;
    if (y < 0.3) continue;
    if (dy > d.max_dy) d.max_dy = dy, d.at = t;
    ++d.points;
  }
  return d;
}

}  // namespace dfsi::cases::settling_disk
