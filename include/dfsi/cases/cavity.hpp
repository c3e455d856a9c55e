#pragma once
// The lid-driven cavity of Ghia, Ghia & Shin (1982): unit square, lid y = 1 moving at u = 1,
// Re = 1/ν, run to a steady state; centreline profiles compared with their Tables I and II.
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"

namespace dfsi::cases::cavity {

using namespace dfsi;
using Solver = flow::FractionalStep<2>;

struct Profiles {
  std::vector<double> y, u;  // u(0.5, y)
  std::vector<double> x, v;  // v(x, 0.5)
};

struct Comparison {
  Profiles reference, computed;  // computed at the reference points
  double max_u_deviation = 0, max_v_deviation = 0;
};

inline std::filesystem::path reference_dir() { return data_file("01-lid-driven-cavity"); }

inline Solver make_solver(int n, double reynolds) {
  grid::Grid<2> g({n, n}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;                                       // no-slip everywhere …
  bc.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(1, 0)));  // … but the lid
  Solver s(g, bc, 1.0 / reynolds);
  s.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
  return s;
}

// Velocity component `comp` at point x by bilinear interpolation of the cell values, with the
// wall values (0, or the lid's 1 for u at y = 1) where the point lies within half a cell of a wall.
inline double sample(const Solver& s, int comp, const Vec<2>& x) {
  const auto& g = s.grid();
  auto value = [&](int i, int j) {
    if (i < 0 || i >= g.cells(0) || j < 0) return 0.0;
    if (j >= g.cells(1)) return comp == 0 ? 1.0 : 0.0;
    return s.velocity(comp)(i, j);
  };
  auto coordinate = [&](int axis, int i) {  // cell centre, or the wall beyond the last one
    if (i < 0) return g.lower(axis);
    if (i >= g.cells(axis)) return g.upper(axis);
    return g.lower(axis) + (i + 0.5) * g.spacing(axis);
  };
  int idx[2];
  double w[2];
  for (int d = 0; d < 2; ++d) {
    idx[d] = int(std::floor((x[d] - g.lower(d)) / g.spacing(d) - 0.5));
    idx[d] = std::max(-1, std::min(idx[d], g.cells(d) - 1));
    const double a = coordinate(d, idx[d]), b = coordinate(d, idx[d] + 1);
    w[d] = (x[d] - a) / (b - a);
  }
  const int i = idx[0], j = idx[1];
  return (1 - w[0]) * (1 - w[1]) * value(i, j) + w[0] * (1 - w[1]) * value(i + 1, j) + (1 - w[0]) * w[1] * value(i, j + 1) +
         w[0] * w[1] * value(i + 1, j + 1);
}

inline Comparison compare(const Solver& s, double reynolds) {
  const int column = reynolds == 100 ? 1 : 2;
  if (reynolds != 100 && reynolds != 1000) fail("cavity: Ghia et al. data used here are for Re 100 and 1000, not {}", reynolds);
  Comparison c;
  for (const auto& row : io::read_table(reference_dir() / "ghia1982_cavity_u_vertical_centreline_Re100_Re1000.csv")) {
    c.reference.y.push_back(row[0]);
    c.reference.u.push_back(row[column]);
    c.computed.y.push_back(row[0]);
    c.computed.u.push_back(sample(s, 0, Vec<2>(0.5, row[0])));
    c.max_u_deviation = std::max(c.max_u_deviation, std::abs(c.computed.u.back() - row[column]));
  }
  for (const auto& row : io::read_table(reference_dir() / "ghia1982_cavity_v_horizontal_centreline_Re100_Re1000.csv")) {
    c.reference.x.push_back(row[0]);
    c.reference.v.push_back(row[column]);
    c.computed.x.push_back(row[0]);
    c.computed.v.push_back(sample(s, 1, Vec<2>(row[0], 0.5)));
    c.max_v_deviation = std::max(c.max_v_deviation, std::abs(c.computed.v.back() - row[column]));
  }
  return c;
}

// Runs until the velocity changes by less than `tolerance` per unit time (or until t_max).
inline flow::RunSummary run_to_steady(Solver& s, double cfl, double t_max, double tolerance,
                                      const std::function<void(const Solver&, int)>& output = {}, double output_interval = 0,
                                      bool quiet = true) {
  flow::RunOptions o;
  o.end_time = t_max;
  o.cfl = cfl;
  o.dt_max = 0.02;
  o.dt_initial = cfl * s.grid().spacing(0);  // the lid moves at 1 while the fluid is at rest
  o.output_interval = output_interval;
  o.progress_seconds = 3;
  o.quiet = quiet;
  o.steady_tolerance = tolerance;
  o.steady_interval = 2.0;
  const auto summary = flow::run<Solver>(s, o, output);
  if (!summary.steady)
    fail("cavity: no steady state by t = {} (max |du/dt| = {:.2e} > {:.1e})", t_max, summary.last_change_rate, tolerance);
  return summary;
}

}  // namespace dfsi::cases::cavity
