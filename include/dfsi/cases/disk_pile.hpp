#pragma once
// 100 disks (d = 1, ρs/ρf = 2) poured into a closed box of fluid from a jittered lattice: they
// settle onto the floor and each other into a pile that must come to rest, its contacts holding
// (the soft-sphere law, collision/soft_sphere.hpp). Lengths in units of d, times of √(d/g).
#include <random>
#include <vector>

#include "dfsi/collision/cell_list.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::disk_pile {

struct Case {
  int cells_per_diameter = 8;
  int columns = 10, rows = 10;
  double width = 12, height = 24;  // of the box
  double density_ratio = 2, viscosity = 0.05, gravity = 1;
  double end_time = 120, cfl = 0.5;
  collision::SoftSphereParameters contact = [] {
    collision::SoftSphereParameters p;
    p.restitution = p.tangential_restitution = 0.5;
    p.friction = 0.3;
    p.max_overlap = 0.0025;  // the course: a stack holds within four times it
    return p;
  }();
  methods::Method method{methods::Interface::Spm2P, true};  // the calibrated thickness
  std::filesystem::path output;                             // VTI frames and series, if not empty
};

// What the pile does, step by step.
struct Sample {
  double t = 0;
  double kinetic_energy = 0;  // of the bodies, translation and rotation
  double deepest = 0;         // overlap, body–body or body–floor/wall, over the diameter
  double fastest = 0;         // body speed
  double highest = 0;         // the top of the pile (the highest centre)
};

struct Result {
  std::vector<Sample> samples;
  double wall_seconds = 0, mean_subiterations = 0;
};

constexpr double diameter = 1;

// The deepest overlap of the disks with each other and the box's walls, from their centres.
template <class Solver>
double deepest_overlap(const Solver& s, const grid::Grid<2>& g, collision::CellList<2>& cells,
                       std::vector<std::pair<int, int>>& pairs, std::vector<Vec<2>>& centres, std::vector<double>& radii) {
  const auto& bodies = s.particles();
  centres.clear();
  radii.assign(bodies.size(), diameter / 2);
  double deepest = 0;
  for (const auto& b : bodies) {
    const Vec<2> x = b.state().position;
    centres.push_back(x);
    for (int d = 0; d < 2; ++d)
      deepest = std::max({deepest, diameter / 2 - (x[d] - g.lower(d)), diameter / 2 - (g.upper(d) - x[d])});
  }
  cells.pairs(centres, radii, 0.0, pairs);
  for (const auto& [i, j] : pairs)
    deepest = std::max(deepest, diameter - (centres[std::size_t(i)] - centres[std::size_t(j)]).norm());
  return deepest / diameter;
}

inline Result run(const Case& c) {
  const double h = diameter / c.cells_per_diameter;
  grid::Grid<2> g({int(c.width / h + 0.5), int(c.height / h + 0.5)}, Vec<2>(0, 0), Vec<2>(c.width, c.height));
  methods::Settings<2> settings;
  settings.length = diameter;
  settings.cfl = c.cfl;
  settings.reynolds = 10;  // about that of the fall, for the calibrated thickness
  settings.spm.gravity = settings.sim.gravity = Vec<2>(0, -c.gravity);
  return methods::with_solver<collision::SoftSphere>(c.method, g, grid::BoundaryConditions<2>{}, c.viscosity, settings,
                                                     [&](auto& solver) {
                                                       using Solver = std::decay_t<decltype(solver)>;
                                                       // a lattice in the box's upper half, each disk moved by up to a twentieth
                                                       // of d
                                                       std::mt19937 random(11);
                                                       std::uniform_real_distribution<double> jitter(-0.05, 0.05);
                                                       const double dx = c.width / c.columns, dy = 1.2 * diameter;
                                                       for (int r = 0; r < c.rows; ++r)
                                                         for (int k = 0; k < c.columns; ++k) {
                                                           rigid::State<2> start;
                                                           start.position = Vec<2>((k + 0.5) * dx + jitter(random),
                                                                                   c.height - (r + 1) * dy + jitter(random));
                                                           solver.add(particles::Particle<2>(r * c.columns + k,
                                                                                             geometry::Sphere<2>{diameter / 2},
                                                                                             c.density_ratio, start));
                                                         }
                                                       solver.collision() = collision::SoftSphere<2>(c.contact);
                                                       coupling::Options& options = solver.options();
                                                       options.velocity_scale = std::sqrt(c.gravity * diameter);
                                                       options.length_scale = diameter;

                                                       Result result;
                                                       collision::CellList<2> cells;
                                                       std::vector<std::pair<int, int>> pairs;
                                                       std::vector<Vec<2>> centres;
                                                       std::vector<double> radii;
                                                       RunSettings<Solver> run;
                                                       run.end_time = c.end_time;
                                                       run.cfl = c.cfl;
                                                       run.output = c.output;
                                                       run.frame_interval = c.output.empty() ? 0 : 2.0;
                                                       run.progress_seconds = 10;
                                                       run.observe = [&](const Solver& s) {
                                                         Sample sample;
                                                         sample.t = s.time();
                                                         for (const auto& b : s.particles()) {
                                                           const auto& st = b.state();
                                                           const auto& m = b.body().mass();
                                                           sample.kinetic_energy +=
                                                               0.5 * m.mass * st.velocity.squaredNorm() +
                                                               0.5 * m.inertia[0] * st.angular_velocity.squaredNorm();
                                                           sample.fastest = std::max(sample.fastest, double(st.velocity.norm()));
                                                           sample.highest = std::max(sample.highest, double(st.position[1]));
                                                         }
                                                         sample.deepest = deepest_overlap(s, g, cells, pairs, centres, radii);
                                                         result.samples.push_back(sample);
                                                       };
                                                       const RunSummary summary = dfsi::run(solver, run);
                                                       result.wall_seconds = summary.wall_seconds;
                                                       result.mean_subiterations = summary.mean_subiterations;
                                                       return result;
                                                     });
}

// The pile's record: the deepest overlap over the run, the peak kinetic energy and the energy
// at the end.
struct Summary {
  double deepest = 0, peak_energy = 0, end_energy = 0;
};

inline Summary summarise(const Result& r) {
  Summary s;
  for (const Sample& x : r.samples) {
    s.deepest = std::max(s.deepest, x.deepest);
    s.peak_energy = std::max(s.peak_energy, x.kinetic_energy);
  }
  if (!r.samples.empty()) s.end_energy = r.samples.back().kinetic_energy;
  return s;
}

}  // namespace dfsi::cases::disk_pile
