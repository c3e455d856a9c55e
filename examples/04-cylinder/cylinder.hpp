#pragma once
// A fixed circular cylinder (D = 1) in a uniform stream U = 1, Re = U D / ν, resolved with the
// Smoothed Profile Method (two projections): inflow and the lateral boundaries carry the free
// stream, the outflow is convective (the set-up of thesis section 3.2.1 in 2D).
#include <vector>

#include "dfsi/dfsi.hpp"
#include "dfsi/spm/one_projection.hpp"
#include "dfsi/spm/two_projection.hpp"

namespace cylinder {

using namespace dfsi;

struct Case {
  double reynolds = 20;
  int cells_per_diameter = 16;
  double cfl = 0.5;
  double xi_over_dx = 0;  // 0: the correlation (3-29) (× 1.3 for one projection)
  bool one_projection = false;
  double upstream = 8, downstream = 24, half_height = 8;
  double end_time = 40;
};

struct Result {
  double cd = 0, cl = 0, xi_over_dx = 0, wall_seconds = 0;
  long steps = 0;
};

template <class Form>
Result run_with(const Case& c) {
  const double h = 1.0 / c.cells_per_diameter;
  const int nx = int((c.upstream + c.downstream) * c.cells_per_diameter + 0.5);
  const int ny = int(2 * c.half_height * c.cells_per_diameter + 0.5);
  grid::Grid<2> g({nx, ny}, Vec<2>(-c.upstream, -c.half_height), Vec<2>(c.downstream, c.half_height));
  grid::BoundaryConditions<2> bc;
  const auto stream = grid::BoundaryCondition<2>::dirichlet([](const Vec<2>&, double) { return Vec<2>(1, 0); });
  bc.set(0, 0, stream).set(0, 1, grid::BoundaryCondition<2>::convective_outflow()).set_axis(1, stream);
  flow::FractionalStep<2> flow(g, bc, 1.0 / c.reynolds);
  flow.set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });

  std::vector<particles::Particle<2>> body;
  body.emplace_back(0, geometry::Sphere<2>{0.5}, 1.0, rigid::State<2>{}, particles::Motion::Fixed);
  spm::Parameters<2> parameters;
  const double factor = c.one_projection ? spm::one_projection_thickness_factor : 1.0;
  parameters.interface_thickness = c.xi_over_dx > 0 ? c.xi_over_dx * h : factor * spm::interface_thickness(h, c.reynolds, c.cfl);
  Form coupling(g, parameters);

  const double dt = c.cfl * h;  // U = 1
  const long steps = long(c.end_time / dt + 0.5);
  Progress progress(c.end_time, 5.0);
  for (long n = 0; n < steps; ++n) {
    coupling.step(flow, body, dt);
    progress.update(flow.steps(), flow.time(), dt, flow.cfl(dt), flow.last_iterations());
  }
  Result r;
  r.cd = 2 * coupling.loads()[0].force[0];  // ρ = U = D = 1
  r.cl = 2 * coupling.loads()[0].force[1];
  r.xi_over_dx = parameters.interface_thickness / h;
  r.wall_seconds = progress.elapsed();
  r.steps = steps;
  return r;
}

inline Result run(const Case& c) {
  return c.one_projection ? run_with<spm::OneProjection<2>>(c) : run_with<spm::TwoProjection<2>>(c);
}

// C_D of Dennis & Chang (1970) at Re 20 or 40, from the table beside this file.
inline double reference_cd(double reynolds) {
  for (const auto& row : io::read_table(std::filesystem::path(DFSI_SOURCE_DIR) / "examples/04-cylinder/cylinder_drag_references.csv"))
    if (row[0] == reynolds) return row[1];
  fail("cylinder: no reference drag for Re = {}", reynolds);
}

}  // namespace cylinder
