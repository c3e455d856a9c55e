#pragma once
// The sharp-interface method (thesis section 3.1.4) as an embedded boundary of the flow solver:
// the bodies' level sets classify the nodes (Table 3-1); each ghost, hybrid and fresh node gets
// a least-squares extrapolation from the fluid nodes around its closest interface point, for
// the velocity (Dirichlet: the body's velocity there) and for the pressure (Neumann, (3-11)). In the
// momentum and pressure-increment solves the row of such a node is
//   (1 − α_H) · (the grid's row) + α_H · S (u − Σ w_j u_j − w_b g)            (3-26)
// with S a diagonal scale (Options::hybrid_cells_a_step), so ghost and fresh nodes (α_H = 1)
// carry the extrapolation alone and hybrid nodes blend the two. Solid nodes keep the grid's rows
// (no fluid row reaches them; identity rows there doubled the solver's iterations), and after
// each projection they are given the body's rigid velocity: left to itself, the field inside a
// moving body, driven by the ghost values and its own convection, grew without bound
// (measured: the settling disk at d/Δx = 16, |u| 7e18 inside after 54 steps, which then swamped
// the solver's tolerance). A node that leaves the body then starts from the rigid motion. The systems are solved exactly
// by the capacitance matrix of the replaced rows on the grid's own solver (FFT by default). Its
// columns come from the FFT's Green's function (linalg/green.hpp), without a solve; on another
// backend they are solved for and kept for moving bodies (linalg/capacitance.hpp), and BiCGSTAB
// preconditioned with the grid's solver takes over where they would not fit.
//
// Only the cells of each body's box, widened by the hybrid band and the cloud radius, are
// visited (DESIGN decision 5).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dfsi/flow/fractional_step.hpp"
#include "dfsi/linalg/bicgstab.hpp"
#include "dfsi/linalg/capacitance.hpp"
#include "dfsi/linalg/green.hpp"
#include "dfsi/particles/particle.hpp"
#include "dfsi/sim/least_squares.hpp"
#include "dfsi/sim/level_set.hpp"
#include "dfsi/sim/nodes.hpp"

namespace dfsi::sim {

// How the pressure is extended into the ghost nodes for the pressure gradient of the fluid nodes
// next to a body, and read at the wall for its loads (the same fit, so that the loads read the
// condition the flow was solved with). WallMomentum is the thesis's condition (3-11), the normal
// momentum balance at the wall, ∂p/∂n = −a·n + ν ∇²u·n (a the wall's acceleration, ∇²u from the
// quadratic Dirichlet fit of the velocity), imposed on pⁿ since the increment has ∂φ/∂n = 0;
// Neumann drops the viscous term. Extrapolated is the plain least-squares fit of the fluid values,
// with no condition. ByMotion (the default) takes Extrapolated for fixed bodies and WallMomentum
// for the others, from these measurements:
// - a moving body blows up with Extrapolated: the Galilean check (examples/04-cylinder/
//   moving_frame.hpp) from 0.35 cells crossed a step at D/Δx 16 and from 0.25 at D/Δx 32; with
//   WallMomentum it runs, and the moving and fixed drags agree within 0.06 in the mean (C_D ≈ 1.5);
// - on a fixed sphere (Re 50, D/Δx 8) both Neumann conditions lose the recirculation behind it
//   (C_D 1.409 and 1.385), where Extrapolated has a bubble of 0.34 D, like SPM (C_D 1.700);
// - on the fixed cylinder at Re 20 all converge to SPM's limit (about 2.20 in that domain):
//   C_D 2.164, 2.230, 2.218 (Extrapolated) and 2.068, 2.158, 2.191 (WallMomentum) at D/Δx 8,
//   12, 16.
enum class PressureGhost { ByMotion, Extrapolated, Neumann, WallMomentum };

inline const char* name(PressureGhost g) {
  switch (g) {
    case PressureGhost::ByMotion: return "by-motion";
    case PressureGhost::Extrapolated: return "extrapolated";
    case PressureGhost::Neumann: return "neumann";
    case PressureGhost::WallMomentum: return "wall-momentum";
  }
  return "?";
}
inline PressureGhost parse_pressure_ghost(const std::string& text) {
  for (PressureGhost g : {PressureGhost::ByMotion, PressureGhost::Extrapolated, PressureGhost::Neumann, PressureGhost::WallMomentum})
    if (text == name(g)) return g;
  fail("sim: the pressure ghost is by-motion, extrapolated, neumann or wall-momentum, not '{}'", text);
}

template <int dim, class Real = double>
class GhostFluid final : public flow::EmbeddedBoundary<dim, Real> {
 public:
  using Particle = particles::Particle<dim, Real>;
  using Point = Vec<dim, Real>;
  using Precondition = typename flow::EmbeddedBoundary<dim, Real>::Precondition;

  struct Options {
    bool hybridised = true;              // false: fresh nodes alone get the ghost treatment
    // The strength S of a hybrid row's blend (3-26),
    //   (1 − α_H) (grid row) + α_H S (u − Σ w_j u_j − w_b g).
    // The thesis and Luo et al. take S = D, the grid row's whole diagonal, so that each step moves
    // the node's value a fraction α_H of the way to its extrapolation. D holds the time
    // derivative's a = 3/(2Δt), so that is a relaxation whose rate grows as 1/Δt: as the step
    // shrinks the hybrid band becomes extrapolated and the answer moves with the step (measured
    // in the Galilean check's box, examples/04-cylinder/moving_frame.hpp, at D/Δx 8, Re 100: the
    // fixed cylinder's C_D at t = 2 is 1.571 at 0.1 cells a step and 2.039 at 0.025; the settling
    // sphere, examples/10-settling-sphere, falls at 1.226, 1.001, 0.825 at CFL 0.2, 0.1, 0.05).
    // Here S = the spatial operator's diagonal + min(a, r), with r = 3/(2Δt_H) the a of the step
    // Δt_H = C_H Δx / V in which the body (fastest wall speed V) crosses C_H cells: the thesis's
    // blend where the step is longer, a blend of fixed strength where it is shorter, so that the
    // answer converges as Δt → 0, at first order (the settling sphere: 1.2578, 1.1606, 1.1194 at
    // CFL 0.2, 0.1, 0.05). This is C_H: 0 is the thesis's blend, infinity the spatial diagonal
    // alone (also a fixed body's, whatever C_H > 0). ¼ is where the thesis's blend had its
    // smallest spurious force in that check (D/Δx 16: RMS 0.083, against 0.12–0.21 at 0.05, 0.1
    // and 0.5 cells a step).
    Real hybrid_cells_a_step = Real(0.25);
    PressureGhost pressure_ghost = PressureGhost::ByMotion;
    ExtrapolationOptions extrapolation;  // basis degree and cloud radius
    Real tolerance = Real(1e-8);         // of the BiCGSTAB solves, relative to the right-hand side
    int max_iterations = 500;
    // The replaced rows are solved exactly by the capacitance matrix (linalg/capacitance.hpp)
    // instead of BiCGSTAB, up to this many (its dense matrix has their square of entries); 0
    // always iterates. Moving bodies keep the columns of their rows, up to this many bytes per
    // operator, so that a step solves only for the rows new to it; rows whose columns do not
    // fit iterate.
    std::size_t direct_max_rows = 4000;
    std::size_t direct_max_bytes = std::size_t(512) << 20;
    // With the FFT backend, the columns are images of its Green's function, tabulated once per
    // operator (linalg/green.hpp): a row new to a moving body costs no solve, and no columns are
    // kept. false solves for them as other backends do (kept for the comparison).
    bool green_columns = true;
  };

  // A node whose row is replaced: ghost, hybrid or fresh.
  struct Row {
    std::array<int, 3> cell{0, 0, 0};
    std::ptrdiff_t index = 0;  // in the solvers' cell order
    Node kind = Node::Ghost;
    Real alpha = 1;  // α_H
    int body = 0;
    SurfacePoint<dim, Real> surface;
    Point wall_velocity = Point::Zero();  // the body's velocity at the closest interface point
    Real wall_pressure_gradient = 0;      // ∂p/∂n there: −a·n, a the wall's acceleration (per unit density)
    std::size_t begin = 0, end = 0;      // its cloud in cloud_ and the weights
    Real dirichlet_boundary = 0, neumann_boundary = 0;  // w_b of each condition
    Real laplacian_boundary = 0;  // w_b of ∇²u of the Dirichlet fit (the wall's viscous term)
    PressureGhost pressure = PressureGhost::WallMomentum;  // the condition of its body
  };

  using Angular = geometry::AngularVector<dim, Real>;
  // The loads on one body, its pressure and viscous parts apart (Figures 3-8/3-9); the torque is
  // about the body's centre.
  struct SurfaceLoads {
    Point pressure_force = Point::Zero(), viscous_force = Point::Zero();
    Angular pressure_torque = Angular::Zero(), viscous_torque = Angular::Zero();
    Point force() const { return pressure_force + viscous_force; }
    Angular torque() const { return pressure_torque + viscous_torque; }
  };

  GhostFluid(const grid::Grid<dim, Real>& g, const Options& options = {})
      : grid_(g), options_(options), least_squares_(options.extrapolation, g.min_spacing()) {
    if (!(options.hybrid_cells_a_step >= 0))
      fail("sim: the hybrid blend's cells a step C_H is 0 (the thesis's blend), positive or infinite, not {}",
           options.hybrid_cells_a_step);
    const std::ptrdiff_t n = g.box().count();
    level_.assign(std::size_t(n), far());
    previous_.assign(std::size_t(n), far());
    owner_.assign(std::size_t(n), -1);
    node_.assign(std::size_t(n), Node::Fluid);
  }

  // Classifies the nodes for the bodies at their trial states and builds the rows; call it
  // whenever the bodies have moved, with the step dt over which their velocities changed from
  // the accepted state (0: steady motion). The placement is kept for the loads
  // and for update_wall(), which changes the walls' velocities without moving them.
  void update(const std::vector<Particle>& bodies, Real dt = 0) {
    dt_ = dt;
    placement_.clear();
    for (const Particle& p : bodies) placement_.push_back(p.body().trial());
    for (const Box<dim>& box : boxes_)
      for_each_cell(box, [&](int i, int j, int k) {
        const std::size_t m = std::size_t(linear(i, j, k));
        level_[m] = far();
        owner_[m] = -1;
        node_[m] = Node::Fluid;
      });
    boxes_.clear();
    spread_ready_ = false;
    ++placement_version_;
    rows_.clear();
    solid_.clear();
    cloud_.clear();
    dirichlet_.clear();
    neumann_.clear();
    laplacian_.clear();
    plain_.clear();
    const Real h = grid_.min_spacing();
    const Real band = std::max(threshold(), least_squares_.radius()) + 2 * h;  // the rows' clouds and the loads' band
    moving_ = false;
    crossing_rate_.clear();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Particle& p = bodies[b];
      const auto& s = placement_[b];
      moving_ = moving_ || p.motion() != particles::Motion::Fixed;
      // held with the placement: the rows, and the kept solvers built for them, must not change
      // between sub-iterations
      const Real wall_speed = s.velocity.norm() + s.angular_velocity.norm() * p.world_half_extent().norm();
      const Real C = options_.hybrid_cells_a_step;
      crossing_rate_.push_back(C == 0 ? std::numeric_limits<Real>::infinity()
                                      : p.motion() == particles::Motion::Fixed ? Real(0) : Real(1.5) * wall_speed / (C * h));
      boxes_.push_back(grid::cells_near(grid_, s.position, p.world_half_extent(), band));
      int contact = -1;  // a body this one touches
      std::array<int, 3> contact_cell{};
      bool overlap = false;
      std::visit(
          [&](const auto& shape) {
            for_each_cell(boxes_.back(), [&](int i, int j, int k) {
              const std::size_t m = std::size_t(linear(i, j, k));
              const Real psi = level(shape, s, grid_.cell_centre(i, j, k));
              // touching bodies (section 4.2.2): a node within a cell of two surfaces has no
              // fluid between them to extrapolate from
              if (psi < h && level_[m] < h && owner_[m] >= 0 && owner_[m] != int(b)) {
                if (contact < 0) contact = owner_[m], contact_cell = {i, j, k};
                overlap = overlap || (psi <= 0 && level_[m] <= 0);
              }
              if (psi < level_[m]) {
                level_[m] = psi;
                owner_[m] = int(b);
              }
            });
          },
          p.shape());
      if (contact >= 0)
        fail("sim: bodies {} and {} are {} near cell ({}, {}, {}); a sharp interface needs at least two cells of "
             "fluid between bodies (section 4.2.2): use SPM, or a collision law that keeps them apart",
             bodies[std::size_t(contact)].id(), p.id(), overlap ? "overlapping" : "touching", contact_cell[0],
             contact_cell[1], contact_cell[2]);
    }
    if (!have_previous_) previous_ = level_;
    for (const Box<dim>& box : boxes_)
      for_each_cell(box, [&](int i, int j, int k) {
        const std::size_t m = std::size_t(linear(i, j, k));
        node_[m] = classify(level_[m], previous_[m], fluid_neighbour(i, j, k), threshold());
      });
    for (std::size_t b = 0; b < bodies.size(); ++b)
      std::visit([&](const auto& shape) { build_rows(int(b), bodies[b], shape, boxes_[b], dt); }, bodies[b].shape());
  }

  // The walls' velocities (and accelerations) from the bodies' trial states, at the placement of
  // the last update: the boundary data of a sub-iteration whose geometry is held.
  void update_wall(const std::vector<Particle>& bodies, Real dt) {
    dt_ = dt;
    for (Row& r : rows_) set_wall(r, bodies[std::size_t(r.body)], dt);
    for (Solid& n : solid_) n.velocity = bodies[std::size_t(n.body)].trial_velocity_at(grid_.cell_centre(n.cell[0], n.cell[1], n.cell[2]));
  }

  // The levels of the accepted step: nodes in the bodies now and in the fluid after the next
  // update are fresh.
  void accept() {
    previous_ = level_;
    have_previous_ = true;
  }

  // The state between steps, visited with an archive (io/checkpoint.hpp): the accepted levels,
  // against which the next update tells fresh nodes. Rows and solvers are rebuilt by update().
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix) {
    archive.value(prefix + "have_previous", have_previous_);
    archive.array(prefix + "previous_level", previous_.data(), previous_.size());
  }

  // The tractions −p n + μ (∇u + ∇uᵀ) n integrated over each body's surface (bodies as in the
  // last update; u and p with their ghost values). The surface integral is a sum over the
  // cells of the band |ψ| < 2h, each weighted by the cosine delta δ(ψ) h^d and the ratio of
  // surface elements (level_set.hpp), and evaluated at the cell's closest surface point: the
  // wall velocity gradient from the Dirichlet fit of the fluid nodes around it, the wall
  // pressure from their fit under the pressure ghost's condition.
  std::vector<SurfaceLoads> surface_loads(const std::vector<Particle>& bodies, const grid::VectorField<dim, Real>& u,
                                          const grid::Field<dim, Real>& p, Real viscosity, Real density = 1) {
    std::vector<SurfaceLoads> loads(bodies.size());
    const Real h = grid_.min_spacing(), width = 2 * h, mu = density * viscosity;
    for (std::size_t b = 0; b < bodies.size(); ++b)
      std::visit(
          [&](const auto& shape) {
            const Particle& body = bodies[b];
            const auto& s = placement_[b];
            for_each_cell(boxes_[b], [&](int i, int j, int k) {
              const std::size_t m = std::size_t(linear(i, j, k));
              if (owner_[m] != int(b) || !(std::abs(level_[m]) < width)) return;
              const Real delta = (1 + std::cos(Real(M_PI) * level_[m] / width)) / (2 * width);
              const auto wall = surface_point(shape, s, grid_.cell_centre(i, j, k), h);
              gather_cloud(wall.point, -1);
              least_squares_.gradient_weights(wall, Condition::Dirichlet, points_, gradient_weights_, gradient_boundary_);
              const Point v = body.trial_velocity_at(wall.point);
              // the wall pressure from the fit the pressure ghost uses, so that the loads read the
              // condition the flow was solved with (the plain fit on a Neumann-ghosted field gave
              // C_D 2.303, 2.306, 2.276 at D/Δx 8, 12, 16 on the cylinder at Re 20, where this gives
              // 2.068, 2.158, 2.191, towards SPM's extrapolated 2.20)
              Real p_wall = 0;
              const PressureGhost condition = pressure_ghost(body);
              if (condition == PressureGhost::Extrapolated) {
                least_squares_.weights(wall.point, wall, Condition::None, points_, weights_);
                p_wall = sum(weights_, p);
              } else {
                const Real laplacian_boundary = least_squares_.laplacian_weights(weights_);  // of the Dirichlet fit above
                const Real dp_dn = pressure_condition(condition, -wall_acceleration(body, wall.point, dt_).dot(wall.normal), wall.normal, v,
                                                      cells_.data(), weights_.data(), cells_.size(), laplacian_boundary, u, viscosity);
                p_wall = least_squares_.weights(wall.point, wall, Condition::Neumann, points_, weights_) * dp_dn + sum(weights_, p);
              }
              p_wall *= density;
              Eigen::Matrix<Real, dim, dim> G;  // G(c, d) = ∂u_c/∂x_d at the wall
              for (int c = 0; c < dim; ++c)
                for (int d = 0; d < dim; ++d)
                  G(c, d) = gradient_boundary_[std::size_t(d)] * v[c] + sum(gradient_weights_[std::size_t(d)], u[c]);
              const Real area = delta * grid_.cell_volume() * surface_element_ratio(shape, s, grid_.cell_centre(i, j, k), h);
              const Point pressure = -p_wall * wall.normal * area;
              const Point viscous = mu * (G + G.transpose()) * wall.normal * area;
              const Point r = wall.point - s.position;
              loads[b].pressure_force += pressure;
              loads[b].viscous_force += viscous;
              loads[b].pressure_torque += geometry::moment(r, pressure);
              loads[b].viscous_torque += geometry::moment(r, viscous);
            });
          },
          bodies[b].shape());
    return loads;
  }

  Node node(int i, int j, int k = 0) const { return node_[std::size_t(linear(i, j, k))]; }
  const std::vector<Row>& rows() const { return rows_; }
  Real threshold() const { return hybrid_threshold(options_.hybridised, grid_.min_spacing()); }
  const Options& options() const { return options_; }
  int last_iterations() const { return iterations_; }
  // The defect of the last singular solve spread over the fluid nodes (see solve()), as a
  // uniform source in units of the right-hand side: 0 when the system was consistent.
  Real last_defect() const { return defect_; }

  void set_fft_preconditioner(bool fft) override { fft_preconditioner_ = fft; }

  int solve_momentum(int comp, const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x,
                     const Precondition& precondition) override {
    return solve(op, rhs, x, precondition, [&](const Row& r) { return r.dirichlet_boundary * r.wall_velocity[comp]; },
                 dirichlet_, "momentum");
  }
  int solve_increment(const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x,
                      const Precondition& precondition) override {
    return solve(op, rhs, x, precondition, [](const Row&) { return Real(0); }, neumann_, "pressure increment");  // ∂φ/∂n = 0
  }

  // Ghost velocities from the fluid by the Dirichlet extrapolation: the values the stencils of
  // the fluid nodes next to the body read; solid nodes get the rigid motion.
  void extend_velocity(grid::VectorField<dim, Real>& u) const override {
    for (const Row& r : rows_)
      if (r.kind == Node::Ghost)
        for (int c = 0; c < dim; ++c) u[c](r.cell[0], r.cell[1], r.cell[2]) = extrapolate(u[c], r, dirichlet_, r.dirichlet_boundary * r.wall_velocity[c]);
    for (const Solid& n : solid_)
      for (int c = 0; c < dim; ++c) u[c](n.cell[0], n.cell[1], n.cell[2]) = n.velocity[c];
  }
  // Ghost pressures by the Neumann extrapolation with the condition of Options::pressure_ghost,
  // or by the plain one.
  void extend_pressure(grid::Field<dim, Real>& p, const grid::VectorField<dim, Real>& u, Real viscosity) const override {
    for (const Row& r : rows_) {
      if (r.kind != Node::Ghost) continue;
      Real& ghost = p(r.cell[0], r.cell[1], r.cell[2]);
      if (r.pressure == PressureGhost::Extrapolated) {
        ghost = extrapolate(p, r, plain_, Real(0));
        continue;
      }
      const Real dp_dn = pressure_condition(r.pressure, r.wall_pressure_gradient, r.surface.normal, r.wall_velocity, cloud_.data() + r.begin,
                                            laplacian_.data() + r.begin, r.end - r.begin, r.laplacian_boundary, u, viscosity);
      ghost = extrapolate(p, r, neumann_, r.neumann_boundary * dp_dn);
    }
  }

 private:
  struct Direct;  // a capacitance solver and its columns, per operator (below)

  static constexpr Real far() { return std::numeric_limits<Real>::max(); }

  std::ptrdiff_t linear(int i, int j, int k) const { return grid_.box().index(i, j, dim == 3 ? k : 0); }
  bool inside_grid(int i, int j, int k) const {
    const int idx[3] = {i, j, k};
    for (int d = 0; d < dim; ++d)
      if (idx[d] < 0 || idx[d] >= grid_.cells(d)) return false;
    return true;
  }
  bool fluid_neighbour(int i, int j, int k) const {
    for (int d = 0; d < dim; ++d)
      for (int s : {-1, 1}) {
        int n[3] = {i, j, k};
        n[d] += s;
        if (inside_grid(n[0], n[1], n[2]) && level_[std::size_t(linear(n[0], n[1], n[2]))] > 0) return true;
      }
    return false;
  }

  // The rigid acceleration at a wall point: the change of V and ω over dt (if given) and the
  // centripetal ω × (ω × r).
  static Point wall_acceleration(const Particle& p, const Point& x, Real dt) {
    const auto& trial = p.body().trial();
    const auto w = trial.orientation.to_world(trial.angular_velocity);
    const Point r = x - trial.position;
    Point a = geometry::cross(w, Point(geometry::cross(w, r)));
    if (dt > 0) {
      const auto& now = p.state();
      a += (trial.velocity - now.velocity) / dt +
           geometry::cross(decltype(w)((w - now.orientation.to_world(now.angular_velocity)) / dt), r);
    }
    return a;
  }

  // The pressure ghost of a body: Options::pressure_ghost, or by its motion for ByMotion.
  PressureGhost pressure_ghost(const Particle& p) const {
    if (options_.pressure_ghost != PressureGhost::ByMotion) return options_.pressure_ghost;
    return p.motion() == particles::Motion::Fixed ? PressureGhost::Extrapolated : PressureGhost::WallMomentum;
  }

  // ∂p/∂n at a wall point under the pressure ghost's condition: −a·n, plus ν ∇²u·n for
  // WallMomentum (3-11), ∇²u of the Dirichlet fit with cloud weights w over n cells and wall
  // weight w_b.
  Real pressure_condition(PressureGhost condition, Real minus_a_n, const Point& normal, const Point& wall_velocity,
                          const std::ptrdiff_t* cells, const Real* w, std::size_t n, Real w_b,
                          const grid::VectorField<dim, Real>& u, Real viscosity) const {
    Real dp_dn = minus_a_n;
    if (condition == PressureGhost::WallMomentum)
      for (int c = 0; c < dim; ++c) dp_dn += viscosity * normal[c] * (w_b * wall_velocity[c] + weighted(cells, w, n, u[c]));
    return dp_dn;
  }

  // The fluid-side nodes within the cloud radius of a surface point, but the node `self`, into
  // cells_ (solver order) and points_.
  void gather_cloud(const Point& at, std::ptrdiff_t self) {
    const Real R = least_squares_.radius();
    cells_.clear();
    points_.clear();
    for_each_cell(grid::cells_near(grid_, at, Point(Point::Zero()), R), [&](int a, int c, int e) {
      const std::ptrdiff_t q = linear(a, c, e);
      const Point y = grid_.cell_centre(a, c, e);
      if (q == self || !(level_[std::size_t(q)] > 0) || (y - at).norm() >= R) return;
      cells_.push_back(q);
      points_.push_back(y);
    });
  }
  // Σ w_j f_j over n cloud nodes (solver order), on a field with ghost layers.
  Real weighted(const std::ptrdiff_t* cells, const Real* w, std::size_t n, const grid::Field<dim, Real>& f) const {
    Real v = 0;
    for (std::size_t q = 0; q < n; ++q) {
      const auto c = grid_.box().cell(cells[q]);
      v += w[q] * f(c[0], c[1], c[2]);
    }
    return v;
  }
  // ... over the last gathered cloud.
  Real sum(const std::vector<Real>& w, const grid::Field<dim, Real>& f) const {
    return weighted(cells_.data(), w.data(), cells_.size(), f);
  }

  static void set_wall(Row& r, const Particle& p, Real dt) {
    r.wall_velocity = p.trial_velocity_at(r.surface.point);
    r.wall_pressure_gradient = -wall_acceleration(p, r.surface.point, dt).dot(r.surface.normal);
  }

  template <class Shape>
  void build_rows(int b, const Particle& p, const Shape& shape, const Box<dim>& box, Real dt) {
    const Real h = grid_.min_spacing();
    const auto& s = placement_[std::size_t(b)];
    for_each_cell(box, [&](int i, int j, int k) {
      const std::ptrdiff_t m = linear(i, j, k);
      const Node kind = node_[std::size_t(m)];
      if (owner_[std::size_t(m)] != b) return;  // each node has one owner, so one row
      if (kind == Node::Fluid) return;
      const Point x = grid_.cell_centre(i, j, k);
      if (kind == Node::Solid) {
        solid_.push_back({{i, j, k}, b, p.trial_velocity_at(x)});
        return;
      }
      Row r;
      r.cell = {i, j, k};
      r.index = m;
      r.kind = kind;
      r.alpha = blending(kind, level_[std::size_t(m)], threshold());
      r.body = b;
      r.surface = surface_point(shape, s, x, h);
      set_wall(r, p, dt);
      r.begin = cloud_.size();
      gather_cloud(r.surface.point, m);
      cloud_.insert(cloud_.end(), cells_.begin(), cells_.end());
      r.end = cloud_.size();
      r.dirichlet_boundary = least_squares_.weights(x, r.surface, Condition::Dirichlet, points_, weights_);
      dirichlet_.insert(dirichlet_.end(), weights_.begin(), weights_.end());
      r.pressure = pressure_ghost(p);
      if (r.pressure == PressureGhost::WallMomentum) {
        r.laplacian_boundary = least_squares_.laplacian_weights(weights_);
        laplacian_.insert(laplacian_.end(), weights_.begin(), weights_.end());
      }
      laplacian_.resize(cloud_.size(), Real(0));  // zeros where unused: the weight arrays share the cloud's offsets
      r.neumann_boundary = least_squares_.weights(x, r.surface, Condition::Neumann, points_, weights_);
      neumann_.insert(neumann_.end(), weights_.begin(), weights_.end());
      if (r.pressure == PressureGhost::Extrapolated) {
        least_squares_.weights(x, r.surface, Condition::None, points_, weights_);
        plain_.insert(plain_.end(), weights_.begin(), weights_.end());
      }
      plain_.resize(cloud_.size(), Real(0));
      rows_.push_back(r);
    });
  }

  // ... over a row's cloud, plus its boundary term.
  Real extrapolate(const grid::Field<dim, Real>& f, const Row& r, const std::vector<Real>& w, Real boundary) const {
    return boundary + weighted(cloud_.data() + r.begin, w.data() + r.begin, r.end - r.begin, f);
  }

  // A replaced row's weights: c (1 − α_H) on the grid's row and c α_H S on the extrapolation
  // (Options::hybrid_cells_a_step). Ghost and fresh rows (α_H = 1) are the extrapolation alone
  // with S the grid row's diagonal D. The factor c = D / ((1 − α_H) D + α_H S), which leaves
  // the solution alone, gives every row the grid's diagonal, so that the grid's solver stays a
  // good preconditioner where the bounded S is far below D (measured: the heavy disk of
  // examples/09 at d/Δx 16 took 85.7 s without it and 24.0 s with it, the same answer).
  struct RowScale {
    Real diagonal = 0, spatial = 0;
    const std::vector<Real>* crossing_rate = nullptr;  // r per body
    RowScale(const linalg::GridOperator<dim, Real>& op, const std::vector<Real>& rates) : crossing_rate(&rates) {
      for (int d = 0; d < dim; ++d) spatial += 2 * op.laplacian / (op.spacing[d] * op.spacing[d]);
      diagonal = op.diagonal + spatial;
    }
    Real strength(const Row& r) const {  // S
      if (r.alpha == 1) return diagonal;
      return spatial + std::min(diagonal - spatial, (*crossing_rate)[std::size_t(r.body)]);
    }
    struct Weights {
      Real grid, extrapolation;
    };
    Weights weights(const Row& r) const {
      const Real S = strength(r), c = diagonal / ((1 - r.alpha) * diagonal + r.alpha * S);
      return {c * (1 - r.alpha), c * r.alpha * S};
    }
  };

  // The grid's operator with the replaced rows, by BiCGSTAB preconditioned with its solver.
  //
  // A singular operator (every face Neumann or periodic: the pressure increment in a closed box
  // or with a convective outflow) has a constant null vector, and a right-hand side it can
  // satisfy only if it is orthogonal to the left null vector, which the replaced rows make
  // differ from the constant one: the fluxes the extrapolations give through the walls leave a
  // small defect. Pinning a node (its row φ_p = 0) makes the operator invertible but puts the
  // whole defect on that node: a point source in a corner (measured: |u| = 412 cm/s there for
  // a disk falling at 9 cm/s, and sub-iterations that blew up). Instead, the defect is spread
  // evenly over the fluid nodes: with x_b the pinned solution for b and x_s for a unit source
  // s on the fluid nodes (solved once a placement), x = x_b − c x_s with c chosen so that row p
  // holds too solves A x = b − c s exactly, the consistent system nearest b.
  template <class Boundary>
  int solve(const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x, const Precondition& precondition,
            Boundary&& boundary_term, const std::vector<Real>& w, const char* what) {
    const RowScale scale(op, crossing_rate_);
    const Real D = scale.diagonal;
    for (const Row& r : rows_) {
      const auto [grid_weight, extrapolation_weight] = scale.weights(r);
      rhs[r.index] = grid_weight * rhs[r.index] + extrapolation_weight * boundary_term(r);
    }
    const std::ptrdiff_t n = op.size();
    std::ptrdiff_t pinned = -1;
    if (op.singular()) {  // a fluid node next to a body: pinned in a far corner, fresh-only rows do not converge
      for (std::size_t q = 0; q < cloud_.size() && pinned < 0; ++q)
        if (node_[std::size_t(cloud_[q])] == Node::Fluid) pinned = cloud_[q];
      for (std::ptrdiff_t m = 0; m < n && pinned < 0; ++m)
        if (node_[std::size_t(m)] == Node::Fluid) pinned = m;
    }
    auto replaced = [&](const Real* in, Real* out) {  // the operator with the SIM rows
      linalg::apply(op, static_cast<const Real*>(nullptr), in, out);
      for (const Row& r : rows_) {
        Real extrapolation = in[r.index];
        for (std::size_t q = r.begin; q < r.end; ++q) extrapolation -= w[q] * in[cloud_[q]];
        const auto [grid_weight, extrapolation_weight] = scale.weights(r);
        out[r.index] = grid_weight * out[r.index] + extrapolation_weight * extrapolation;
      }
    };
    auto apply = [&](const Real* in, Real* out) {
      replaced(in, out);
      if (pinned >= 0) out[pinned] = D * in[pinned];
    };
    // A singular grid solver returns the zero-mean solution; adding the mean back keeps the
    // preconditioner invertible, which right preconditioning needs to reach any solution.
    auto invertible = [&](const Real* in, Real* out) {
      precondition(in, out);
      if (pinned < 0) return;
      Real mean = 0;
      for (std::ptrdiff_t m = 0; m < n; ++m) mean += in[m];
      mean /= Real(n) * D;
      for (std::ptrdiff_t m = 0; m < n; ++m) out[m] += mean;
    };
    // the row-p defect b_p − (A x)_p of a pinned solution
    auto defect = [&](Real b_p, const Real* solution) {
      work_.resize(std::size_t(n));
      replaced(solution, work_.data());
      return b_p - work_[std::size_t(pinned)];
    };
    Direct* entry = nullptr;
    linalg::Capacitance<Real>* direct = capacitance(op, w, scale, pinned, invertible, entry);
    auto solve_system = [&](const Real* b, Real* solution) {
      if (!direct) {
        const int iterations = krylov_.solve(n, apply, invertible, b, solution, options_.tolerance, options_.max_iterations);
        if (entry) entry->credit += 2 * std::size_t(iterations);  // two solves with B an iteration
        return iterations;
      }
      direct->solve(b, solution, invertible);
      return 1;
    };
    try {
      if (pinned >= 0 && !spread_ready_) {
        source_.assign(std::size_t(n), 0);
        spread_.assign(std::size_t(n), 0);
        for (std::ptrdiff_t m = 0; m < n; ++m)
          if (node_[std::size_t(m)] == Node::Fluid) source_[std::size_t(m)] = D;
        const Real s_p = source_[std::size_t(pinned)];
        source_[std::size_t(pinned)] = 0;
        solve_system(source_.data(), spread_.data());
        spread_defect_ = defect(s_p, spread_.data());
        spread_ready_ = true;
      }
      const Real b_p = pinned >= 0 ? rhs[pinned] : 0;
      if (pinned >= 0) {
        rhs[pinned] = 0;
        x[pinned] = 0;
      }
      iterations_ = solve_system(rhs, x);
      if (pinned >= 0) {
        defect_ = defect(b_p, x) / spread_defect_;
        for (std::ptrdiff_t m = 0; m < n; ++m) x[m] -= defect_ * spread_[std::size_t(m)];
      }
    } catch (const Error& e) {
      fail("sim: the {} solve with {} replaced rows failed: {}", what, rows_.size(), e.what());
    }
    return iterations_;
  }

  // The capacitance solver of op with the rows' weights w (linalg/capacitance.hpp), built for
  // the current rows, or null where iterating is cheaper: more rows than Options::direct_max_rows,
  // rows that move and whose columns cannot be kept, or a build from no kept columns that would
  // cost more solves with B than iterating with this operator has spent so far (its credit;
  // `entry` is where solve() adds what iterating spends). That rule costs at most twice the
  // cheaper of the two: the first-order step of a body iterates, and its second-order operator
  // is factored after a few steps. Once a moving body's columns are kept, each step builds
  // (only the rows new to it cost a solve). The rows' differences from the grid's rows are
  // v_jᵀ x = c α S (x_r − Σ w x_cloud) + (c (1 − α) − 1) (A x)_r (RowScale), and the pinned row's
  // D x_p − (A x)_p.
  template <class SolveB>
  linalg::Capacitance<Real>* capacitance(const linalg::GridOperator<dim, Real>& op, const std::vector<Real>& w, const RowScale& scale,
                                         std::ptrdiff_t pinned, SolveB&& solve_b, Direct*& entry) {
    if (rows_.size() > options_.direct_max_rows) return nullptr;
    Direct*& d = entry;
    for (Direct& e : direct_)
      if (e.weights == &w && same_operator(e.op, op)) d = &e;
    if (!d) {
      if (direct_.size() >= 4)  // momentum at a new step size: the one unused for longest goes
        direct_.erase(std::min_element(direct_.begin(), direct_.end(),
                                       [](const Direct& a, const Direct& b) { return a.used < b.used; }));
      Box<dim> cells;
      for (int a = 0; a < dim; ++a) cells.hi[std::size_t(a)] = op.cells[std::size_t(a)];
      direct_.push_back({op, &w, linalg::ColumnCache<dim, Real>(cells, options_.direct_max_bytes), {}, -1, 0, 0});
      d = &direct_.back();
    }
    d->used = ++solves_;
    if (d->placement == placement_version_) return &d->solver;
    const linalg::Stencil<dim, Real> stencil(op);
    std::vector<std::ptrdiff_t>& replaced = replaced_rows_;
    linalg::SparseRows<Real>& v = differences_;
    replaced.clear();
    v.clear();
    const Real D = scale.diagonal;
    for (const Row& r : rows_) {
      replaced.push_back(r.index);
      const auto [g, e] = scale.weights(r);
      v.add(r.index, e);
      for (std::size_t q = r.begin; q < r.end; ++q) v.add(cloud_[q], -e * w[q]);
      linalg::for_each_row_entry(op, stencil, r.index, [&](std::ptrdiff_t c, Real a) { v.add(c, (g - 1) * a); });
      v.end_row();
    }
    if (pinned >= 0) {
      replaced.push_back(pinned);
      v.add(pinned, D);
      linalg::for_each_row_entry(op, stencil, pinned, [&](std::ptrdiff_t c, Real a) { v.add(c, -a); });
      v.end_row();
    }
    if (fft_preconditioner_ && options_.green_columns && linalg::GreenColumns<dim, Real>::available(op)) {
      const linalg::GreenColumns<dim, Real>& green = green_columns(op);
      // solve_b's columns: the FFT's, of zero mean when op is singular, plus the mean that
      // solve()'s `invertible` adds back then, 1/(nD) for e_r and 1/D for the constant vector.
      // The columns' sums are read for the singular operator only.
      const Real n = Real(op.size()), shift = pinned >= 0 ? 1 / (n * D) : Real(0);
      d->solver.build(op.size(), replaced, v, pinned >= 0 ? -D / n : Real(0),
                      [&](int i, const std::vector<std::ptrdiff_t>& support, Real* out) {
                        if (std::size_t(i) == replaced.size()) {
                          std::fill(out, out + support.size(), 1 / D);
                          return n / D;
                        }
                        green.gather(replaced[std::size_t(i)], support, out);
                        for (std::size_t s = 0; s < support.size(); ++s) out[s] += shift;
                        return n * shift;
                      });
      d->placement = placement_version_;
      return &d->solver;
    }
    const bool keep = moving_;
    if (keep && !d->columns.prepare(v.column, replaced.size() + 1)) return nullptr;
    const std::size_t cost = keep ? d->columns.missing(replaced, pinned >= 0) : replaced.size() + (pinned >= 0 ? 1 : 0);
    if (cost > d->credit && (!keep || d->columns.size() == 0)) return nullptr;
    d->credit -= std::min(cost, d->credit);
    d->solver.build(op.size(), replaced, v, pinned >= 0 ? -D / Real(op.size()) : Real(0),
                    [&](int i, const std::vector<std::ptrdiff_t>& support, Real* out) {
                      const std::ptrdiff_t r = std::size_t(i) < replaced.size() ? replaced[std::size_t(i)] : -1;
                      return d->columns.gather(r, support, out, solve_b, keep);
                    });
    d->placement = placement_version_;
    return &d->solver;
  }
  // The Green's function of op, tabulated on first use; the four used last are kept (momentum
  // at two step sizes and BDF orders, the increment).
  const linalg::GreenColumns<dim, Real>& green_columns(const linalg::GridOperator<dim, Real>& op) {
    for (std::size_t e = 0; e < green_.size(); ++e)
      if (same_operator(green_[e].op(), op)) {
        std::rotate(green_.begin() + std::ptrdiff_t(e), green_.begin() + std::ptrdiff_t(e) + 1, green_.end());
        return green_.back();
      }
    if (green_.size() >= 4) green_.erase(green_.begin());
    green_.emplace_back(op);
    return green_.back();
  }
  static bool same_operator(const linalg::GridOperator<dim, Real>& a, const linalg::GridOperator<dim, Real>& b) {
    return a.diagonal == b.diagonal && a.laplacian == b.laplacian && a.side == b.side && a.cells == b.cells && a.spacing == b.spacing;
  }

  grid::Grid<dim, Real> grid_;
  Options options_;
  LeastSquares<dim, Real> least_squares_;
  linalg::Bicgstab<Real> krylov_;
  std::vector<Real> level_, previous_;
  std::vector<int> owner_;
  std::vector<Node> node_;
  bool have_previous_ = false;
  std::vector<Box<dim>> boxes_;
  std::vector<rigid::State<dim, Real>> placement_;
  std::vector<Row> rows_;
  std::vector<Real> crossing_rate_;  // r of Options::hybrid_cells_a_step per body, at the placement
  struct Solid {
    std::array<int, 3> cell;
    int body;
    Point velocity;  // the body's at the node
  };
  std::vector<Solid> solid_;
  std::vector<std::ptrdiff_t> cloud_;
  std::vector<Real> dirichlet_, neumann_, laplacian_, plain_;
  std::vector<std::ptrdiff_t> cells_;
  std::vector<Point> points_;
  std::vector<Real> weights_;
  std::array<std::vector<Real>, dim> gradient_weights_;
  std::array<Real, dim> gradient_boundary_{};
  Real dt_ = 0;
  int iterations_ = 0;
  // the singular solve's spread defect: a unit source on the fluid nodes, its pinned solution
  // and row-p defect (valid for one placement), and the last solve's defect per unit source
  std::vector<Real> source_, spread_, work_;
  Real spread_defect_ = 0, defect_ = 0;
  bool spread_ready_ = false;
  // the capacitance solvers per operator (momentum at each BDF order and step, the increment),
  // with their kept columns; the placement (update()) the rows are for; whether a body moves
  struct Direct {
    linalg::GridOperator<dim, Real> op;
    const std::vector<Real>* weights;
    linalg::ColumnCache<dim, Real> columns;
    linalg::Capacitance<Real> solver;
    long placement;
    std::size_t credit;  // solves with B spent iterating and not yet spent on columns
    long used;           // the solve it last served
  };
  std::vector<Direct> direct_;
  std::vector<linalg::GreenColumns<dim, Real>> green_;  // least recently used first
  bool fft_preconditioner_ = false;
  std::vector<std::ptrdiff_t> replaced_rows_;
  linalg::SparseRows<Real> differences_;
  long placement_version_ = 0, solves_ = 0;
  bool moving_ = false;
};

}  // namespace dfsi::sim
