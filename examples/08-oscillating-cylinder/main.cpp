// In-line oscillating cylinder in fluid at rest (thesis section 3.2.3.3; Dütsch et al. 1998):
// D = 1 at the centre of a 20 × 20 box, x(t) = x0 − U/(2πf) (1 − cos 2πft), u(t) = −U sin 2πft
// ((3-30)/(3-31)), U = 1, f = 0.2: Re = 100, KC = 5. The in-line force of the last cycle is
// compared with Dütsch et al.'s Fig. 10, and the spurious oscillation of the force is measured
// as the RMS of C_D minus its running mean over T/20.
//   usage: oscillating_cylinder [cells per diameter = 16] [CFL = 0.1] [cycles = 4] [2p|1p] [xi/dx, 0 = (3-29)]
#include <cstdlib>
#include <string>

#include "dfsi/dfsi.hpp"
#include "dfsi/spm/one_projection.hpp"
#include "dfsi/spm/two_projection.hpp"

namespace {

using namespace dfsi;
constexpr double U = 1, f = 0.2, period = 1 / f;

template <class Form>
std::vector<std::array<double, 2>> run(int ppd, double cfl, int cycles, double xi_over_dx, double& seconds) {
  const double h = 1.0 / ppd;
  grid::Grid<2> g({20 * ppd, 20 * ppd}, Vec<2>(0, 0), Vec<2>(20, 20));
  flow::FractionalStep<2> flow(g, grid::BoundaryConditions<2>{}, U * 1.0 / 100);
  flow.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
  std::vector<particles::Particle<2>> body;
  rigid::State<2> centre;
  centre.position = Vec<2>(10, 10);
  body.emplace_back(0, geometry::Sphere<2>{0.5}, 1.0, particles::inline_oscillation(centre, 0, U, f));
  spm::Parameters<2> parameters;
  parameters.interface_thickness = xi_over_dx > 0 ? xi_over_dx * h : Form::thickness_factor * spm::interface_thickness(h, 100.0, cfl);
  Form coupling(g, parameters);
  const double dt = cfl * h / U;
  const long steps = long((cycles + 0.25) * period / dt + 0.5);  // ends with a full cycle in Dütsch's phase
  std::vector<std::array<double, 2>> cd;  // (t, C_D)
  Progress progress((cycles + 0.25) * period, 10.0);
  for (long n = 0; n < steps; ++n) {
    coupling.step(flow, body, dt);
    cd.push_back({flow.time(), 2 * coupling.loads()[0].force[0]});
    progress.update(flow.steps(), flow.time(), dt, flow.cfl(dt), flow.last_iterations());
  }
  seconds = progress.elapsed();
  return cd;
}

}  // namespace

int main(int argc, char** argv) try {
  const int ppd = argc > 1 ? std::atoi(argv[1]) : 16;
  const double cfl = argc > 2 ? std::atof(argv[2]) : 0.1;
  const int cycles = argc > 3 ? std::atoi(argv[3]) : 4;
  const bool one = argc > 4 && std::string(argv[4]) == "1p";
  const double xi_over_dx = argc > 5 ? std::atof(argv[5]) : 0;
  double seconds = 0;
  const auto cd = one ? run<spm::OneProjection<2>>(ppd, cfl, cycles, xi_over_dx, seconds)
                      : run<spm::TwoProjection<2>>(ppd, cfl, cycles, xi_over_dx, seconds);
  // Dütsch's phase: t/T = 0 when the cylinder passes x0 moving at −U, i.e. f t − 1/4 here.
  const auto out = io::results_dir() / "oscillating_cylinder";
  io::CsvWriter csv(out / fmt::format("oscillating_cylinder_{}p_dx{}_cfl{:g}_xi{:g}.csv", one ? 1 : 2, ppd, cfl, xi_over_dx),
                    {"t", "phase", "cd"});
  const double t_last = (cycles - 0.75) * period;  // start of the last full cycle in Dütsch's phase
  std::vector<double> phase, value;
  for (const auto& [t, c] : cd) {
    const double ph = (t - t_last) / period;
    csv.row({t, ph, c});
    if (ph >= 0 && ph < 1) {
      phase.push_back(ph);
      value.push_back(c);
    }
  }
  // spurious oscillation: RMS of C_D about its running mean over T/20
  const std::size_t w = std::max<std::size_t>(1, phase.size() / 40);
  double rms = 0;
  int count = 0;
  for (std::size_t i = w; i + w < value.size(); ++i) {
    double mean = 0;
    for (std::size_t j = i - w; j <= i + w; ++j) mean += value[j];
    mean /= double(2 * w + 1);
    rms += (value[i] - mean) * (value[i] - mean);
    ++count;
  }
  rms = std::sqrt(rms / std::max(1, count));
  // against Dütsch et al. (C_D = 2 × their column)
  double worst = 0;
  int points = 0;
  for (const auto& row : io::read_table(std::filesystem::path(DFSI_SOURCE_DIR) /
                                        "examples/08-oscillating-cylinder/dutsch1998_fig10_Re100_KC5_inline_force.csv")) {
    const double ph = row[0], ref = 2 * row[1];
    if (ph < 0 || ph >= 1 || phase.size() < 2) continue;
    std::size_t i = 1;
    while (i < phase.size() && phase[i] < ph) ++i;
    if (i >= phase.size()) continue;
    const double a = (ph - phase[i - 1]) / (phase[i] - phase[i - 1]);
    worst = std::max(worst, std::abs((1 - a) * value[i - 1] + a * value[i] - ref));
    ++points;
  }
  fmt::print("oscillating cylinder SPM {}P, D/dx = {}, CFL {:g}, xi/dx {}: last cycle max |C_D - C_D,Dutsch| = {:.3f} over {} "
             "points (C_D range ±3.3), spurious oscillation RMS {:.4f}; {:.0f} s\n",
             one ? 1 : 2, ppd, cfl, xi_over_dx > 0 ? fmt::format("{:g}", xi_over_dx) : std::string("(3-29)"), worst, points, rms,
             seconds);
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
