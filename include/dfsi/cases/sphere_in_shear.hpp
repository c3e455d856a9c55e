#pragma once
// A sphere on the floor of a Couette flow (thesis 6.5.1.4, after Biegert et al. 2017): a sphere
// of diameter D = 0.125 and ρs/ρf = 2.5 rests on the floor of a 1 × 1 × 1 box whose top wall
// moves at u_w = 1; the linear profile u = (y, 0, 0) (H = 1) fills the box at the start and is
// imposed on every face but the outlet (x = 1, convective) and the floor (no-slip). Re_w = u_w H
// / ν = 10 or 50 (ν = 0.1, 0.02), g = 9.81 down; the sphere is held until T = 0.01 and then free,
// touching the floor by the thesis's simplified spring with silicate's μ_s = 0.8, μ_k = 0.15, or
// by the soft sphere (dry e = 0.5) with Coulomb friction μ_k. SPM 1P with the calibrated
// thickness at the sphere's shear Reynolds number γ D²/ν.
//
// The friction decides the motion: a sphere that rolls without slipping on the floor has its
// contact point at rest, u + a ω_z = 0 (a = D/2), so the rolling speed −a ω_z equals the
// translational speed u; a sliding one has u > −a ω_z.
#include <array>
#include <cmath>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/collision/simplified_spring.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::sphere_in_shear {

struct Case {
  double reynolds = 10;  // Re_w = u_w H / ν
  double diameter = 0.125, density_ratio = 2.5, gravity = 9.81;
  double start_x = 0.3;  // the centre's distance from the inlet; it starts on the floor, mid-span
  double hold_until = 0.01;
  double static_friction = 0.8, kinetic_friction = 0.15;
  int cells_per_diameter = 8;  // the thesis's Δx = 0.05 is 2.5
  double cfl = 0.5, end_time = 1;
  enum class Law { SimplifiedSpring, SoftSphere } law = Law::SimplifiedSpring;
  double course = 0.05;  // SSCM's σ, of D
  methods::Method method{methods::Interface::Spm1P, true};
  // the body is 2.5 times the fluid's density: explicit coupling gives Aitken's u and −a ω_z to
  // four digits in under a third of the time
  coupling::Method coupling = coupling::Method::Explicit;
  // the runner's series and checkpoints (cases/common.hpp, run_at_cfl); none when empty
  std::filesystem::path output;
};

struct Sample {
  double t = 0, x = 0, gap = 0, u = 0, rolling = 0;  // the centre's x, the gap under it, u and −a ω_z
};

struct Result {
  std::vector<Sample> samples;
  double wall_seconds = 0, mean_subiterations = 0;
  double final_u = 0, final_rolling = 0;  // their means over the last fifth of the run
};

namespace detail {
template <template <int, class> class Law>
Result run(const Case& c, const Law<3, double>& law) {
  const int n = int(std::lround(c.cells_per_diameter / c.diameter));
  grid::Grid<3> g({n, n, n}, Vec<3>::Zero(), Vec<3>::Ones());
  const auto couette = [](const Vec<3>& x, double) { return Vec<3>(x[1], 0, 0); };
  grid::BoundaryConditions<3> bc;  // the floor: no-slip
  bc.set(0, 0, grid::BoundaryCondition<3>::dirichlet(couette))
      .set(0, 1, grid::BoundaryCondition<3>::convective_outflow())
      .set(1, 1, grid::BoundaryCondition<3>::moving_wall(Vec<3>::UnitX()))
      .set(2, 0, grid::BoundaryCondition<3>::dirichlet(couette))
      .set(2, 1, grid::BoundaryCondition<3>::dirichlet(couette));
  const double viscosity = 1 / c.reynolds, a = c.diameter / 2;
  methods::Settings<3> settings;
  settings.length = c.diameter;
  settings.reynolds = c.diameter * c.diameter / viscosity;  // the shear γ = 1 across the sphere
  settings.cfl = c.cfl;
  settings.spm.gravity = settings.sim.gravity = Vec<3>(0, -c.gravity, 0);
  return methods::with_solver<Law>(c.method, g, bc, viscosity, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    solver.flow().set_initial([&couette](const Vec<3>& x) { return couette(x, 0); });
    rigid::State<3> s;
    s.position = Vec<3>(c.start_x, a, 0.5);
    particles::Particle<3> sphere(0, geometry::Sphere<3>{a}, c.density_ratio, s);
    sphere.hold_until(c.hold_until);
    solver.add(sphere);
    solver.collision() = law;
    solver.options().method = c.coupling;
    solver.options().velocity_scale = 1;
    solver.options().length_scale = c.diameter;
    Result result;
    RunSettings<Solver> run = run_at_cfl<Solver>(c.end_time, c.cfl, c.output);
    run.observe = [&](const Solver& now) {
      const auto& b = now.particles()[0].state();
      result.samples.push_back({now.time(), b.position[0], b.position[1] - a, b.velocity[0], -a * double(b.angular_velocity[2])});
    };
    const RunSummary summary = dfsi::run(solver, run);
    result.wall_seconds = summary.wall_seconds;
    result.mean_subiterations = summary.mean_subiterations;
    const double from = 0.8 * result.samples.back().t;
    double time = 0;
    for (std::size_t k = 1; k < result.samples.size(); ++k) {
      const Sample &p = result.samples[k - 1], &q = result.samples[k];
      if (p.t < from) continue;
      result.final_u += (q.t - p.t) * (p.u + q.u) / 2;
      result.final_rolling += (q.t - p.t) * (p.rolling + q.rolling) / 2;
      time += q.t - p.t;
    }
    result.final_u /= time, result.final_rolling /= time;
    return result;
  });
}
}  // namespace detail

inline Result run(const Case& c) {
  if (c.law == Case::Law::SoftSphere) {
    collision::SoftSphereParameters p;
    p.restitution = p.tangential_restitution = 0.5;
    p.friction = c.kinetic_friction;
    return detail::run(c, collision::SoftSphere<3>(p));
  }
  collision::SimplifiedSpringParameters p;
  p.course = c.course;
  p.viscosity = 1 / c.reynolds;  // ρf = 1: e from the Stokes number (6-19)
  p.static_friction = c.static_friction, p.kinetic_friction = c.kinetic_friction;
  return detail::run(c, collision::SimplifiedSpring<3>(p));
}

}  // namespace dfsi::cases::sphere_in_shear
