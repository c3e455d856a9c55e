// Cost of one fractional-step time step: median wall time per step and per cell, the share
// spent in the pressure (Poisson) and viscous (Helmholtz) solves, peak memory, and a bare
// FFTW transform pair of the same size for reference. One configuration per process, so
// that the peak resident memory is that configuration's own.
//   usage: flow_step <dim> <cells per axis> <fft|cholmod|eigen-cg|petsc> [csv file]
// The case is a lid-driven cavity (walls on every side, so the FFT backend uses DCT/DST).
#include <fftw3.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "dfsi/dfsi.hpp"
#include "dfsi/linalg/cholmod/cholmod.hpp"
#ifdef DFSI_HAVE_PETSC
#include "dfsi/linalg/petsc/petsc.hpp"
#endif
#include "timing.hpp"

namespace {

using namespace dfsi;
using bench::Clock;
using bench::median;
using bench::seconds;

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// Median time of an FFTW DCT-II/DCT-III pair on n cells (the transforms of a Neumann Poisson solve).
template <int dim>
double fftw_pair_seconds(int n) {
  int size[dim];
  fftw_r2r_kind fwd[dim], bwd[dim];
  std::ptrdiff_t count = 1;
  for (int d = 0; d < dim; ++d) {
    size[d] = n;
    fwd[d] = FFTW_REDFT10;
    bwd[d] = FFTW_REDFT01;
    count *= n;
  }
  double* buffer = static_cast<double*>(fftw_malloc(sizeof(double) * count));
  fftw_plan f = fftw_plan_r2r(dim, size, buffer, buffer, fwd, FFTW_MEASURE);
  fftw_plan b = fftw_plan_r2r(dim, size, buffer, buffer, bwd, FFTW_MEASURE);
  std::fill(buffer, buffer + count, 1.0);
  std::vector<double> times;
  const auto begin = Clock::now();
  while (times.size() < 5 || (times.size() < 200 && seconds(begin, Clock::now()) < 1.0)) {
    const auto t0 = Clock::now();
    fftw_execute(f);
    fftw_execute(b);
    times.push_back(seconds(t0, Clock::now()));
  }
  fftw_destroy_plan(f);
  fftw_destroy_plan(b);
  fftw_free(buffer);
  return median(times);
}

template <int dim, class Backend>
void measure(int n, const std::string& csv_path) {
  std::array<int, dim> cells;
  cells.fill(n);
  grid::Grid<dim> g(cells, Vec<dim>::Zero(), Vec<dim>::Ones());
  grid::BoundaryConditions<dim> bc;
  Vec<dim> lid = Vec<dim>::Zero();
  lid[0] = 1;
  bc.set(1, 1, grid::BoundaryCondition<dim>::moving_wall(lid));
  const auto setup_start = Clock::now();
  flow::FractionalStep<dim, Backend> s(g, bc, 1e-3);
  s.set_initial([](const Vec<dim>&) { return Vec<dim>::Zero(); });
  const double dt = 0.5 / n;
  s.step(dt);  // first step: BDF1 coefficients, factor of the BDF2 ones on the second
  s.step(dt);
  const double setup = seconds(setup_start, Clock::now());

  std::vector<double> step_times, poisson_times, helmholtz_times;
  const auto begin = Clock::now();
  while (step_times.size() < 5 || (step_times.size() < 50 && seconds(begin, Clock::now()) < 5.0)) {
    const auto before = s.solve_times();
    const auto t0 = Clock::now();
    s.step(dt);
    step_times.push_back(seconds(t0, Clock::now()));
    poisson_times.push_back(s.solve_times().poisson - before.poisson);
    helmholtz_times.push_back(s.solve_times().helmholtz - before.helmholtz);
  }
  const double step = median(step_times), poisson = median(poisson_times), helmholtz = median(helmholtz_times);
  const double fftw_pair = fftw_pair_seconds<dim>(n);
  const double count = double(g.cell_count());
  const double rss = peak_rss_mb();
  const char* columns =
      "dim,n,cells,backend,steps_timed,median_step_s,ns_per_cell,pressure_solve_s,pressure_share,"
      "helmholtz_share,fftw_pair_s,pressure_over_fftw_pair,setup_s,peak_rss_mb";
  const bool fresh = !std::filesystem::exists(csv_path);
  std::FILE* f = std::fopen(csv_path.c_str(), "a");
  if (!f) fail("flow_step: cannot open {}", csv_path);
  if (fresh) fmt::print(f, "{}\n", columns);
  fmt::print(f, "{},{},{},{},{},{:.6e},{:.2f},{:.6e},{:.3f},{:.3f},{:.6e},{:.2f},{:.3f},{:.1f}\n", dim, n, count, Backend::name,
             step_times.size(), step, 1e9 * step / count, poisson, poisson / step, helmholtz / step, fftw_pair,
             poisson / fftw_pair, setup, rss);
  std::fclose(f);
  fmt::print(stderr,
             "{}D {:5d}^{} {:14s} step {:9.3f} ms  {:7.1f} ns/cell  pressure {:5.1f}% ({:.2f}x FFTW pair)  "
             "helmholtz {:5.1f}%  setup {:.2f} s  peak {:.0f} MB\n",
             dim, n, dim, Backend::name, 1e3 * step, 1e9 * step / count, 100 * poisson / step, poisson / fftw_pair,
             100 * helmholtz / step, setup, rss);
}

template <int dim>
void dispatch(int n, const std::string& backend, const std::string& csv) {
  if (backend == "fft") measure<dim, linalg::Fft>(n, csv);
  else if (backend == "cholmod") measure<dim, linalg::Cholmod>(n, csv);
  else if (backend == "eigen-cg") measure<dim, linalg::EigenIterative>(n, csv);
#ifdef DFSI_HAVE_PETSC
  else if (backend == "petsc") measure<dim, linalg::Petsc>(n, csv);
#endif
  else fail("flow_step: unknown backend '{}' (fft, cholmod, eigen-cg, petsc when built with it)", backend);
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 4) fail("usage: flow_step <dim> <cells per axis> <fft|cholmod|eigen-cg> [csv file]");
  const int dim = std::atoi(argv[1]), n = std::atoi(argv[2]);
  const std::string csv = argc > 4 ? argv[4] : (io::results_dir() / "flow_step.csv").string();
  if (dim == 2) dispatch<2>(n, argv[3], csv);
  else if (dim == 3) dispatch<3>(n, argv[3], csv);
  else fail("flow_step: dim must be 2 or 3, got {}", dim);
  return 0;
} catch (const std::exception& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
