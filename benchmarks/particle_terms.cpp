// Cost of the particle terms of SPM at a fixed grid against the number of particles: the
// median time per explicitly coupled step spent on the indicators, loads and forcing
// (spm::ParticleTimes), per cell the particles' boxes cover. It must stay flat as N grows
// (each particle works on its own box, DESIGN decision 5); a loop over all cells per particle
// would grow it like N. The whole step is timed beside it: 2P, 1P with the split penalty (the
// default) and 1P unsplit, whose penalised momentum solve takes conjugate-gradient iterations.
//   usage: particle_terms [cells per axis = 512] [csv file]
#include <cstdlib>
#include <string>
#include <vector>

#include "dfsi/dfsi.hpp"
#include "dfsi/spm/one_projection.hpp"
#include "dfsi/spm/two_projection.hpp"
#include "timing.hpp"

namespace {

using namespace dfsi;

// N disks of diameter 8 cells on a lattice over the unit square, each lattice site jittered.
std::vector<particles::Particle<2>> disks(int count, double h) {
  std::vector<particles::Particle<2>> p;
  const int side = int(std::ceil(std::sqrt(double(count))));
  for (int n = 0; n < count; ++n) {
    rigid::State<2> s;
    const double jitter = 0.1 * std::sin(12.9898 * n);  // deterministic, within a lattice cell
    s.position = Vec<2>((n % side + 0.5 + jitter) / side, (n / side + 0.5 - jitter) / side);
    p.emplace_back(n, geometry::Sphere<2>{4 * h}, 2.0, s, particles::Motion::Free);
  }
  return p;
}

struct Timing {
  double step = 0, particle_terms = 0, solver_iterations = 0;
  long covered = 0;
};

template <class Form>
Timing measure_step(int n, int count, bool split) {
  grid::Grid<2> g({n, n}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;
  bc.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(1, 0)));
  flow::FractionalStep<2> flow(g, bc, 1e-2);
  flow.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
  const double h = 1.0 / n, dt = 0.2 * h;
  auto particles = disks(count, h);
  spm::Parameters<2> parameters;
  parameters.interface_thickness = spm::interface_thickness(h, 8 * h, 10.0, 0.2);
  parameters.split_penalty = split;
  Form spm(g, parameters);
  Timing timing;
  for (const auto& p : particles)
    timing.covered +=
        grid::cells_near(g, p.state().position, p.world_half_extent(), spm::band_width(parameters.interface_thickness)).count();
  for (int warm = 0; warm < 3; ++warm) spm.step(flow, particles, dt);
  std::vector<double> steps, terms, iterations;
  const auto begin = bench::Clock::now();
  while (steps.size() < 15 || (steps.size() < 100 && bench::seconds(begin, bench::Clock::now()) < 3.0)) {
    const double before = spm.particle_times().total();
    const auto t0 = bench::Clock::now();
    spm.step(flow, particles, dt);
    steps.push_back(bench::seconds(t0, bench::Clock::now()));
    terms.push_back(spm.particle_times().total() - before);
    iterations.push_back(flow.last_iterations());
  }
  timing.step = bench::median(steps);
  timing.particle_terms = bench::median(terms);
  timing.solver_iterations = bench::median(iterations);
  return timing;
}

template <class Form>
void measure(const char* form, int n, std::FILE* csv, bool split = true) {
  for (int count : {1, 4, 16, 64, 256}) {
    const Timing t = measure_step<Form>(n, count, split);
    const double per_cell = 1e9 * t.particle_terms / double(t.covered);
    fmt::print(csv, "{},{},{},{},{:.6e},{:.6e},{:.2f},{:g}\n", form, n, count, t.covered, t.step, t.particle_terms, per_cell,
               t.solver_iterations);
    fmt::print(
        "SPM {} {}²: {:3d} particles cover {:6d} cells ({:4.1f}% of the grid): particle terms {:.3f} ms "
        "({:.1f} ns per covered cell) of a {:.3f} ms step; {:g} momentum-solve iterations\n",
        form, n, count, t.covered, 100.0 * double(t.covered) / (double(n) * n), 1e3 * t.particle_terms, per_cell, 1e3 * t.step,
        t.solver_iterations);
  }
}

}  // namespace

int main(int argc, char** argv) try {
  const int n = argc > 1 ? std::atoi(argv[1]) : 512;
  const std::string path = argc > 2 ? argv[2] : (io::results_dir() / "particle_terms.csv").string();
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::FILE* csv = std::fopen(path.c_str(), "w");
  if (!csv) fail("particle_terms: cannot open {}", path);
  fmt::print(csv, "form,n,particles,covered_cells,step_s,particle_terms_s,ns_per_covered_cell,momentum_iterations\n");
  measure<spm::TwoProjection<2>>("2P", n, csv);
  measure<spm::OneProjection<2>>("1P", n, csv);
  measure<spm::OneProjection<2>>("1P unsplit", n, csv, false);
  std::fclose(csv);
  fmt::print("CSV in {}\n", path);
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
