#pragma once
// The soft-sphere collision law: a linear spring and dashpot along the contact normal and a
// tangential spring and dashpot capped by Coulomb friction, between bodies and between a body
// and each wall of the domain, as resolved-particle codes use it (Costa et al. 2015, Biegert et
// al. 2017). Contacts last a chosen time T_c of a few fluid steps, with the spring and dashpot
// set from the restitution coefficients so that a dry contact rebounds with exactly them:
//   k = m* (π² + ln² e) / T_c²,  η = −2 m* ln e / T_c,
// m* the effective mass of the pair along the direction (normal or tangential) at the contact
// point, set when the contact begins (and stiffened where it meets more than it was set for:
// touch()). The bodies are advanced through the fluid step in sub-steps of T_c / substeps with
// the fluid's load held (collision/sub_stepped.hpp). With a lubrication correction
// (LubricationParameters) the film between surfaces closer than the grid resolves adds its force
// before they touch and after they part, and the contact itself keeps the dry restitution.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "dfsi/collision/overlap.hpp"
#include "dfsi/collision/parameters.hpp"
#include "dfsi/collision/sub_stepped.hpp"

namespace dfsi::collision {

// The law of one contact, for SubSteppedContacts.
template <int dim, class Real = double>
class SpringDashpot {
 public:
  using Moving = MovingBody<dim, Real>;
  // The spring and dashpot of one contact, fixed when it begins, and its tangential spring's
  // stretch.
  struct Pair {
    int a = 0, b = 0;  // ids; b < 0: the wall on face −1 − b
    int touched = -1;  // the last sub-step it touched in: −1 the step before (under way), −2 never
    Real duration = 0, normal_mass = 0, normal_stiffness = 0, normal_damping = 0, tangential_stiffness = 0,
         tangential_damping = 0, friction = 0, course = 0, base_force = 0, base_overlap = 0;
    Vec<dim, Real> stretch = Vec<dim, Real>::Zero();

    static constexpr std::size_t fields = 10 + dim;
    void pack(std::vector<Real>& out) const {
      out.insert(out.end(), {duration, normal_mass, normal_stiffness, normal_damping, tangential_stiffness, tangential_damping,
                             friction, course, base_force, base_overlap});
      for (int d = 0; d < dim; ++d) out.push_back(stretch[d]);
    }
    void unpack(const Real* f) {
      duration = f[0], normal_mass = f[1], normal_stiffness = f[2], normal_damping = f[3];
      tangential_stiffness = f[4], tangential_damping = f[5], friction = f[6], course = f[7];
      base_force = f[8], base_overlap = f[9];
      for (int d = 0; d < dim; ++d) stretch[d] = f[10 + d];
    }
  };

  SpringDashpot() = default;
  explicit SpringDashpot(const SoftSphereParameters& p) : parameters_(p), lowest_restitution_(p.restitution) {
    parameters_.validate();
  }
  const SoftSphereParameters& parameters() const { return parameters_; }
  // The surface of the body with this id, from now on.
  void set_material(int id, const ContactMaterial& m) {
    m.validate();
    const auto it = std::lower_bound(materials_.begin(), materials_.end(), id, id_before);
    if (it != materials_.end() && it->first == id) it->second = m;
    else materials_.insert(it, {id, m});
    lowest_restitution_ = std::min(lowest_restitution_, m.restitution);
  }
  ContactMaterial material(int id) const {
    const auto it = std::lower_bound(materials_.begin(), materials_.end(), id, id_before);
    if (it != materials_.end() && it->first == id) return it->second;
    return {parameters_.restitution, parameters_.tangential_restitution, parameters_.friction};
  }

  Real margin(Real /*largest*/, const grid::Grid<dim, Real>& g) const { return std::max(Real(parameters_.range), film_range(g)); }
  // Sub-steps a fraction of the shortest contact under way or that can begin in the step.
  int substeps(Real dt, const std::vector<Moving>& moving, Real fastest, const std::vector<Pair>& history) {
    h_fluid_ = dt;
    const Real longest = longest_contact(dt);
    Real smallest = std::numeric_limits<Real>::infinity(), pressing = 0;
    for (const Moving& m : moving)
      if (m.moves()) {
        smallest = std::min(smallest, geometry::size(*m.shape));
        pressing = std::max(pressing, m.pressing.norm());
      }
    Real tc =
        contact_time(longest, Real(parameters_.max_overlap) * smallest, 2 * fastest, 2 * pressing, Real(lowest_restitution_));
    for (const Pair& p : history) tc = std::min(tc, p.duration);
    return std::max(1, int(std::ceil(dt / tc * parameters_.substeps)));
  }

  // The forces of one contact over a sub-step of length h: a with b, or (b null) with the wall
  // on `face` (2 axis + side) at `plane`.
  void touch(Moving& a, Moving* b, int face, Real plane, const grid::Grid<dim, Real>& g,
             const grid::BoundaryConditions<dim, Real>& walls, Real t, int substep, Real h, Pair& p) const {
    Contact<dim, Real> c = b ? contact(a.placed(), b->placed()) : wall_contact(a.placed(), face / 2, face % 2, plane);
    const Real gap = c.gap;  // the surfaces', for the film
    c.gap -= Real(parameters_.range);
    Vec<dim, Real> wall_velocity = Vec<dim, Real>::Zero();
    if (!b && walls.kind(face / 2, face % 2) == grid::BcKind::MovingWall)
      wall_velocity = walls.face(face / 2, face % 2).velocity(c.point, t);
    const Vec<dim, Real> u = a.velocity_at(c.point) - (b ? b->velocity_at(c.point) : wall_velocity);
    const Real approach = u.dot(c.normal);
    // The part of the sub-step in contact, and the mean overlap over it, from the gap now and
    // the gap the approach speed leads to: a contact that begins or ends inside a sub-step
    // then gets its share of the impulse, not all or none of it.
    const Real gap_end = c.gap - approach * h;
    if (c.gap >= 0 && gap_end >= 0) return lubricate(a, b, c, gap, approach, g, h);
    const Real in_contact =
        c.gap < 0 && gap_end < 0 ? 1 : std::min(c.gap, gap_end) / (std::min(c.gap, gap_end) - std::max(c.gap, gap_end));
    const Real overlap = in_contact == 1 ? -c.gap : (std::max(-c.gap, Real(0)) + std::max(-gap_end, Real(0))) / 2;
    const Vec<dim, Real> slip = u - approach * c.normal;
    renew(p, substep);
    a.touched = true;
    if (b) b->touched = true;
    if (p.normal_stiffness == 0) begin(p, a, b, c, slip, approach, longest_contact(h_fluid_));
    else if (approach > Real(1.5 * M_PI) * p.course / p.duration) faster(p, overlap, approach);
    // normal: the spring from where its segment began (the contact, or the approach it was
    // stiffened for), 16 times as stiff past three courses (its period a quarter): an impact
    // stops within the course, and a load the contact was not made for, a stack's weight, is
    // held within little more than three. Piecewise linear in the overlap, so conservative, and
    // never pulling. The dashpot on the mean approach speed over the sub-step, Crank–Nicolson
    // in the pair's effective mass (second order too).
    const Real knee = 3 * p.course, past_course = std::max(overlap - knee, Real(0)) - std::max(p.base_overlap - knee, Real(0));
    const Real spring =
        std::max(p.base_force + p.normal_stiffness * (overlap - p.base_overlap + hardening * past_course), Real(0));
    const Real normal = in_contact * (spring + p.normal_damping * approach) / (1 + p.normal_damping * h / (2 * p.normal_mass));
    // tangential: the spring's stretch kept in the tangent plane, capped by Coulomb friction
    p.stretch = p.stretch - p.stretch.dot(c.normal) * c.normal + in_contact * h * slip;
    Vec<dim, Real> tangential = -in_contact * (p.tangential_stiffness * p.stretch + p.tangential_damping * slip);
    const Real cap = p.friction * std::abs(normal);
    if (tangential.norm() > cap) {
      tangential = tangential.norm() > 0 ? Vec<dim, Real>(tangential * (cap / tangential.norm())) : tangential;
      p.stretch = p.tangential_stiffness > 0 && in_contact > 0
                      ? Vec<dim, Real>(-(tangential / in_contact + p.tangential_damping * slip) / p.tangential_stiffness)
                      : Vec<dim, Real>::Zero();
    }
    const Vec<dim, Real> f = -normal * c.normal + tangential;  // on a
    a.apply(c.point, f);
    if (b) b->apply(c.point, Vec<dim, Real>(-f));
  }

 private:
  // The longest a contact may last: T_c given, or contact_steps fluid steps.
  Real longest_contact(Real dt) const {
    return parameters_.contact_time > 0 ? Real(parameters_.contact_time) : Real(parameters_.contact_steps) * dt;
  }
  // The contact time that stops an approach at `speed` under an acceleration `pressing`
  // within `overlap` x, and no longer than longest: the spring of natural frequency ω stops them
  // at a/ω² + √((a/ω²)² + (v/ω)²) (the load's sag doubled when it comes at once), which is x
  // for ω = √(v² + 2 a x) / x, and T_c = √(π² + ln² e) / ω.
  Real contact_time(Real longest, Real overlap, Real speed, Real pressing, Real restitution) const {
    if (parameters_.contact_time > 0) return longest;
    const Real log_e = std::log(restitution);
    const Real v = std::max(speed, Real(0)), a = std::max(pressing, Real(0));
    if (v == 0 && a == 0) return longest;
    return std::min(longest, std::sqrt(Real(M_PI * M_PI) + log_e * log_e) * overlap / std::sqrt(v * v + 2 * a * overlap));
  }

  // A contact's duration, spring and dashpot from the effective masses and the approach where it
  // begins.
  void begin(Pair& p, const Moving& a, const Moving* b, const Contact<dim, Real>& c, const Vec<dim, Real>& slip, Real approach,
             Real longest) const {
    const Vec<dim, Real> t = slip.norm() > 0 ? Vec<dim, Real>(slip.normalized()) : Vec<dim, Real>(c.normal.unitOrthogonal());
    const Real normal_mass = p.normal_mass =
        1 / (a.inverse_mass_along(c.point, c.normal) + (b ? b->inverse_mass_along(c.point, c.normal) : 0));
    const Real tangential_mass = 1 / (a.inverse_mass_along(c.point, t) + (b ? b->inverse_mass_along(c.point, t) : 0));
    // the load: the larger of the bodies' own, in whatever direction, not their difference along
    // the normal, which vanishes for bodies that gravity presses alike onto one another: in a
    // pile a contact carries the weight of the bodies on it, sideways too
    const Real pressing = std::max(a.pressing.norm(), b ? b->pressing.norm() : Real(0));
    const Real size = smaller_size(a, b);
    // the pair's surfaces: the geometric mean of the bodies', or the body's on a wall
    const ContactMaterial ma = material(a.id), mb = b ? material(b->id) : ma;
    const Real e = Real(std::sqrt(ma.restitution * mb.restitution)),
               e_t = Real(std::sqrt(ma.tangential_restitution * mb.tangential_restitution));
    p.friction = Real(std::sqrt(ma.friction * mb.friction));
    p.course = Real(parameters_.max_overlap) * size;
    const Real tc = p.duration = contact_time(longest, p.course, approach, pressing, e);
    auto spring = [tc](Real mass, Real e) { return mass * (Real(M_PI * M_PI) + std::log(e) * std::log(e)) / (tc * tc); };
    auto dashpot = [tc](Real mass, Real e) { return -2 * mass * std::log(e) / tc; };
    p.normal_stiffness = spring(normal_mass, e);
    p.normal_damping = dashpot(normal_mass, e);
    p.tangential_stiffness = spring(tangential_mass, e_t);
    p.tangential_damping = dashpot(tangential_mass, e_t);
  }

  // The size of the smaller body of a pair, or of the body on a wall (b null).
  static Real smaller_size(const Moving& a, const Moving* b) {
    return std::min(geometry::size(*a.shape), b ? geometry::size(*b->shape) : geometry::size(*a.shape));
  }
  Real film_range(const grid::Grid<dim, Real>& g) const {
    return parameters_.lubrication.on() ? Real(parameters_.lubrication.cells) * g.min_spacing() : Real(0);
  }
  // The film's force over a sub-step between surfaces `gap` apart that do not touch
  // (LubricationParameters), Crank–Nicolson in the pair's effective mass along the normal as the
  // dashpot is: stable however stiff the film. A flat face counts as the sphere of the body's
  // size (the film of a flat face is not modelled). The bodies count as touched: their
  // sub-stepped motion is the step's.
  void lubricate(Moving& a, Moving* b, const Contact<dim, Real>& c, Real gap, Real approach, const grid::Grid<dim, Real>& g,
                 Real h) const {
    const LubricationParameters& l = parameters_.lubrication;
    const Real resolved = film_range(g);
    if (!l.on() || gap >= resolved) return;
    const Placed<dim, Real> pa = a.placed(), pb = b ? b->placed() : pa;
    const Real size = smaller_size(a, b);
    const Real r = std::min(reduced_radius(pa, b ? &pb : nullptr, c.point), size / 2);
    const Real film = std::max(gap, Real(l.roughness) * r), mu = Real(l.viscosity), pi = Real(M_PI);
    const Real coefficient = dim == 3 ? 6 * pi * mu * r * r * (1 / film - 1 / resolved)
                                      : 3 * std::sqrt(Real(2)) * pi * mu * r * std::sqrt(r) *
                                            (1 / (film * std::sqrt(film)) - 1 / (resolved * std::sqrt(resolved)));
    if (!(coefficient > 0)) return;
    const Real mass = 1 / (a.inverse_mass_along(c.point, c.normal) + (b ? b->inverse_mass_along(c.point, c.normal) : 0));
    const Vec<dim, Real> f = -(coefficient * approach / (1 + coefficient * h / (2 * mass))) * c.normal;  // on a
    a.apply(c.point, f);
    a.touched = true;
    if (b) b->apply(c.point, Vec<dim, Real>(-f)), b->touched = true;
  }

  static constexpr Real hardening = 15;
  // A contact under way that a body approaches faster than it was made for (a third body's
  // impact on a pile, a stack's shove): a new segment of the spring, from the force it has,
  // stiff enough to stop this approach within the course, with the dashpot for the same e.
  static void faster(Pair& p, Real overlap, Real approach) {
    const Real shorter = Real(M_PI) * p.course / approach / p.duration;  // T_c'/T_c
    p.base_force = std::max(p.base_force + p.normal_stiffness * (overlap - p.base_overlap), Real(0));
    p.base_overlap = overlap;
    p.duration *= shorter;
    p.normal_stiffness /= shorter * shorter, p.normal_damping /= shorter;
    p.tangential_stiffness /= shorter * shorter, p.tangential_damping /= shorter;
  }

  static bool id_before(const std::pair<int, ContactMaterial>& e, int id) { return e.first < id; }

  SoftSphereParameters parameters_;
  std::vector<std::pair<int, ContactMaterial>> materials_;  // by id
  double lowest_restitution_ = 0.9;                         // of the law and the materials
  Real h_fluid_ = 0;                                        // the fluid step being advanced
};

// The soft-sphere collision policy of dfsi::Solver.
template <int dim, class Real = double>
class SoftSphere : public SubSteppedContacts<dim, SpringDashpot<dim, Real>, Real> {
 public:
  SoftSphere() = default;
  explicit SoftSphere(const SoftSphereParameters& p)
      : SubSteppedContacts<dim, SpringDashpot<dim, Real>, Real>(SpringDashpot<dim, Real>(p)) {}
  const SoftSphereParameters& parameters() const { return this->law().parameters(); }
  void set_material(int id, const ContactMaterial& m) { this->law().set_material(id, m); }
  ContactMaterial material(int id) const { return this->law().material(id); }
};

}  // namespace dfsi::collision
