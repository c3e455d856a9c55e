// What FFTW's planning flag costs the FFT backend: the solve of one Poisson problem (walls on
// every side: DCT-II/III, the SPM pressure solve of a closed box) planned with FFTW_ESTIMATE,
// which is deterministic, and with FFTW_MEASURE, which times candidate plans and may choose
// differently in two processes. Both plans of each size are timed alternately, medians of
// three rounds of repetitions; prints the ratio MEASURE / ESTIMATE and the planning times.
//   usage: fft_planning
#include <fftw3.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dfsi/grid/grid.hpp"
#include "dfsi/linalg/fft.hpp"
#include "timing.hpp"

namespace {

using namespace dfsi;
using bench::Clock;
using bench::median;
using bench::seconds;

template <int dim>
linalg::GridOperator<dim> closed_box(const std::array<int, dim>& cells) {
  grid::Grid<dim> g(cells, Vec<dim>::Zero(), Vec<dim>::Ones());
  std::array<linalg::Side, 2 * dim> sides;
  sides.fill(linalg::Side::Neumann);
  return linalg::GridOperator<dim>(g, sides, 0, 1);
}

template <int dim>
void compare(const std::array<int, dim>& cells) {
  const auto op = closed_box<dim>(cells);
  linalg::FftSolver<dim> estimate, measure;
  auto t0 = Clock::now();
  estimate.setup(op, FFTW_ESTIMATE);
  const double plan_estimate = seconds(t0, Clock::now());
  t0 = Clock::now();
  measure.setup(op, FFTW_MEASURE);
  const double plan_measure = seconds(t0, Clock::now());
  std::vector<double> rhs(op.size()), x(op.size());
  for (std::size_t i = 0; i < rhs.size(); ++i) rhs[i] = std::sin(0.001 * double(i));
  const auto time = [&](linalg::FftSolver<dim>& solver) {
    std::vector<double> t;
    const auto begin = Clock::now();
    while (t.size() < 5 || (t.size() < 100 && seconds(begin, Clock::now()) < 0.5)) {
      const auto a = Clock::now();
      solver.solve(rhs.data(), x.data());
      t.push_back(seconds(a, Clock::now()));
    }
    return median(t);
  };
  std::vector<double> e, m;
  for (int round = 0; round < 3; ++round) {
    e.push_back(time(estimate));
    m.push_back(time(measure));
  }
  std::string size;
  for (int d = 0; d < dim; ++d) size += (d ? "x" : "") + std::to_string(cells[d]);
  std::printf("%-12s solve: ESTIMATE %8.3f ms, MEASURE %8.3f ms, ratio %.2f; planning %.3f s and %.3f s\n", size.c_str(),
              1e3 * median(e), 1e3 * median(m), median(m) / median(e), plan_estimate, plan_measure);
}

}  // namespace

int main() {
  compare<2>({128, 384});  // the settling disk
  compare<2>({344, 64});   // Schäfer-Turek
  compare<2>({512, 512});
  compare<3>({64, 64, 64});
  compare<3>({90, 90, 240});  // the settling sphere
  compare<3>({128, 128, 128});
  return 0;
}
