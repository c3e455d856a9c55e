#pragma once
// The soft-sphere collision law: a linear spring and dashpot along the contact normal and a
// tangential spring and dashpot capped by Coulomb friction, between bodies and between a body
// and each wall of the domain, as resolved-particle codes use it (Costa et al. 2015, Biegert et
// al. 2017). Contacts last a chosen time T_c of a few fluid steps, with the spring and dashpot
// set from the restitution coefficients so that a dry contact rebounds with exactly them:
//   k = m* (π² + ln² e) / T_c²,  η = −2 m* ln e / T_c,
// m* the effective mass of the pair along the direction (normal or tangential) at the contact
// point, set when the contact begins (and stiffened where it meets more than it was set for:
// touch()). The bodies are advanced through the fluid step in
// sub-steps of T_c / substeps with the fluid's load held, and each body receives the mean contact
// force and torque over the step (a collision policy of dfsi::Solver: collision/none.hpp).
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "dfsi/collision/cell_list.hpp"
#include "dfsi/collision/moving_body.hpp"
#include "dfsi/collision/soft_sphere_parameters.hpp"
#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/io/checkpoint.hpp"

namespace dfsi::collision {

template <int dim, class Real = double>
class SoftSphere {
 public:
  static constexpr bool active = true;
  using Particle = particles::Particle<dim, Real>;

  using Moving = MovingBody<dim, Real>;

  SoftSphere() = default;
  explicit SoftSphere(const SoftSphereParameters& p) : parameters_(p), lowest_restitution_(p.restitution) {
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

  // Phase 3 of a pass: each body's mean contact force and torque over the step from t − dt to t,
  // added to `forces` (which hold the weight and the user's forces; `loads` the fluid's), from
  // the bodies' accepted states at t − dt. The contacts are advanced once a step, with the loads
  // of its first pass held; later passes get the same forces. The coupling then converges the
  // fluid's response to the jump as it converges any other load, instead of re-running a
  // collision whose outcome flips with each pass's load.
  void add_forces(const std::vector<Particle>& bodies, const std::vector<coupling::Loads<dim, Real>>& loads,
                  const grid::Grid<dim, Real>& g, const grid::BoundaryConditions<dim, Real>& walls, Real t, Real dt,
                  std::vector<coupling::BodyForce<dim, Real>>& forces) {
    if (t != step_end_ || contact_forces_.size() != bodies.size()) {
      step_end_ = t;
      moving_.resize(bodies.size());
      for (std::size_t n = 0; n < bodies.size(); ++n) moving_[n] = Moving::start(bodies[n], loads[n], forces[n], t);
      advance(g, walls, t - dt, dt);
      touched_.clear();
      contact_forces_.resize(bodies.size());
      for (std::size_t n = 0; n < bodies.size(); ++n) {
        coupling::BodyForce<dim, Real>& f = contact_forces_[n];
        f.force = moving_[n].impulse / dt;
        f.torque = moving_[n].angular_impulse / dt;
        if (moving_[n].touched) touched_.push_back(moving_[n].id);
        f.restart = moving_[n].touched || std::binary_search(touched_before_.begin(), touched_before_.end(), moving_[n].id);
        f.displacement = moving_[n].touched
                             ? Vec<dim, Real>(moving_[n].position - bodies[n].state().position - dt * moving_[n].velocity)
                             : Vec<dim, Real>(Vec<dim, Real>::Zero());
      }
      std::sort(touched_.begin(), touched_.end());
    }
    for (std::size_t n = 0; n < bodies.size(); ++n) {
      forces[n].force += contact_forces_[n].force;
      forces[n].torque += contact_forces_[n].torque;
      forces[n].restart = contact_forces_[n].restart;
      forces[n].displacement = contact_forces_[n].displacement;
    }
  }
  // The step was accepted: the contacts it ended with are the next step's.
  void accept() {
    std::swap(history_, trial_);
    std::swap(touched_before_, touched_);
  }
  // The contacts under way between steps, visited with an archive (io/checkpoint.hpp).
  template <class Archive>
  void checkpoint(Archive& archive) {
    constexpr std::size_t fields = 12 + dim;
    std::vector<Real> flat;
    flat.reserve(history_.size() * fields);
    for (const Pair& p : history_) {
      flat.insert(flat.end(), {Real(p.a), Real(p.b), p.duration, p.normal_mass, p.normal_stiffness, p.normal_damping,
                               p.tangential_stiffness, p.tangential_damping, p.friction, p.course, p.base_force, p.base_overlap});
      for (int d = 0; d < dim; ++d) flat.push_back(p.stretch[d]);
    }
    io::checkpoint_vector(archive, "collision.contacts", flat);
    io::checkpoint_vector(archive, "collision.touched", touched_before_);
    history_.resize(flat.size() / fields);
    for (std::size_t n = 0; n < history_.size(); ++n) {
      const Real* f = &flat[n * fields];
      Pair& p = history_[n];
      p.a = int(f[0]), p.b = int(f[1]);
      p.duration = f[2], p.normal_mass = f[3], p.normal_stiffness = f[4], p.normal_damping = f[5];
      p.tangential_stiffness = f[6], p.tangential_damping = f[7], p.friction = f[8], p.course = f[9];
      p.base_force = f[10], p.base_overlap = f[11];
      for (int d = 0; d < dim; ++d) p.stretch[d] = f[12 + d];
    }
  }

  // The bodies `moving` advanced by dt from time t under their held loads and the contacts
  // alone, as a dry step (no fluid, no coupling): its contacts are kept for the next.
  void advance(std::vector<Moving>& moving, const grid::Grid<dim, Real>& g, const grid::BoundaryConditions<dim, Real>& walls,
               Real t, Real dt) {
    std::swap(moving, moving_);
    advance(g, walls, t, dt);
    std::swap(moving, moving_);
    std::swap(history_, trial_);
  }
  // The contacts under way at the end of the last accepted (or dry) step.
  std::size_t contacts() const { return history_.size(); }
  // The pairs of bodies the last step's neighbour search found close enough to meet in it.
  std::size_t candidates() const { return candidates_.size(); }

 private:
  // The spring and dashpot of one contact, fixed when it begins, and its tangential spring's
  // stretch (the pair's history: thesis 6.3.3's list of colliding pairs).
  struct Pair {
    int a = 0, b = 0;  // ids; b < 0: the wall on face −1 − b
    int touched = -1;  // the last sub-step it touched in: −1 the step before (under way), −2 never
    Real duration = 0, normal_mass = 0, normal_stiffness = 0, normal_damping = 0, tangential_stiffness = 0,
         tangential_damping = 0, friction = 0, course = 0, base_force = 0, base_overlap = 0;
    Vec<dim, Real> stretch = Vec<dim, Real>::Zero();
  };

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

  void advance(const grid::Grid<dim, Real>& g, const grid::BoundaryConditions<dim, Real>& walls, Real t0, Real dt) {
    for (Moving& m : moving_) m.impulse.setZero(), m.angular_impulse.setZero(), m.touched = false;
    const Real fastest = find_candidates(g, walls, dt);
    trial_.clear();
    if (candidates_.empty() && wall_candidates_.empty()) return;
    // each candidate's entry, taken from the contacts under way: found once a step, then used in
    // place by every sub-step, so that the cost per contact does not grow with their number
    slots_.clear();
    const auto entry = [&](int a, int b) {
      const auto it = std::lower_bound(history_.begin(), history_.end(), Pair{a, b}, before);
      slots_.push_back(it != history_.end() && it->a == a && it->b == b ? *it : Pair{a, b, -2});
    };
    for (const auto& [i, j] : candidates_) entry(moving_[std::size_t(i)].id, moving_[std::size_t(j)].id);
    for (const auto& [i, face] : wall_candidates_) entry(moving_[std::size_t(i)].id, -1 - face);
    // sub-steps a fraction of the shortest contact under way or that can begin in the step
    const Real longest = longest_contact(dt);
    Real smallest = std::numeric_limits<Real>::infinity(), pressing = 0;
    for (const Moving& m : moving_)
      if (m.moves()) {
        smallest = std::min(smallest, geometry::size(*m.shape));
        pressing = std::max(pressing, m.pressing.norm());
      }
    Real tc =
        contact_time(longest, Real(parameters_.max_overlap) * smallest, 2 * fastest, 2 * pressing, Real(lowest_restitution_));
    for (const Pair& p : history_) tc = std::min(tc, p.duration);
    const int steps = std::max(1, int(std::ceil(dt / tc * parameters_.substeps)));
    const Real h = dt / steps;
    for (int s = 0; s < steps; ++s) {
      for (Moving& m : moving_) m.contact_force.setZero(), m.contact_torque.setZero();
      std::size_t k = 0;
      for (const auto& [i, j] : candidates_) {
        Moving &a = moving_[std::size_t(i)], &b = moving_[std::size_t(j)];
        // the bounding spheres first: a pair they keep apart through the sub-step needs no more
        const Real apart = (a.position - b.position).norm() - radii_[std::size_t(i)] - radii_[std::size_t(j)] -
                           Real(parameters_.range),
                   closing = (a.velocity - b.velocity).norm() + a.angular_velocity.norm() * radii_[std::size_t(i)] +
                             b.angular_velocity.norm() * radii_[std::size_t(j)];
        Pair& p = slots_[k++];
        if (apart > closing * h) continue;
        touch(a, &b, 0, Real(0), walls, t0 + s * h, s, longest, h, p);
      }
      for (const auto& [i, face] : wall_candidates_)
        touch(moving_[std::size_t(i)], nullptr, face, face % 2 ? g.upper(face / 2) : g.lower(face / 2), walls, t0 + s * h, s,
              longest, h, slots_[k++]);
      for (Moving& m : moving_) m.move(h);
    }
    trial_.clear();
    for (const Pair& p : slots_)
      if (p.touched == steps - 1) trial_.push_back(p), trial_.back().touched = -1;
    std::sort(trial_.begin(), trial_.end(), before);
  }

  // The pairs and walls that can meet within the step: each body's bounding sphere grown by
  // twice the distance its surface can travel in the step at its speed now. Fills radii_ with
  // the bounding spheres; returns the fastest speed of a body's surface.
  Real find_candidates(const grid::Grid<dim, Real>& g, const grid::BoundaryConditions<dim, Real>& walls, Real dt) {
    centres_.resize(moving_.size());
    radii_.resize(moving_.size());
    reach_.resize(moving_.size());
    Real fastest = 0;
    for (std::size_t n = 0; n < moving_.size(); ++n) {
      centres_[n] = moving_[n].position;
      radii_[n] = moving_[n].placed().bounding_radius();
      const Real speed = moving_[n].velocity.norm() + moving_[n].angular_velocity.norm() * radii_[n];
      reach_[n] = radii_[n] + 2 * speed * dt;
      fastest = std::max(fastest, speed);
    }
    const Real margin = Real(parameters_.range) + Real(1e-3) * g.min_spacing();
    cells_.pairs(centres_, reach_, margin, candidates_);
    // fixed bodies meet each other through nothing
    candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(),
                                     [&](const std::pair<int, int>& p) {
                                       return !moving_[std::size_t(p.first)].moves() && !moving_[std::size_t(p.second)].moves();
                                     }),
                      candidates_.end());
    for (auto& [i, j] : candidates_)  // the lower id first, as the contacts under way are keyed
      if (moving_[std::size_t(i)].id > moving_[std::size_t(j)].id) std::swap(i, j);
    wall_candidates_.clear();
    for (std::size_t n = 0; n < moving_.size(); ++n) {
      if (!moving_[n].moves()) continue;
      for (int face = 0; face < 2 * dim; ++face) {
        const grid::BcKind kind = walls.kind(face / 2, face % 2);
        if (kind != grid::BcKind::MovingWall && kind != grid::BcKind::Slip) continue;  // walls only
        const Real plane = face % 2 ? g.upper(face / 2) : g.lower(face / 2);
        if (std::abs(centres_[n][face / 2] - plane) < reach_[n] + margin) wall_candidates_.emplace_back(int(n), face);
      }
    }
    return fastest;
  }

  static bool id_before(const std::pair<int, ContactMaterial>& e, int id) { return e.first < id; }
  static bool before(const Pair& p, const Pair& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; }

  // The forces of one contact over a sub-step of length h: a with b, or (b null) with the wall
  // on `face` (2 axis + side) at `plane`.
  void touch(Moving& a, Moving* b, int face, Real plane, const grid::BoundaryConditions<dim, Real>& walls, Real t, int substep,
             Real longest, Real h, Pair& p) {
    Contact<dim, Real> c = b ? contact(a.placed(), b->placed()) : wall_contact(a.placed(), face / 2, face % 2, plane);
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
    if (c.gap >= 0 && gap_end >= 0) return;
    const Real in_contact =
        c.gap < 0 && gap_end < 0 ? 1 : std::min(c.gap, gap_end) / (std::min(c.gap, gap_end) - std::max(c.gap, gap_end));
    const Real overlap = in_contact == 1 ? -c.gap : (std::max(-c.gap, Real(0)) + std::max(-gap_end, Real(0))) / 2;
    const Vec<dim, Real> slip = u - approach * c.normal;
    if (p.touched != substep - 1) p = Pair{p.a, p.b};  // a contact that ended: the next begins afresh
    p.touched = substep;
    a.touched = true;
    if (b) b->touched = true;
    if (p.normal_stiffness == 0) begin(p, a, b, c, slip, approach, longest);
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
    const Real size = std::min(geometry::size(*a.shape), b ? geometry::size(*b->shape) : geometry::size(*a.shape));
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

  SoftSphereParameters parameters_;
  std::vector<std::pair<int, ContactMaterial>> materials_;  // by id
  double lowest_restitution_ = 0.9;                         // of the law and the materials
  std::vector<Moving> moving_;
  std::vector<Pair> history_, trial_, slots_;                   // slots_: one per candidate, in their order
  std::vector<coupling::BodyForce<dim, Real>> contact_forces_;  // of the step ending at step_end_
  Real step_end_ = std::numeric_limits<Real>::quiet_NaN();
  std::vector<int> touched_, touched_before_;  // ids of the bodies touched in this step and the last, sorted
  CellList<dim, Real> cells_;
  std::vector<Vec<dim, Real>> centres_;
  std::vector<Real> radii_, reach_;
  std::vector<std::pair<int, int>> candidates_, wall_candidates_;
};

}  // namespace dfsi::collision
