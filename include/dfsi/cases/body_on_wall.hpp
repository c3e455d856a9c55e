#pragma once
// A body meeting the floor of a 2D box and moving on it (thesis 6.5.1.3 and 6.5.1.5), in the
// thesis's units, the velocity scale U = 1 and a length L: ν = U L / Re, g = U² / (Fr L).
// The body is held (neither accelerating nor turning: it moves on at its starting velocity)
// until a given time, then free; it touches the floor by the soft sphere (dry e = 0.5, Coulomb
// friction μ_k) or the thesis's simplified spring (SSCM, thesis 6.3, wet: e from the contact's
// Stokes number (6-19); μ_s and μ_k), frictionless or with friction. SPM 1P with the
// calibrated thickness.
//   copper_block: a 0.5 × 2 copper block (ρs/ρf = 8.96) stands upright on the floor of a 15 × 6
//     channel, its centre at (3, 1), when a uniform stream U enters through the inlet and the top
//     wall moves with it (the floor no-slip, the outlet convective); Re 100, Fr 0.102, L = 1 the
//     sides' geometric mean; held until T = 0.1 for the flow to develop; copper on steel's
//     μ_s = 0.53, μ_k = 0.36 with friction.
//   falling_ellipse: an ellipse of diameters 2 × 0.5 (ρs/ρf = 10) at 45° falls at U from (5, 7)
//     in a closed 10 × 10 box of no-slip walls onto its frictionless floor; Fr 0.51 and Re 20 or
//     2000 on the major diameter L = 2; held until it reaches the floor, as the thesis holds its
//     rotation and its fall speed until the collision.
#include <array>
#include <cmath>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/collision/simplified_spring.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::body_on_wall {

struct Case {
  geometry::Shape<2> shape = geometry::Block<2>{Vec<2>(0.25, 1)};
  double density_ratio = 8.96;
  Vec<2> centre = Vec<2>(3, 1), velocity = Vec<2>::Zero();  // at the start
  double angle = 0;                                         // from the body's axes to the box's
  Vec<2> box = Vec<2>(15, 6);
  bool stream = true;  // U enters through the inlet, the top wall moves with it; else a closed box
  double reynolds = 100, froude = 0.102, length = 1;
  double hold_until = 0.1;
  double static_friction = 0, kinetic_friction = 0;
  double spacing = 0.05, cfl = 0.5, end_time = 10;
  // (4-27)'s ε: where a flat face lands on the floor the fluid squeezed out below it converges
  // by 1e-6 U a pass, while ε = 0.01 asks 1e-7 U on steps this short
  double epsilon = 0.1;
  enum class Law { SoftSphere, SimplifiedSpring } law = Law::SoftSphere;
  collision::SoftSphereParameters soft = [] {
    collision::SoftSphereParameters p;
    p.restitution = p.tangential_restitution = 0.5;
    return p;
  }();
  collision::SimplifiedSpringParameters spring = [] {
    collision::SimplifiedSpringParameters p;
    p.course = 0.05;
    return p;
  }();
  // SPM 1P: with a body on the floor 2P's fluid passes converge as slowly as alternating
  // projections do between near-parallel constraints (the block's load drifts by 3e-4 of itself a
  // pass), and its sub-iterations do not reach (4-27)
  methods::Method method{methods::Interface::Spm1P, true};
  // the runner's series and checkpoints (cases/common.hpp, run_at_cfl); none when empty
  std::filesystem::path output;
};

inline Case copper_block(bool friction) {
  Case c;
  c.epsilon = 0.2;  // with 0.1 SSCM's frictionless block found no convergence in 100 passes as its face landed
  if (friction) c.static_friction = 0.53, c.kinetic_friction = 0.36;
  return c;
}

inline Case falling_ellipse(double reynolds) {
  Case c;
  const Vec<2> semi_axes(1, 0.25);
  c.shape = geometry::Ellipsoid<2>{semi_axes};
  c.density_ratio = 10;
  c.centre = Vec<2>(5, 7);
  c.velocity = Vec<2>(0, -1);
  c.angle = M_PI / 4;
  c.box = Vec<2>(10, 10);
  c.stream = false;
  c.reynolds = reynolds, c.froude = 0.51, c.length = 2;
  // its lowest point at 45°, √(a² sin² + b² cos²) below the centre, reaches the floor
  const double reach = std::hypot(semi_axes[0] * std::sin(c.angle), semi_axes[1] * std::cos(c.angle));
  c.hold_until = (c.centre[1] - reach) / -c.velocity[1];
  c.spacing = 0.0375, c.cfl = 0.2, c.end_time = 14;
  return c;
}

struct Sample {
  double t = 0, x = 0, y = 0, angle = 0, u = 0, v = 0, spin = 0;  // the centre, the angle, their rates
};

struct Result {
  std::vector<Sample> samples;
  double wall_seconds = 0;
  double final_speed = 0;                 // the mean of u over the last unit of time
  double stop_time = NAN;                 // from when it slides slower than 1% of U, a unit of time at least (NaN: never)
  double rebound_time = NAN, bounce = 0;  // its first rise after its fall, and how high its centre rose
  double largest_turn = 0;                // |angle − its start|
};

// The law's parameters for the case, in a fluid of viscosity ν (ρf = 1).
inline void set_law(const Case& c, double viscosity, collision::SimplifiedSpring<2>& law) {
  collision::SimplifiedSpringParameters spring = c.spring;
  spring.viscosity = viscosity;  // μ = ρf ν: the Stokes number's restitution (6-19)
  spring.static_friction = c.static_friction, spring.kinetic_friction = c.kinetic_friction;
  law = collision::SimplifiedSpring<2>(spring);
}
inline void set_law(const Case& c, double, collision::SoftSphere<2>& law) {
  collision::SoftSphereParameters soft = c.soft;
  soft.friction = c.kinetic_friction;
  law = collision::SoftSphere<2>(soft);
}

template <template <int> class Law>
Result run_with(const Case& c) {
  const std::array<int, 2> cells{int(c.box[0] / c.spacing + 0.5), int(c.box[1] / c.spacing + 0.5)};
  grid::Grid<2> g(cells, Vec<2>::Zero(), c.box);
  const Vec<2> U = Vec<2>::UnitX();
  grid::BoundaryConditions<2> bc;  // closed: no-slip walls
  if (c.stream)
    bc.set(0, 0, grid::BoundaryCondition<2>::dirichlet([U](const Vec<2>&, double) { return U; }))
        .set(0, 1, grid::BoundaryCondition<2>::convective_outflow())
        .set(1, 1, grid::BoundaryCondition<2>::moving_wall(U));
  methods::Settings<2> settings;
  settings.length = c.length;
  settings.reynolds = c.reynolds;
  settings.cfl = c.cfl;
  settings.spm.gravity = settings.sim.gravity = Vec<2>(0, -1 / (c.froude * c.length));
  const double viscosity = c.length / c.reynolds;
  return methods::with_solver<Law>(c.method, g, bc, viscosity, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    if (c.stream) solver.flow().set_initial([U](const Vec<2>&) { return U; });
    rigid::State<2> s;
    s.position = c.centre;
    s.velocity = c.velocity;
    s.orientation = rigid::Orientation<2>(c.angle);
    particles::Particle<2> body(0, c.shape, c.density_ratio, s);
    body.hold_until(c.hold_until);
    solver.add(body);
    set_law(c, viscosity, solver.collision());
    solver.options().velocity_scale = 1;
    solver.options().length_scale = c.length;
    solver.options().epsilon = c.epsilon;
    Result result;
    double rebound_height = 0;
    RunSettings<Solver> run = run_at_cfl<Solver>(c.end_time, c.cfl, c.output);
    run.observe = [&](const Solver& now) {
      const auto& b = now.particles()[0].state();
      const Sample x{now.time(),    b.position[0], b.position[1],        b.orientation.angle(),
                     b.velocity[0], b.velocity[1], b.angular_velocity[0]};
      result.largest_turn = std::max(result.largest_turn, std::abs(x.angle - c.angle));
      if (std::isnan(result.rebound_time) && x.v > 0 && !result.samples.empty() && result.samples.back().v < 0)
        result.rebound_time = x.t, rebound_height = x.y;
      if (!std::isnan(result.rebound_time)) result.bounce = std::max(result.bounce, x.y - rebound_height);
      result.samples.push_back(x);
    };
    // a body that slides to the outlet ends the run its size before it
    run.stop = [&](const Solver& now) { return now.particles()[0].state().position[0] + geometry::size(c.shape) > c.box[0]; };
    result.wall_seconds = dfsi::run(solver, run).wall_seconds;
    const double end = result.samples.back().t;
    double sum = 0, time = 0;
    for (std::size_t n = 1; n < result.samples.size(); ++n) {
      const Sample &a = result.samples[n - 1], &b = result.samples[n];
      if (b.t > end - 1) sum += (b.t - a.t) * (a.u + b.u) / 2, time += b.t - a.t;
    }
    result.final_speed = time > 0 ? sum / time : NAN;
    std::size_t first = result.samples.size();
    while (first > 0 && std::abs(result.samples[first - 1].u) < 0.01) --first;
    if (first > 0 && first < result.samples.size() && result.samples[first].t < end - 1)
      result.stop_time = result.samples[first].t;
    return result;
  });
}

inline Result run(const Case& c) {
  return c.law == Case::Law::SoftSphere ? run_with<collision::SoftSphere>(c) : run_with<collision::SimplifiedSpring>(c);
}

}  // namespace dfsi::cases::body_on_wall
