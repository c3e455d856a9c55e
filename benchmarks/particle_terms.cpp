// Cost of the particle terms of SPM at a fixed grid against the number of particles: the
// median time of an explicitly coupled SPM step with N disks minus that with none, per cell
// the particles' boxes cover. It must stay flat as N grows (each particle works on its own
// box, DESIGN decision 5); a loop over all cells per particle would grow it like N.
//   usage: particle_terms [cells per axis = 256] [csv file]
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

template <class Form>
double median_step(int n, int count, long& covered) {
  grid::Grid<2> g({n, n}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;
  bc.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(1, 0)));
  flow::FractionalStep<2> flow(g, bc, 1e-2);
  flow.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
  const double h = 1.0 / n, dt = 0.2 * h;
  auto particles = disks(count, h);
  spm::Parameters<2> parameters;
  parameters.interface_thickness = spm::interface_thickness(h, 10.0, 0.2);
  Form spm(g, parameters);
  covered = 0;
  for (const auto& p : particles)
    covered += spm::cells_near(g, p.state().position, p.world_half_extent(), spm::band_width(parameters.interface_thickness)).count();
  for (int warm = 0; warm < 3; ++warm) spm.step(flow, particles, dt);
  std::vector<double> times;
  const auto begin = bench::Clock::now();
  while (times.size() < 15 || (times.size() < 100 && bench::seconds(begin, bench::Clock::now()) < 3.0)) {
    const auto t0 = bench::Clock::now();
    spm.step(flow, particles, dt);
    times.push_back(bench::seconds(t0, bench::Clock::now()));
  }
  return bench::median(times);
}

template <class Form>
void measure(const char* form, int n, std::FILE* csv) {
  long none = 0;
  const double base = median_step<Form>(n, 0, none);
  for (int count : {1, 4, 16, 64, 256}) {
    long covered = 0;
    const double t = median_step<Form>(n, count, covered);
    const double particle = t - base;
    fmt::print(csv, "{},{},{},{},{:.6e},{:.6e},{:.2f}\n", form, n, count, covered, base, t, 1e9 * particle / double(covered));
    fmt::print("SPM {} {}²: {:3d} particles cover {:6d} cells ({:4.1f}% of the grid): step {:.3f} ms, {:.3f} ms without "
               "particles; {:.1f} ns per covered cell\n",
               form, n, count, covered, 100.0 * double(covered) / (double(n) * n), 1e3 * t, 1e3 * base,
               1e9 * particle / double(covered));
  }
}

}  // namespace

int main(int argc, char** argv) try {
  const int n = argc > 1 ? std::atoi(argv[1]) : 256;
  const std::string path = argc > 2 ? argv[2] : (io::results_dir() / "particle_terms.csv").string();
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::FILE* csv = std::fopen(path.c_str(), "w");
  if (!csv) fail("particle_terms: cannot open {}", path);
  fmt::print(csv, "form,n,particles,covered_cells,step_without_s,step_with_s,ns_per_covered_cell\n");
  measure<spm::TwoProjection<2>>("2P", n, csv);
  measure<spm::OneProjection<2>>("1P", n, csv);
  std::fclose(csv);
  fmt::print("CSV in {}\n", path);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
