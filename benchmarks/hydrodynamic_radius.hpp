#pragma once
// The hydrodynamic radius of an SPM body (benchmarks/hydrodynamic_radius.cpp): a fixed disk (2D)
// or sphere (3D) of diameter d = 1 in a periodic box of side L, Stokes flow (Re ≈ 1e-3) driven by
// a uniform body force f and run to steady state; the drag f L^dim (the whole box's momentum
// input) against the mean velocity U through the box gives, by the array's Stokes drag
// (diagnostics/periodic_array.hpp), the radius a_h of the exact body that would feel it.
#include <cmath>
#include <limits>
#include <vector>

#include "dfsi/diagnostics/periodic_array.hpp"
#include "interface_method.hpp"

namespace hydrodynamic_radius {

using namespace dfsi;

struct Result {
  double mean_velocity = 0, radius_error = 0, wall_seconds = 0;
  long steps = 0;
};

// xi_over_dx ≤ 0: the form's calibrated thickness.
template <int dim>
Result run(int cells, examples::Interface form, double xi_over_dx, double sigma, double side) {
  const int n = int(side * cells + 0.5);
  const double L = double(n) / cells, h = 1.0 / cells, nu = 1, force = 1e-3;
  std::array<int, dim> counts;
  counts.fill(n);
  grid::Grid<dim> g(counts, Vec<dim>::Zero(), Vec<dim>::Constant(L));
  grid::BoundaryConditions<dim> bc;
  for (int d = 0; d < dim; ++d) bc.set_axis(d, grid::BoundaryCondition<dim>::periodic());
  flow::FractionalStep<dim> flow(g, bc, nu);
  flow.set_initial([](const Vec<dim>&) { return Vec<dim>::Zero(); });
  Vec<dim> f = Vec<dim>::Zero();
  f[0] = force;
  flow.set_body_force(f);
  rigid::State<dim> at;
  at.position = Vec<dim>::Constant(L / 2);
  std::vector<particles::Particle<dim>> body;
  body.emplace_back(0, geometry::Sphere<dim>{0.5}, 1.0, at, particles::Motion::Fixed);
  examples::InterfaceSettings<dim> settings;
  settings.xi_over_dx = xi_over_dx;
  settings.calibrated = !(xi_over_dx > 0);
  settings.reynolds = 0;  // Stokes flow: the calibrated thickness as it was fitted
  const double dt = sigma * h * h / nu;
  return examples::with_interface(form, g, settings, [&](auto& coupling) {
    coupling::Options options;
    options.method = coupling::Method::Explicit;
    // U: the volume flux through the face x = 0 (exact for the projected face velocities) per area
    Box<dim> plane = g.box();  // the faces at x = 0: the first layer of x-faces
    plane.hi[0] = plane.lo[0] + 1;
    auto mean_velocity = [&] {
      const auto& u = flow.face_velocity()[0];
      double sum = 0;
      for_each_cell(plane, [&](int i, int j, int k) { sum += u(i, j, k); });
      return sum / double(plane.count());
    };
    Result r;
    double previous = 0;
    {
      ScopedTimer timer(r.wall_seconds);
      // steady: U changes by less than 1e-9 of itself per unit of viscous time Δx²/ν
      while (true) {
        coupling.step(flow, body, dt, options);
        const double U = mean_velocity();
        const bool steady = flow.steps() > 10 && std::abs(U - previous) < 1e-9 * sigma * std::abs(U);
        previous = U;
        if (steady) break;
        if (flow.steps() > 1000000) fail("hydrodynamic_radius: not steady after {} steps", flow.steps());
      }
    }
    r.mean_velocity = previous;
    r.steps = flow.steps();
    const double drag = force * std::pow(L, dim);  // all the box's momentum input goes to the body
    try {
      r.radius_error = diagnostics::hydrodynamic_radius<dim>(drag, nu, r.mean_velocity, L) / 0.5 - 1;
    } catch (const dfsi::Error&) {  // a body so thick that the dilute array's drag does not reach it
      r.radius_error = std::numeric_limits<double>::quiet_NaN();
    }
    return r;
  });
}

}  // namespace hydrodynamic_radius
