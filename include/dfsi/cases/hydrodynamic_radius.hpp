#pragma once
// The hydrodynamic radius of a body (benchmarks/hydrodynamic_radius.cpp): a fixed disk (2D) or
// sphere (3D) of diameter d = 1 in a periodic box of side L, creeping flow driven by a uniform
// body force f and run to steady state; the drag f L^dim (the whole box's momentum input: the
// mean pressure gradient's force on the array's cell, which the array's drag is stated for)
// against the mean velocity U through the box gives, by the array's Stokes drag
// (diagnostics/periodic_array.hpp), the radius a_h of the exact body that would feel it, and
// the drag's error against that of the exact body.
#include <cmath>
#include <limits>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/diagnostics/periodic_array.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::hydrodynamic_radius {

using namespace dfsi;

struct Result {
  double mean_velocity = 0, radius_error = 0, drag_error = 0, wall_seconds = 0;
  long steps = 0;
};

// SPM's ξ is the method's: calibrated, fixed in cells, or (3-29).
// reynolds: U d / ν the force is set for by the array's drag; 0: f = 1e-3 (Re ≈ 4e-4).
// penalty: SPM 1P's η (spm::Parameters::penalty).
template <int dim>
Result run(int cells, const methods::Method& method, double sigma, double side, double reynolds = 0,
           double penalty = spm::Parameters<dim>{}.penalty) {
  const int n = int(side * cells + 0.5);
  const double L = double(n) / cells, h = 1.0 / cells, nu = 1;
  const double force = reynolds > 0 ? diagnostics::array_drag<dim>(0.5, nu, reynolds * nu, L) / std::pow(L, dim) : 1e-3;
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
  const double dt = sigma * h * h / nu;
  methods::Settings<dim> settings;
  settings.reynolds = reynolds;           // 0: Stokes flow, the calibrated thickness as it was fitted
  settings.cfl = reynolds * nu * dt / h;  // of (3-29): U Δt / Δx at U = Re ν / d
  settings.spm.penalty = penalty;
  return methods::with_interface(method, g, settings, [&](auto& coupling) {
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
    r.drag_error = drag / diagnostics::array_drag<dim>(0.5, nu, r.mean_velocity, L) - 1;
    try {
      r.radius_error = diagnostics::hydrodynamic_radius<dim>(drag, nu, r.mean_velocity, L) / 0.5 - 1;
    } catch (const dfsi::Error&) {  // a body so thick that the dilute array's drag does not reach it
      r.radius_error = std::numeric_limits<double>::quiet_NaN();
    }
    return r;
  });
}

}  // namespace dfsi::cases::hydrodynamic_radius
