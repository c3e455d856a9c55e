#pragma once
// The Simplified Spring Collision Model (SSCM) of thesis 6.3: contacts found from the bodies'
// overlapping functions (collision/overlap.hpp, (6-4)–(6-13)), a spring without a dashpot whose
// stiffness stops the approach within the collision course σ (6-22), (6-23), softened once the
// bodies part so that they leave with the restitution coefficient e_N (6-25), and e itself from
// the contact's Stokes number (6-18)–(6-20) where a fluid viscosity is given. Friction (6.3.2):
// the contact point sticks (rolling) while the force that holds it stays within μ_s |F_N|, and
// slides with μ_k |F_N| (6-29) otherwise. Advanced in sub-steps with the fluid's load held
// (collision/sub_stepped.hpp).
#include <algorithm>
#include <cmath>
#include <vector>

#include "dfsi/collision/overlap.hpp"
#include "dfsi/collision/parameters.hpp"
#include "dfsi/collision/sub_stepped.hpp"

namespace dfsi::collision {

template <int dim, class Real = double>
class SimplifiedSpringLaw {
 public:
  using Moving = MovingBody<dim, Real>;
  struct Pair {
    int a = 0, b = 0;  // ids; b < 0: the wall on face −1 − b
    int touched = -1;  // the last sub-step it touched in: −1 the step before (under way), −2 never
    Real stiffness = 0, restitution = 0, deepest = 0, unloading = 0, course = 0, duration = 0;

    static constexpr std::size_t fields = 6;
    void pack(std::vector<Real>& out) const {
      out.insert(out.end(), {stiffness, restitution, deepest, unloading, course, duration});
    }
    void unpack(const Real* f) {
      stiffness = f[0], restitution = f[1], deepest = f[2], unloading = f[3], course = f[4], duration = f[5];
    }
  };

  SimplifiedSpringLaw() = default;
  explicit SimplifiedSpringLaw(const SimplifiedSpringParameters& p) : parameters_(p) { parameters_.validate(); }
  const SimplifiedSpringParameters& parameters() const { return parameters_; }

  // two bodies' fields meet when their surfaces are their two courses apart
  Real margin(Real largest, const grid::Grid<dim, Real>& /*g*/) const { return 2 * Real(parameters_.course) * largest; }
  // Sub-steps a fraction of the shortest contact under way, or of the shortest that can begin.
  // The contacts' own durations rule while there are any: a sub-step that changed with the
  // bodies' speeds within a contact would cost the explicit steps their symmetry, and the
  // rebound its energy (1.4% at e = 1 with 40 sub-steps, measured).
  int substeps(Real dt, const std::vector<Moving>& moving, Real fastest, const std::vector<Pair>& history) {
    fluid_step_ = dt;
    if (!history.empty()) {
      Real tc = history.front().duration;
      for (const Pair& p : history) tc = std::min(tc, p.duration);
      return std::max(1, int(std::ceil(dt / tc * parameters_.substeps)));
    }
    Real smallest = std::numeric_limits<Real>::infinity(), pressing = 0;
    for (const Moving& m : moving)
      if (m.moves()) {
        smallest = std::min(smallest, geometry::size(*m.shape));
        pressing = std::max(pressing, m.pressing.norm());
      }
    const Real tc = duration(Real(parameters_.course) * smallest, 2 * fastest, 2 * pressing);
    return std::max(1, int(std::ceil(dt / tc * parameters_.substeps)));
  }

  void touch(Moving& a, Moving* b, int face, Real plane, const grid::Grid<dim, Real>& g,
             const grid::BoundaryConditions<dim, Real>& walls, Real t, int substep, Real h, Pair& p) const {
    const Real course_a = Real(parameters_.course) * geometry::size(*a.shape),
               course_b = b ? Real(parameters_.course) * geometry::size(*b->shape) : Real(0);
    const Placed<dim, Real> pa = a.placed();
    const Placed<dim, Real> pb = b ? b->placed() : pa;
    const Overlap<dim, Real> o =
        b ? overlap(g, pa, course_a, pb, course_b) : overlap(g, pa, course_a, Wall<Real>{face / 2, face % 2, plane});
    if (o.volume == 0) return;
    renew(p, substep);
    a.touched = true;
    if (b) b->touched = true;
    const Vec<dim, Real>& x = o.centre;
    const Vec<dim, Real>& n = o.normal;
    Vec<dim, Real> wall_velocity = Vec<dim, Real>::Zero();
    if (!b && walls.kind(face / 2, face % 2) == grid::BcKind::MovingWall)
      wall_velocity = walls.face(face / 2, face % 2).velocity(x, t);
    const Vec<dim, Real> u = a.velocity_at(x) - (b ? b->velocity_at(x) : wall_velocity);
    const Real approach = u.dot(n);
    const Real mass = 1 / (a.inverse_mass_along(x, n) + (b ? b->inverse_mass_along(x, n) : 0));
    // the load that presses the pair together along the normal, per unit of its mass: the one
    // the spring is made for (MovingBody::pressing), and the one it bears now (the held loads)
    const Vec<dim, Real> zero = Vec<dim, Real>::Zero();
    const auto along = [&](const Vec<dim, Real>& va, const Vec<dim, Real>& vb) { return std::max((va - vb).dot(n), Real(0)); };
    const Real pressing = along(a.pressing, b ? b->pressing : zero),
               bearing = along(Vec<dim, Real>(a.inverse_mass * a.held_force),
                               b ? Vec<dim, Real>(b->inverse_mass * b->held_force) : zero);
    if (p.stiffness == 0) begin(p, a, b, pa, pb, x, u, approach, mass, pressing, course_a + course_b);
    // (6-24), (6-25): the spring k δ while the bodies close, e_N² k δ once they part; back on k
    // if they close deeper than they had. Where e_N² k would not hold the load the pair bears, a
    // floor (the thesis's force against the weight of a body at rest, 6.5.1.1) takes over: a
    // spring that holds it at the deepest overlap, or at the course where they closed past it
    // (their surfaces through each other), m a δ / min(δ_max, σ), critically damped, so that
    // the pair comes to rest there. A floor of the load alone, whatever δ and undamped, left the
    // rest neutral: it cancelled the fluid's drag on any motion off the wall with the rest of the
    // load, and a body resting on a wall drifted off it at whatever speed it was given.
    const Real delta = o.depth;
    if (p.unloading != 0 && delta > p.deepest) p.unloading = 0;
    if (p.unloading == 0 && approach < 0) p.unloading = 1;
    p.deepest = std::max(p.deepest, delta);
    const Real parting = p.restitution * p.restitution * p.stiffness,
               floor = p.deepest > 0 ? mass * bearing / std::min(p.deepest, p.course) : Real(0);
    const Real normal = p.unloading == 0   ? p.stiffness * delta
                        : parting >= floor ? parting * delta
                                           : std::max(floor * delta + 2 * std::sqrt(mass * floor) * approach, Real(0));
    Vec<dim, Real> f = -normal * n;  // on a
    f += friction(a, b, x, Vec<dim, Real>(u - approach * n), n, normal, h);
    a.apply(x, f);
    if (b) b->apply(x, Vec<dim, Real>(-f));
  }

 private:
  // The time a spring of (6-23) holds an approach at `speed` under the acceleration `pressing`,
  // no longer than 8 fluid steps (a contact that begins at rest).
  Real duration(Real course, Real speed, Real pressing) const {
    const Real longest = 8 * fluid_step_, rate = std::sqrt(speed * speed + 2 * pressing * course);
    return rate > 0 ? std::min(longest, Real(M_PI) * course / rate) : longest;
  }

  // A contact's spring and restitution where it begins. (6-23) k = m u² / σ², with the load's
  // work 2 m a σ added to the kinetic energy, so that a contact that begins slowly holds its load
  // within the course too; between bodies that meet at rest, the spring of 8 fluid steps.
  void begin(Pair& p, const Moving& a, const Moving* b, const Placed<dim, Real>& pa, const Placed<dim, Real>& pb,
             const Vec<dim, Real>& x, const Vec<dim, Real>& u, Real approach, Real mass, Real pressing, Real course) const {
    p.course = course;
    p.duration = duration(course, std::abs(approach), pressing);
    const Real speed = u.norm(), rest = Real(M_PI) / p.duration;
    p.stiffness =
        speed > 0 || pressing > 0 ? mass * (speed * speed + 2 * pressing * course) / (course * course) : mass * rest * rest;
    Real e = Real(parameters_.restitution);
    if (parameters_.viscosity > 0) {
      // (6-18): St = m_ij |u_ij| / (6π μ r_ij²), m_ij the reduced mass, r_ij the reduced radius
      // from the surfaces' curvatures where they meet (a wall's is 0)
      const Real reduced = 1 / (a.inverse_mass + (b ? b->inverse_mass : 0));
      const Real radius = reduced_radius(pa, b ? &pb : nullptr, x);
      const Real stokes = reduced * speed / (6 * Real(M_PI) * Real(parameters_.viscosity) * radius * radius);
      // (6-20): the normal restitution, the share of the approach in the relative velocity
      e *= Real(wet_restitution(double(stokes))) * (speed > 0 ? std::abs(approach) / speed : 1);
    }
    p.restitution = e;
  }

  // (6.3.2) the tangential force on a: the force that holds the contact point still over the
  // sub-step against its slip and the held loads' acceleration of it, while within μ_s |F_N|
  // (rolling); else kinetic friction against the slip (6-26)–(6-29).
  Vec<dim, Real> friction(const Moving& a, const Moving* b, const Vec<dim, Real>& x, const Vec<dim, Real>& slip,
                          const Vec<dim, Real>& n, Real normal, Real h) const {
    if (parameters_.static_friction == 0 || normal <= 0) return Vec<dim, Real>::Zero();
    // the held loads' acceleration of the contact point, its turning part included: the fluid's
    // torque on a sphere rolling in shear slips it as its force does
    const auto accelerating = [&x](const Moving& m) {
      return Vec<dim, Real>(
          m.inverse_mass * m.held_force +
          geometry::cross(typename Moving::Angular(m.inverse_inertia * m.held_torque), Vec<dim, Real>(x - m.position)));
    };
    const Vec<dim, Real> held = accelerating(a) - (b ? accelerating(*b) : Vec<dim, Real>(Vec<dim, Real>::Zero()));
    Vec<dim, Real> drift = slip + h * (held - held.dot(n) * n);
    if (drift.norm() == 0) return Vec<dim, Real>::Zero();
    const Vec<dim, Real> t = drift.normalized();
    const Real mass = 1 / (a.inverse_mass_along(x, t) + (b ? b->inverse_mass_along(x, t) : 0));
    const Real hold = mass * drift.norm() / h;
    if (hold <= Real(parameters_.static_friction) * normal) return -hold * t;
    const Vec<dim, Real> sliding = slip.norm() > 0 ? Vec<dim, Real>(slip.normalized()) : t;
    return -Real(parameters_.kinetic_friction) * normal * sliding;
  }

  SimplifiedSpringParameters parameters_;
  Real fluid_step_ = 0;
};

// The SSCM collision policy of dfsi::Solver.
template <int dim, class Real = double>
class SimplifiedSpring : public SubSteppedContacts<dim, SimplifiedSpringLaw<dim, Real>, Real> {
 public:
  SimplifiedSpring() = default;
  explicit SimplifiedSpring(const SimplifiedSpringParameters& p)
      : SubSteppedContacts<dim, SimplifiedSpringLaw<dim, Real>, Real>(SimplifiedSpringLaw<dim, Real>(p)) {}
  const SimplifiedSpringParameters& parameters() const { return this->law().parameters(); }
};

}  // namespace dfsi::collision
