#pragma once
// The composition of a scene's solver, shared by the translation units that instantiate it:
// scene_run.cpp (bodies that do not touch) and scene_run_contact.cpp (with a collision law), so
// that the two sets of instantiations compile side by side.
#include <fstream>
#include <memory>
#include <sstream>
#include <type_traits>

#include "dfsi/collision/potential.hpp"
#include "dfsi/collision/pseudo_pressure.hpp"
#include "dfsi/collision/simplified_spring.hpp"
#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/collision/start_overlap.hpp"
#include "dfsi/dfsi.hpp"
#include "dfsi/methods.hpp"
#include "dfsi/run.hpp"
#include "dfsi/scene/scene.hpp"
#include "dfsi/sim/sharp_interface.hpp"
#include "dfsi/solver.hpp"
#include "dfsi/spm/one_projection.hpp"
#include "dfsi/spm/two_projection.hpp"

namespace dfsi::scene::detail {

template <int dim>
Vec<dim> vec(const std::array<double, 3>& a) {
  Vec<dim> v;
  for (int d = 0; d < dim; ++d) v[d] = a[d];
  return v;
}

// The velocity the expressions give at x and t.
template <int dim>
Vec<dim> evaluate(const std::array<Expression, 3>& u, const Vec<dim>& x, double t) {
  Vec<dim> v;
  for (int d = 0; d < dim; ++d) v[d] = u[d](x[0], x[1], dim == 3 ? x[dim - 1] : 0.0, t);
  return v;
}

template <int dim>
grid::BoundaryConditions<dim> boundary_conditions(const Scene& s) {
  grid::BoundaryConditions<dim> bc;
  using B = grid::BoundaryCondition<dim>;
  for (int f = 0; f < 2 * dim; ++f) {
    const Face& face = s.faces[f];
    B c = B::no_slip();
    if (face.kind == "moving_wall") c = B::moving_wall(evaluate<dim>(face.velocity, Vec<dim>::Zero(), 0));  // constants
    else if (face.kind == "inflow")
      c = B::dirichlet([u = face.velocity](const Vec<dim>& x, double t) { return evaluate<dim>(u, x, t); });
    else if (face.kind == "slip") c = B::slip();
    else if (face.kind == "periodic") c = B::periodic();
    else if (face.kind == "zero_gradient") c = B::zero_gradient();
    else if (face.kind == "convective_outflow") c = B::convective_outflow();
    bc.set(f / 2, f % 2, c);
  }
  return bc;
}

template <int dim>
particles::Particle<dim> make_particle(int id, const ParticleSpec& p, rigid::Scheme scheme) {
  geometry::Shape<dim> shape = geometry::Sphere<dim>{p.size[0]};
  if (p.shape == "ellipse" || p.shape == "ellipsoid") shape = geometry::Ellipsoid<dim>{vec<dim>(p.size)};
  if (p.shape == "rectangle" || p.shape == "block") shape = geometry::Block<dim>{vec<dim>(p.size)};
  if (p.shape == "gaussian_bump") shape = geometry::GaussianBump<dim>{p.bump[0], p.bump[1], p.bump[2], p.bump[3]};
  rigid::State<dim> s;
  s.position = vec<dim>(p.position);
  s.velocity = vec<dim>(p.velocity);
  if constexpr (dim == 2) s.orientation = rigid::Orientation<2>(p.euler[0]);
  else s.orientation = rigid::Orientation<3>::from_euler(p.euler[0], p.euler[1], p.euler[2]);
  const auto motion = p.motion == "fixed"      ? particles::Motion::Fixed
                      : p.motion == "rotating" ? particles::Motion::Rotating
                                               : particles::Motion::Free;
  particles::Particle<dim> particle(id, shape, p.density, s, motion, scheme);
  particle.hold_rotation_until(p.hold_rotation_until);
  particle.hold_until(p.hold_until);
  return particle;
}

// The parameters of the scene's interface form, by the method table's one rule
// (methods::parameters): SPM's thickness given, from (3-29) for the smallest body's size d, or
// calibrated at the scene's Reynolds number; or SIM's.
template <int dim, class Form>
auto interface_parameters(const Scene& s, const grid::Grid<dim>& g, double d) {
  methods::Method method(methods::parse_interface(s.interface), s.thickness != "3-29" && !(s.interface_thickness > 0),
                         s.interface_thickness / g.min_spacing());
  methods::Settings<dim> settings;
  settings.length = d;
  settings.reynolds = s.reynolds;
  settings.cfl = s.cfl;
  settings.spm.fluid_density = settings.sim.fluid_density = s.fluid_density;
  settings.spm.gravity = settings.sim.gravity = vec<dim>(s.gravity);
  settings.spm.forcing_time = s.forcing_time;
  settings.sim.loads = s.sim_loads == "tractions" ? sim::LoadsFrom::Tractions : sim::LoadsFrom::MomentumBalance;
  return methods::parameters<Form>(method, g, settings);
}

// Bodies placed overlapping deeper than `depth` of their size are refused, with both ids.
template <int dim>
void refuse_start_overlaps(const Scene& s, const std::vector<particles::Particle<dim>>& bodies, double depth) {
  try {
    collision::check_start_overlaps(bodies, depth);
  } catch (const Error& e) {
    fail("{}: {}", s.file.string(), e.what());
  }
}

// The collision law from [collision] and the bodies' surfaces where they differ from it; bodies
// placed overlapping deeper than its collision course are refused, with both ids.
template <int dim>
void configure_contacts(collision::SoftSphere<dim>& law, const Scene& s, const std::vector<particles::Particle<dim>>& bodies) {
  const collision::SoftSphereParameters& c = s.collision.soft_sphere;
  law = collision::SoftSphere<dim>(c);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const ParticleSpec& b = s.particles[i];
    if (b.restitution || b.tangential_restitution || b.friction)
      law.set_material(bodies[i].id(), {b.restitution.value_or(c.restitution),
                                        b.tangential_restitution.value_or(b.restitution.value_or(c.tangential_restitution)),
                                        b.friction.value_or(c.friction)});
  }
  refuse_start_overlaps(s, bodies, c.max_overlap);
}
// The thesis's laws (6.3, 6.4): bodies may start a hundredth of their size into each other.
template <int dim>
void configure_contacts(collision::SimplifiedSpring<dim>& law, const Scene& s,
                        const std::vector<particles::Particle<dim>>& bodies) {
  law = collision::SimplifiedSpring<dim>(s.collision.simplified_spring);
  refuse_start_overlaps(s, bodies, 0.01);
}
template <int dim>
void configure_contacts(collision::PseudoPressure<dim>& law, const Scene& s,
                        const std::vector<particles::Particle<dim>>& bodies) {
  law = collision::PseudoPressure<dim>(s.collision.pseudo_pressure);
  refuse_start_overlaps(s, bodies, 0.01);
}

// The repulsive potentials (6-1), (6-2): likewise.
template <int dim, class Law>
void configure_contacts(collision::Potential<dim, Law>& law, const Scene& s,
                        const std::vector<particles::Particle<dim>>& bodies) {
  if constexpr (std::is_same_v<Law, collision::Repulsion>) law = collision::Potential<dim, Law>(s.collision.repulsion);
  else law = collision::Potential<dim, Law>(s.collision.lennard_jones);
  refuse_start_overlaps(s, bodies, 0.01);
}

// What a checkpoint must be of: the scene file's text (a restarted run may not change it).
inline std::string scene_key(const Scene& s) {
  std::ifstream in(s.file);
  std::ostringstream text;
  text << in.rdbuf();
  return std::to_string(std::hash<std::string>{}(text.str()));
}

template <int dim, class Policies>
int run_scene(const Scene& s, const RunOptions& run_options) {
  std::array<int, dim> cells;
  for (int d = 0; d < dim; ++d) cells[d] = s.cells[d];
  grid::Grid<dim> g(cells, vec<dim>(s.lower), vec<dim>(s.upper));
  using Form = typename Policies::template interface<dim>;
  const rigid::Scheme scheme = s.integrator == "bdf1"   ? rigid::Scheme::Bdf1
                               : s.integrator == "bdf2" ? rigid::Scheme::Bdf2
                               : s.integrator == "bdf3" ? rigid::Scheme::Bdf3
                                                        : rigid::Scheme::SymplecticEuler;
  std::vector<particles::Particle<dim>> bodies;
  double smallest = g.min_spacing();  // no bodies: a length the grid has
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    bodies.push_back(make_particle<dim>(int(i), s.particles[i], scheme));
    const double d = geometry::size(bodies.back().shape());
    smallest = i == 0 ? d : std::min(smallest, d);
  }
  RunSettings<Solver<dim, Policies>> settings;
  settings.end_time = s.end_time;
  settings.cfl = s.cfl;
  settings.dt_max = s.dt_max;
  settings.output = s.output;
  settings.frame_interval = s.vti_interval;
  settings.checkpoint_seconds = run_options.checkpoint_seconds;
  settings.key = scene_key(s);
  settings.restart = run_options.restart ? Restart::Required : Restart::Never;
  settings.fft_wisdom = run_options.fft_wisdom.empty() ? linalg::shared_fft_wisdom() : run_options.fft_wisdom;
  plan_as_before(settings);  // a restarted run plans as the run before and repeats its steps
  Solver<dim, Policies> solver(g, boundary_conditions<dim>(s), s.viscosity, interface_parameters<dim, Form>(s, g, smallest));
  solver.flow().set_initial([&s](const Vec<dim>& x) { return evaluate<dim>(s.initial_velocity, x, 0); });
  double initial_speed = 0;  // the fastest initial flow at the cell centres, for the velocity scale
  for_each_cell(g.box(), [&](int i, int j, int k) {
    initial_speed = std::max(initial_speed, double(evaluate<dim>(s.initial_velocity, g.cell_centre(i, j, k), 0).norm()));
  });
  for (const ProbeSpec& p : s.probes)
    settings.probes.push_back(
        {p.name, vec<dim>(p.position),
         p.quantity == "pressure" ? diagnostics::ProbeQuantity::Pressure : diagnostics::ProbeQuantity::Velocity});
  if constexpr (Solver<dim, Policies>::Collision::active) configure_contacts(solver.collision(), s, bodies);
  for (auto& p : bodies) try {
      solver.add(std::move(p));
    } catch (const Error& e) {  // a body outside the domain or on another: name the scene
      fail("{}: {}", s.file.string(), e.what());
    }

  coupling::Options& options = solver.options();
  options.method = coupling::parse_method(s.coupling);  // the scene's choice, at run time
  options.relaxation = s.relaxation;
  options.epsilon = s.epsilon;
  options.length_scale = s.length_scale > 0 ? s.length_scale : smallest;
  const double own_speed =
      std::max({solver.flow().boundary_speed(), initial_speed, std::sqrt(solver.gravity_acceleration() * options.length_scale)});
  options.velocity_scale = s.velocity_scale > 0 ? s.velocity_scale : own_speed > 0 ? own_speed : 1.0;
  options.density_scale = s.fluid_density;
  options.max_subiterations = s.max_subiterations;
  options.converge_fluid = s.converge_fluid;
  const RunSummary r = run(solver, settings);
  fmt::print("{}: t = {:.6g} after {} steps, {:.2f} sub-iterations a step; output in {}\n", s.file.string(), r.time, r.steps,
             r.mean_subiterations, s.output.string());
  return 0;
}

// A scene with a collision law: the soft sphere (scene_run_contact.cpp), the thesis's
// (scene_run_thesis_contact.cpp), the repulsive potentials (scene_run_potential.cpp).
template <int dim>
int run_with_contacts(const Scene& s, const RunOptions& o);
template <int dim>
int run_with_thesis_contacts(const Scene& s, const RunOptions& o);
template <int dim>
int run_with_potential(const Scene& s, const RunOptions& o);

}  // namespace dfsi::scene::detail
