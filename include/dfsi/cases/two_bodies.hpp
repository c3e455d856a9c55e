#pragma once
// Two bodies in a uniform stream (thesis 6.5.2): two circular cylinders (2D) or spheres (3D) of
// diameter 1, ρs/ρf = 10, at rest on the centreline 2 apart when the stream U = 1 starts
// impulsively. The trailing body (downstream, in the leader's wake) is dragged less, so the
// leader catches it up and they collide; rotation is held, as the thesis holds it. The stream
// enters through every face but the outlet (convective). Lengths in units of d, times of d/U.
#include <cmath>
#include <limits>
#include <vector>

#include "dfsi/cases/common.hpp"
#include "dfsi/collision/potential.hpp"
#include "dfsi/collision/pseudo_pressure.hpp"
#include "dfsi/collision/simplified_spring.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"

namespace dfsi::cases::two_bodies {

enum class Law { PseudoPressure, SimplifiedSpring, SoftSphere, Repulsion };

inline const char* name(Law l) {
  switch (l) {
    case Law::PseudoPressure: return "ppcm";
    case Law::SimplifiedSpring: return "sscm";
    case Law::SoftSphere: return "soft-sphere";
    case Law::Repulsion: return "repulsion";
  }
  return "";
}

struct Case {
  double reynolds = 20;  // U d / ν
  int cells_per_diameter = 12;
  double length = 48, width = 10;  // of the channel (3D: width × width across)
  double first = 4, second = 6;    // the centres' x at the start, on the centreline
  double density_ratio = 10, end_time = 45, cfl = 0.5;
  Law law = Law::PseudoPressure;
  // the thesis's parameters where it gives them (ε_P = 0.3 at Re 20, 0.08 at Re 150); ξ and the
  // SSCM's course are chosen here (docs/collision.md)
  collision::PseudoPressureParameters pseudo_pressure = [] {
    collision::PseudoPressureParameters p;
    p.stiffness = 100, p.thickness = 0.1;
    return p;
  }();
  collision::SimplifiedSpringParameters spring = [] {
    collision::SimplifiedSpringParameters p;
    p.course = 0.05;
    return p;
  }();
  // the law the thesis's SIM and SPMLS runs of this case use: (6-2) with ε_p = 0.001, ρ = 0.12
  collision::Repulsion repulsion{1e-3, 1e-3, 0.12};
  collision::SoftSphereParameters soft = [] {
    collision::SoftSphereParameters p;
    p.restitution = p.tangential_restitution = 0.5;
    return p;
  }();
  methods::Method method{methods::Interface::Spm2P, true};
  // the runner's series and checkpoints (cases/common.hpp, run_at_cfl); none when empty
  std::filesystem::path output;
};

struct Sample {
  double t = 0, distance = 0;  // between the centres
  double relative = 0;         // the leader's velocity less the trailer's, along the stream (> 0: closing)
};

struct Result {
  std::vector<Sample> samples;
  double wall_seconds = 0;
  // the first contact: the closest approach before the bodies first part again
  double contact_time = 0, closest = std::numeric_limits<double>::infinity();
  double largest_relative = 0;
};

template <int dim, template <int> class Collision>
Result run_with(const Case& c, void (*configure)(const Case&, Collision<dim>&)) {
  std::array<int, dim> cells;
  cells.fill(int(c.width * c.cells_per_diameter + 0.5));
  cells[0] = int(c.length * c.cells_per_diameter + 0.5);
  Vec<dim> upper = Vec<dim>::Constant(c.width);
  upper[0] = c.length;
  grid::Grid<dim> g(cells, Vec<dim>::Zero(), upper);
  const Vec<dim> U = Vec<dim>::UnitX();
  const grid::BoundaryConditions<dim> bc = stream_through(U);
  methods::Settings<dim> settings;
  settings.reynolds = c.reynolds;
  settings.cfl = c.cfl;
  return methods::with_solver<Collision>(c.method, g, bc, 1.0 / c.reynolds, settings, [&](auto& solver) {
    using Solver = std::decay_t<decltype(solver)>;
    solver.flow().set_initial([U](const Vec<dim>&) { return U; });
    for (int n = 0; n < 2; ++n) {
      rigid::State<dim> s;
      s.position = Vec<dim>::Constant(c.width / 2);
      s.position[0] = n == 0 ? c.first : c.second;
      particles::Particle<dim> p(n, geometry::Sphere<dim>{0.5}, c.density_ratio, s);
      p.hold_rotation_until(std::numeric_limits<double>::infinity());
      solver.add(p);
    }
    configure(c, solver.collision());
    solver.options().velocity_scale = 1;
    solver.options().length_scale = 1;
    Result result;
    RunSettings<Solver> run = run_at_cfl<Solver>(c.end_time, c.cfl, c.output);
    bool parted = false;
    run.observe = [&](const Solver& s) {
      const auto &a = s.particles()[0].state(), &b = s.particles()[1].state();
      Sample x{s.time(), double((b.position - a.position).norm()), double(a.velocity[0] - b.velocity[0])};
      result.largest_relative = std::max(result.largest_relative, x.relative);
      // contact: the distance's first minimum once the bodies are close, where the relative
      // velocity turns negative (not the start's transient)
      if (!parted && !result.samples.empty() && x.distance < 1.5 && x.relative < 0 && result.samples.back().relative >= 0) {
        parted = true;
        result.contact_time = x.t;
        result.closest = x.distance;
      }
      result.samples.push_back(x);
    };
    result.wall_seconds = dfsi::run(solver, run).wall_seconds;
    return result;
  });
}

template <int dim>
void set_pseudo_pressure(const Case& c, collision::PseudoPressure<dim>& law) {
  law = collision::PseudoPressure<dim>(c.pseudo_pressure);
}
template <int dim>
void set_spring(const Case& c, collision::SimplifiedSpring<dim>& law) {
  collision::SimplifiedSpringParameters p = c.spring;
  p.viscosity = 1 / c.reynolds;  // μ = ρf ν, ρf = 1: the Stokes number's restitution (6-19)
  law = collision::SimplifiedSpring<dim>(p);
}
template <int dim>
void set_soft(const Case& c, collision::SoftSphere<dim>& law) {
  law = collision::SoftSphere<dim>(c.soft);
}

template <int dim>
void set_repulsion(const Case& c, collision::GlowinskiRepulsion<dim>& law) {
  law = collision::GlowinskiRepulsion<dim>(c.repulsion);
}

template <int dim>
Result run(const Case& c) {
  switch (c.law) {
    case Law::PseudoPressure: return run_with<dim, collision::PseudoPressure>(c, set_pseudo_pressure<dim>);
    case Law::SimplifiedSpring: return run_with<dim, collision::SimplifiedSpring>(c, set_spring<dim>);
    case Law::SoftSphere: return run_with<dim, collision::SoftSphere>(c, set_soft<dim>);
    case Law::Repulsion: return run_with<dim, collision::GlowinskiRepulsion>(c, set_repulsion<dim>);
  }
  return {};
}

}  // namespace dfsi::cases::two_bodies
