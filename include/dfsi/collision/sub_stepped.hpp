#pragma once
// A collision policy of dfsi::Solver (collision/none.hpp) that advances the bodies through each
// fluid step in sub-steps short against their contacts, with the fluid's load held
// (collision/moving_body.hpp), and gives each body the mean contact force and torque over the
// step. What a contact does is the Law's: the spring–dashpot of soft_sphere.hpp, the thesis's
// simplified spring (spring_collision.hpp) or pseudo pressure (pseudo_pressure.hpp). This class
// finds the pairs and walls that can meet in a step (a cell list: cost linear in the bodies),
// keeps each contact's history from step to step (thesis 6.3.3's list of colliding pairs) and
// checkpoints it. A Law provides
//   struct Pair { int a, b, touched; … };  with Pair::fields reals, pack(out) and unpack(in);
//   Real margin(largest size, grid) const;  the gap at which contact (or its film) begins;
//   int substeps(dt, moving, fastest, history) const;
//   void touch(a, b or null, face, plane, grid, walls, t, substep, h, pair);
// touch() applies the contact's force to the bodies (MovingBody::apply) and calls
// renew(pair, substep) when they are in contact.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "dfsi/collision/cell_list.hpp"
#include "dfsi/collision/moving_body.hpp"
#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/io/checkpoint.hpp"

namespace dfsi::collision {

// A pair found in contact in sub-step `substep`: it goes on if it touched in the one before, or
// else begins afresh (its law's fields reset).
template <class Pair>
void renew(Pair& p, int substep) {
  if (p.touched != substep - 1) p = Pair{p.a, p.b};
  p.touched = substep;
}

template <int dim, class Law, class Real = double>
class SubSteppedContacts {
 public:
  static constexpr bool active = true;
  using Particle = particles::Particle<dim, Real>;
  using Moving = MovingBody<dim, Real>;
  using Pair = typename Law::Pair;

  SubSteppedContacts() = default;
  explicit SubSteppedContacts(const Law& law) : law_(law) {}
  Law& law() { return law_; }
  const Law& law() const { return law_; }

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
      for (std::size_t n = 0; n < bodies.size(); ++n) moving_[n] = Moving::start(bodies[n], loads[n], forces[n], t, dt);
      advance(g, walls, t - dt, dt);
      touched_.clear();
      contact_forces_.resize(bodies.size());
      for (std::size_t n = 0; n < bodies.size(); ++n) {
        coupling::BodyForce<dim, Real>& f = contact_forces_[n];
        f.force = moving_[n].impulse / dt;
        f.torque = moving_[n].angular_impulse / dt;
        if (moving_[n].touched) touched_.push_back(moving_[n].id);
        f.restart = moving_[n].touched || std::binary_search(touched_before_.begin(), touched_before_.end(), moving_[n].id);
        // a restarted body's BDF1 step ends where the sub-steps do, touched in this step or not
        f.displacement = f.restart ? Vec<dim, Real>(moving_[n].position - bodies[n].state().position - dt * moving_[n].velocity)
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
    constexpr std::size_t fields = 2 + Pair::fields;
    std::vector<Real> flat;
    flat.reserve(history_.size() * fields);
    for (const Pair& p : history_) {
      flat.insert(flat.end(), {Real(p.a), Real(p.b)});
      p.pack(flat);
    }
    io::checkpoint_vector(archive, "collision.contacts", flat);
    io::checkpoint_vector(archive, "collision.touched", touched_before_);
    history_.resize(flat.size() / fields);
    for (std::size_t n = 0; n < history_.size(); ++n) {
      const Real* f = &flat[n * fields];
      history_[n] = Pair{int(f[0]), int(f[1]), -1};
      history_[n].unpack(f + 2);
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
    const int steps = law_.substeps(dt, moving_, fastest, history_);
    const Real h = dt / steps;
    for (int s = 0; s < steps; ++s) {
      for (Moving& m : moving_) m.contact_force.setZero(), m.contact_torque.setZero();
      std::size_t k = 0;
      for (const auto& [i, j] : candidates_) {
        Moving &a = moving_[std::size_t(i)], &b = moving_[std::size_t(j)];
        // the bounding spheres first: a pair they keep apart through the sub-step needs no more
        const Real apart = (a.position - b.position).norm() - radii_[std::size_t(i)] - radii_[std::size_t(j)] - margin_,
                   closing = (a.velocity - b.velocity).norm() + a.angular_velocity.norm() * radii_[std::size_t(i)] +
                             b.angular_velocity.norm() * radii_[std::size_t(j)];
        Pair& p = slots_[k++];
        if (apart > closing * h) continue;
        law_.touch(a, &b, 0, Real(0), g, walls, t0 + s * h, s, h, p);
      }
      for (const auto& [i, face] : wall_candidates_)
        law_.touch(moving_[std::size_t(i)], nullptr, face, face % 2 ? g.upper(face / 2) : g.lower(face / 2), g, walls, t0 + s * h,
                   s, h, slots_[k++]);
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
    Real fastest = 0, largest = 0;
    for (std::size_t n = 0; n < moving_.size(); ++n) {
      centres_[n] = moving_[n].position;
      radii_[n] = moving_[n].placed().bounding_radius();
      const Real speed = moving_[n].velocity.norm() + moving_[n].angular_velocity.norm() * radii_[n];
      reach_[n] = radii_[n] + 2 * speed * dt;
      fastest = std::max(fastest, speed);
      largest = std::max(largest, Real(geometry::size(*moving_[n].shape)));
    }
    margin_ = law_.margin(largest, g);
    const Real margin = margin_ + Real(1e-3) * g.min_spacing();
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
        if (!walls.wall(face / 2, face % 2)) continue;
        const Real plane = face % 2 ? g.upper(face / 2) : g.lower(face / 2);
        if (std::abs(centres_[n][face / 2] - plane) < reach_[n] + margin) wall_candidates_.emplace_back(int(n), face);
      }
    }
    return fastest;
  }

  static bool before(const Pair& p, const Pair& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; }

  Law law_;
  std::vector<Moving> moving_;
  std::vector<Pair> history_, trial_, slots_;                   // slots_: one per candidate, in their order
  std::vector<coupling::BodyForce<dim, Real>> contact_forces_;  // of the step ending at step_end_
  Real step_end_ = std::numeric_limits<Real>::quiet_NaN();
  std::vector<int> touched_, touched_before_;  // ids of the bodies touched in this step and the last, sorted
  CellList<dim, Real> cells_;
  std::vector<Vec<dim, Real>> centres_;
  std::vector<Real> radii_, reach_;
  Real margin_ = 0;
  std::vector<std::pair<int, int>> candidates_, wall_candidates_;
};

}  // namespace dfsi::collision
