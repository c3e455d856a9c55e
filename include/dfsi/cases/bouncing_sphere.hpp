#pragma once
// A steel sphere bouncing on a wall in RV10 oil (thesis 6.5.1.1; Gondret, Lance & Petit 2002,
// St = 152): d = 3 mm, ρs = 7800 kg/m³ in oil of ρf = 935 kg/m³ and μ = 0.01 Pa s, falling at
// about 0.586 m/s when it meets the floor (Re = 164). In units of d and √(d/g): ρs/ρf = 8.342,
// ν = 0.02085 (Re 164 at the speed U = 3.42 of Fr = U²/(g d) = 11.7). The sphere starts 15 d
// above the floor at the measured approach speed, in fluid at rest, and settles to the
// method's own fall speed before it lands; the run's clock
// is set so that it crosses the experiment's first gap (3.04 d, 15.6 ms before contact) at the
// experiment's time; gap and times are then compared with the measured trajectory
// (examples/15-bouncing-sphere/gondret2002_St152_gap_exp.csv). The contact: the thesis's wet
// simplified spring (e from the Stokes number, (6-19)), or the soft sphere with the dry
// restitution of steel on glass and the lubrication film below the grid's resolution.
#include <cmath>
#include <limits>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/collision/simplified_spring.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::bouncing_sphere {

constexpr double density_ratio = 7800.0 / 935.0, reynolds = 164;
constexpr double time_unit = 0.017487, diameter_m = 0.003;           // √(d/g) in s, d in m
constexpr double approach_speed = 0.586 / (diameter_m / time_unit);  // the measured one, in √(g d)
constexpr double viscosity = approach_speed / reynolds;              // ν in d √(g d)

enum class Law { WetSimplifiedSpring, LubricatedSoftSphere };
inline const char* name(Law law) { return law == Law::WetSimplifiedSpring ? "wet-sscm" : "lubricated-soft-sphere"; }

struct Case {
  int cells_per_diameter = 8;
  double width = 6, height = 18;  // the box, closed
  double start_gap = 15;
  double end_time = 14, cfl = 0.4;
  Law law = Law::WetSimplifiedSpring;
  double course = 0.1;            // σ of the simplified spring, of d
  double dry_restitution = 0.97;  // of the soft sphere: steel on glass
  double film_cells = 1;          // of the soft sphere: the lubrication below this gap
  methods::Method method{methods::Interface::Spm2P, true};
  // the runner's series and checkpoints (cases/common.hpp, run_at_cfl); none when empty
  std::filesystem::path output;
};

struct Sample {
  double t = 0, gap = 0, w = 0;  // t in the experiment's time (s), gap over d, the vertical speed over √(g d)
};

struct Result {
  std::vector<Sample> samples;
  double wall_seconds = 0, mean_subiterations = 0;
};

namespace detail {
template <template <int, class> class Collision>
Result run(const Case& c, const Collision<3, double>& collision) {
  std::array<int, 3> cells;
  cells.fill(int(c.width * c.cells_per_diameter + 0.5));
  cells[1] = int(c.height * c.cells_per_diameter + 0.5);
  grid::Grid<3> g(cells, Vec<3>::Zero(), Vec<3>(c.width, c.height, c.width));
  methods::Settings<3> settings;
  settings.reynolds = reynolds;
  settings.cfl = c.cfl;
  settings.spm.gravity = settings.sim.gravity = Vec<3>(0, -1, 0);
  return methods::with_solver<Collision>(c.method, g, grid::BoundaryConditions<3>{}, viscosity, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    rigid::State<3> s;
    s.position = Vec<3>(c.width / 2, 0.5 + c.start_gap, c.width / 2);
    s.velocity = Vec<3>(0, -approach_speed, 0);
    solver.add(particles::Particle<3>(0, geometry::Sphere<3>{0.5}, density_ratio, s));
    solver.collision() = collision;
    solver.options().velocity_scale = approach_speed;
    solver.options().length_scale = 1;
    Result result;
    RunSettings<Solver> run = run_at_cfl<Solver>(c.end_time, c.cfl, c.output);
    run.observe = [&](const Solver& solver) {
      const auto& st = solver.particles()[0].state();
      result.samples.push_back({solver.time(), double(st.position[1]) - 0.5, double(st.velocity[1])});
    };
    const RunSummary summary = dfsi::run(solver, run);
    result.wall_seconds = summary.wall_seconds;
    result.mean_subiterations = summary.mean_subiterations;
    // the experiment's clock: the first measured gap crossed at its time
    const auto ref = io::read_table(data_file("15-bouncing-sphere/gondret2002_St152_gap_exp.csv"));
    const double first_gap = ref.front()[1] / diameter_m, first_t = ref.front()[0];
    double crossing = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 1; i < result.samples.size() && std::isnan(crossing); ++i) {
      const Sample &a = result.samples[i - 1], &b = result.samples[i];
      if (a.gap >= first_gap && b.gap < first_gap) crossing = a.t + (a.gap - first_gap) / (a.gap - b.gap) * (b.t - a.t);
    }
    for (Sample& x : result.samples) x.t = first_t + (x.t - crossing) * time_unit;
    return result;
  });
}
}  // namespace detail

inline Result run(const Case& c) {
  if (c.law == Law::LubricatedSoftSphere) {
    collision::SoftSphereParameters p;
    p.restitution = p.tangential_restitution = c.dry_restitution;
    p.lubrication.viscosity = viscosity;  // ρf = 1
    p.lubrication.cells = c.film_cells;
    return detail::run(c, collision::SoftSphere<3>(p));
  }
  collision::SimplifiedSpringParameters p;
  p.course = c.course;
  p.viscosity = viscosity;  // ρf = 1: e from the Stokes number (6-19)
  return detail::run(c, collision::SimplifiedSpring<3>(p));
}

// The first impact (the gap's first minimum) and the first rebound's apex (the maximum after
// it), simulated and measured.
struct Bounce {
  double impact_t = 0, apex_t = 0, apex_gap = 0;
};

inline Bounce first_bounce(const std::vector<std::pair<double, double>>& t_gap) {
  Bounce b;
  std::size_t i = 1;
  while (i + 1 < t_gap.size() && !(t_gap[i].second <= t_gap[i - 1].second && t_gap[i].second < t_gap[i + 1].second)) ++i;
  b.impact_t = t_gap[i].first;
  while (i + 1 < t_gap.size() && !(t_gap[i].second >= t_gap[i - 1].second && t_gap[i].second > t_gap[i + 1].second)) ++i;
  b.apex_t = t_gap[i].first, b.apex_gap = t_gap[i].second;
  return b;
}

struct Comparison {
  Bounce simulated, measured;
};

inline Comparison compare(const Result& r) {
  std::vector<std::pair<double, double>> sim, exp;
  for (const Sample& x : r.samples) sim.emplace_back(x.t, x.gap);
  for (const auto& row : io::read_table(data_file("15-bouncing-sphere/gondret2002_St152_gap_exp.csv")))
    exp.emplace_back(row[0], row[1] / diameter_m);
  return {first_bounce(sim), first_bounce(exp)};
}

}  // namespace dfsi::cases::bouncing_sphere
