#pragma once
// The sharp-interface method (thesis section 3.1.4) as an embedded boundary of the flow solver:
// the bodies' level sets classify the nodes (Table 3-1); each ghost, hybrid and fresh node gets
// a least-squares extrapolation from the fluid nodes around its closest interface point, for
// the velocity (Dirichlet: the body's velocity there) and for the pressure (Neumann, (3-11)).
// In the momentum and pressure-increment solves the row of such a node is
//   (1 − α_H) · (the grid's row) + α_H · S (u − Σ w_j u_j − w_b g)            (3-26)
// with S a diagonal scale (Options::hybrid_cells_a_step), so ghost and fresh nodes (α_H = 1)
// carry the extrapolation alone and hybrid nodes blend the two; linalg/replaced_rows.hpp solves
// them. Solid nodes keep the grid's rows (no fluid row reaches them) and are given the body's
// rigid velocity after each projection, since left to itself the field inside a moving body
// grows without bound (docs/sim.md, Findings); a node that leaves the body then starts from
// the rigid motion. Where bodies touch (node_map.hpp), nodes with no fluid between them and
// those whose thinned cloud has no well-conditioned fit take the wall's velocity and their
// cloud's mean pressure; the contact's patch carries no traction. Only the cells of each body's
// box, widened by the hybrid band and the cloud radius, are visited (DESIGN decision 5).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dfsi/flow/fractional_step.hpp"
#include "dfsi/linalg/replaced_rows.hpp"
#include "dfsi/particles/particle.hpp"
#include "dfsi/sim/conditioned_fit.hpp"
#include "dfsi/sim/ghost_fluid_options.hpp"
#include "dfsi/sim/level_set.hpp"
#include "dfsi/sim/node_map.hpp"
#include "dfsi/sim/pressure_ghost.hpp"
#include "dfsi/sim/row_scale.hpp"
#include "dfsi/sim/surface_loads.hpp"

namespace dfsi::sim {

template <int dim, class Real = double>
class GhostFluid final : public flow::EmbeddedBoundary<dim, Real> {
 public:
  using Particle = particles::Particle<dim, Real>;
  using Point = Vec<dim, Real>;
  using Precondition = typename flow::EmbeddedBoundary<dim, Real>::Precondition;

  using Options = GhostFluidOptions<dim, Real>;

  // A node whose row is replaced: ghost, hybrid or fresh.
  struct Row {
    std::array<int, 3> cell{0, 0, 0};
    std::ptrdiff_t index = 0;  // in the solvers' cell order
    Node kind = Node::Ghost;
    Real alpha = 1;  // α_H
    int body = 0;
    SurfacePoint<dim, Real> surface;
    Point wall_velocity = Point::Zero();                // the body's velocity at the closest interface point
    Real wall_pressure_gradient = 0;                    // ∂p/∂n there: −a·n, a the wall's acceleration (per unit density)
    std::size_t begin = 0, end = 0;                     // its cloud in cloud_ and the weights
    Real dirichlet_boundary = 0, neumann_boundary = 0;  // w_b of each condition
    Real laplacian_boundary = 0;                        // w_b of ∇²u of the Dirichlet fit (the wall's viscous term)
    PressureGhost pressure = PressureGhost::WallMomentum;  // the condition of its body
    bool velocity_fitted = true;                           // false: a contact's node, whose velocity is the wall's (node_map.hpp)
  };

  using Angular = geometry::AngularVector<dim, Real>;
  using SurfaceLoads = sim::SurfaceLoads<dim, Real>;

  GhostFluid(const grid::Grid<dim, Real>& g, const Options& options = {})
      : grid_(g), options_(options), nodes_(g), fits_(options.extrapolation, g.min_spacing()), solver_(options.solver) {
    if (!(options.hybrid_cells_a_step >= 0))
      fail("sim: the hybrid blend's cells a step C_H is 0 (the thesis's blend), positive or infinite, not {}",
           options.hybrid_cells_a_step);
  }

  // Classifies the nodes for the bodies at their trial states and builds the rows; call it
  // whenever the bodies have moved, with the step dt over which their velocities changed from
  // the accepted state (0: steady motion). The placement is kept for the loads
  // and for update_wall(), which changes the walls' velocities without moving them.
  void update(const std::vector<Particle>& bodies, Real dt = 0) {
    dt_ = dt;
    placement_.clear();
    for (const Particle& p : bodies) placement_.push_back(p.body().trial());
    rows_.clear();
    solid_.clear();
    cloud_.clear();
    dirichlet_.clear();
    neumann_.clear();
    laplacian_.clear();
    plain_.clear();
    const Real h = grid_.min_spacing();
    const Real band = std::max(threshold(), fits_.radius()) + 2 * h;  // the rows' clouds and the loads' band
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
      crossing_rate_.push_back(C == 0                                   ? std::numeric_limits<Real>::infinity()
                               : p.motion() == particles::Motion::Fixed ? Real(0)
                                                                        : Real(1.5) * wall_speed / (C * h));
    }
    nodes_.place(bodies, placement_, band, threshold());
    for (std::size_t b = 0; b < bodies.size(); ++b)
      std::visit([&](const auto& shape) { build_rows(int(b), bodies[b], shape, nodes_.box(b), dt); }, bodies[b].shape());
    solver_.new_placement(moving_);
  }

  // The walls' velocities (and accelerations) from the bodies' trial states, at the placement of
  // the last update: the boundary data of a sub-iteration whose geometry is held.
  void update_wall(const std::vector<Particle>& bodies, Real dt) {
    dt_ = dt;
    for (Row& r : rows_) set_wall(r, bodies[std::size_t(r.body)], dt);
    for (Solid& n : solid_)
      n.velocity = bodies[std::size_t(n.body)].trial_velocity_at(grid_.cell_centre(n.cell[0], n.cell[1], n.cell[2]));
  }

  // The levels of the accepted step: nodes in the bodies now and in the fluid after the next
  // update are fresh.
  void accept() { nodes_.accept(); }

  // The state between steps, visited with an archive (io/checkpoint.hpp): the accepted levels,
  // against which the next update tells fresh nodes. Rows and solvers are rebuilt by update().
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix) {
    nodes_.checkpoint(archive, prefix);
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
            for_each_cell(nodes_.box(b), [&](int i, int j, int k) {
              const std::ptrdiff_t m = nodes_.index(i, j, k);
              if (nodes_.owner(m) != int(b) || !(std::abs(nodes_.level(m)) < width)) return;
              const Real delta = (1 + std::cos(Real(M_PI) * nodes_.level(m) / width)) / (2 * width);
              // the contact's patch carries no traction: there is no fluid left there to carry one,
              // and the collision law stands in for the film's
              if (nodes_.in_contact(m)) return;
              const auto wall = surface_point(shape, s, grid_.cell_centre(i, j, k), h);
              gather_cloud(wall.point, -1);
              const Point probe = wall.point - h * wall.normal;  // where a ghost node would be
              LeastSquares<dim, Real>* velocity = fits_.fit(wall, Condition::Dirichlet, points_, probe);
              if (!velocity) return;
              velocity->wall_gradient_weights(gradient_weights_, gradient_boundary_);
              const Point v = body.trial_velocity_at(wall.point);
              // the wall pressure from the fit the pressure ghost uses, so that the loads read the
              // condition the flow was solved with (docs/sim.md, Findings)
              Real p_wall = 0;
              const PressureGhost condition = pressure_ghost(body);
              if (condition == PressureGhost::Extrapolated) {
                LeastSquares<dim, Real>* pressure = fits_.fit(wall, Condition::None, points_, probe);
                if (!pressure) return;
                pressure->value_weights(wall.point, weights_);
                p_wall = sum(weights_, p);
              } else {
                const Real laplacian_boundary = velocity->laplacian_weights(weights_);  // of the Dirichlet fit above
                const Real dp_dn =
                    pressure_condition(condition, -body.trial_acceleration_at(wall.point, dt_).dot(wall.normal), wall.normal, v,
                                       cells_.data(), weights_.data(), cells_.size(), laplacian_boundary, u, viscosity);
                LeastSquares<dim, Real>* pressure = fits_.fit(wall, Condition::Neumann, points_, probe);
                if (!pressure) return;
                p_wall = pressure->value_weights(wall.point, weights_) * dp_dn + sum(weights_, p);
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

  Node node(int i, int j, int k = 0) const { return nodes_.node(nodes_.index(i, j, k)); }
  const NodeMap<dim, Real>& node_map() const { return nodes_; }  // of the last update
  const std::vector<Row>& rows() const { return rows_; }
  Real threshold() const { return hybrid_threshold(options_.hybridised, grid_.min_spacing()); }
  const Options& options() const { return options_; }
  int last_iterations() const { return solver_.last_iterations(); }
  // The defect of the last singular solve spread over the fluid nodes (linalg/replaced_rows.hpp),
  // as a uniform source in units of the right-hand side: 0 when the system was consistent.
  Real last_defect() const { return solver_.last_defect(); }

  void set_fft_preconditioner(bool fft) override { solver_.set_fft_preconditioner(fft); }

  int solve_momentum(int comp, const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x,
                     const Precondition& precondition) override {
    return solve(
        op, rhs, x, precondition, [&](const Row& r) { return r.dirichlet_boundary * r.wall_velocity[comp]; }, dirichlet_,
        "momentum");
  }
  int solve_increment(const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x, const Precondition& precondition) override {
    return solve(
        op, rhs, x, precondition, [](const Row&) { return Real(0); }, neumann_, "pressure increment");  // ∂φ/∂n = 0
  }

  // Ghost velocities from the fluid by the Dirichlet extrapolation: the values the stencils of
  // the fluid nodes next to the body read; solid nodes get the rigid motion.
  void extend_velocity(grid::VectorField<dim, Real>& u) const override {
    for (const Row& r : rows_)
      if (r.kind == Node::Ghost)
        for (int c = 0; c < dim; ++c)
          u[c](r.cell[0], r.cell[1], r.cell[2]) = extrapolate(u[c], r, dirichlet_, r.dirichlet_boundary * r.wall_velocity[c]);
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
      const Real dp_dn =
          pressure_condition(r.pressure, r.wall_pressure_gradient, r.surface.normal, r.wall_velocity, cloud_.data() + r.begin,
                             laplacian_.data() + r.begin, r.end - r.begin, r.laplacian_boundary, u, viscosity);
      ghost = extrapolate(p, r, neumann_, r.neumann_boundary * dp_dn);
    }
  }

 private:
  // The pressure ghost of a body: Options::pressure_ghost, or by its motion for ByMotion.
  PressureGhost pressure_ghost(const Particle& p) const {
    if (options_.pressure_ghost != PressureGhost::ByMotion) return options_.pressure_ghost;
    return p.motion() == particles::Motion::Fixed ? PressureGhost::Extrapolated : PressureGhost::WallMomentum;
  }

  // ∂p/∂n at a wall point under the pressure ghost's condition: −a·n, plus ν ∇²u·n for WallMomentum
  // (3-11), ∇²u of the Dirichlet fit with cloud weights w over n cells and wall weight w_b.
  Real pressure_condition(PressureGhost condition, Real minus_a_n, const Point& normal, const Point& wall_velocity,
                          const std::ptrdiff_t* cells, const Real* w, std::size_t n, Real w_b,
                          const grid::VectorField<dim, Real>& u, Real viscosity) const {
    Real dp_dn = minus_a_n;
    if (condition == PressureGhost::WallMomentum)
      for (int c = 0; c < dim; ++c) dp_dn += viscosity * normal[c] * (w_b * wall_velocity[c] + weighted(cells, w, n, u[c]));
    return dp_dn;
  }

  // The fluid nodes within the cloud radius of a surface point, but `self`, into cells_ and points_.
  void gather_cloud(const Point& at, std::ptrdiff_t self) { nodes_.fluid_cloud(at, fits_.radius(), self, cells_, points_); }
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
    r.wall_pressure_gradient = -p.trial_acceleration_at(r.surface.point, dt).dot(r.surface.normal);
  }

  template <class Shape>
  void build_rows(int b, const Particle& p, const Shape& shape, const Box<dim>& box, Real dt) {
    const Real h = grid_.min_spacing();
    const auto& s = placement_[std::size_t(b)];
    for_each_cell(box, [&](int i, int j, int k) {
      const std::ptrdiff_t m = nodes_.index(i, j, k);
      const Node kind = nodes_.node(m);
      if (nodes_.owner(m) != b || kind == Node::Fluid) return;  // each node has one owner, so one row
      const Point x = grid_.cell_centre(i, j, k);
      if (kind == Node::Solid) {
        solid_.push_back({{i, j, k}, b, p.trial_velocity_at(x)});
        return;
      }
      Row r;
      r.cell = {i, j, k};
      r.index = m;
      r.kind = kind;
      r.alpha = blending(kind, nodes_.level(m), threshold());
      r.body = b;
      r.surface = surface_point(shape, s, x, h);
      set_wall(r, p, dt);
      r.begin = cloud_.size();
      gather_cloud(r.surface.point, m);
      if (cells_.empty())
        fail("sim: the {} node ({}, {}, {}) of body {} has no fluid node within {} cells of its surface point", name(kind), i, j,
             k, p.id(), options_.extrapolation.cloud_radius);
      cloud_.insert(cloud_.end(), cells_.begin(), cells_.end());
      r.end = cloud_.size();
      // A contact's node, or one whose cloud a contact has thinned below a well-conditioned fit
      // (conditioned_fit.hpp), takes the wall's velocity and its cloud's mean pressure (a zero
      // normal gradient): no fluid between the bodies is left to extrapolate from (node_map.hpp).
      const bool extrapolable = !nodes_.in_contact(m);
      r.pressure = pressure_ghost(p);
      if (LeastSquares<dim, Real>* velocity = extrapolable ? fits_.fit(r.surface, Condition::Dirichlet, points_, x) : nullptr) {
        r.dirichlet_boundary = velocity->value_weights(x, weights_);
        dirichlet_.insert(dirichlet_.end(), weights_.begin(), weights_.end());
        if (r.pressure == PressureGhost::WallMomentum) {
          r.laplacian_boundary = velocity->laplacian_weights(weights_);
          laplacian_.insert(laplacian_.end(), weights_.begin(), weights_.end());
        }
      } else {
        r.dirichlet_boundary = 1;
        r.velocity_fitted = false;
      }
      dirichlet_.resize(cloud_.size(), Real(0));
      laplacian_.resize(cloud_.size(), Real(0));  // zeros where unused: the weight arrays share the cloud's offsets
      r.neumann_boundary = pressure_weights(extrapolable, r.surface, x, Condition::Neumann, neumann_);
      if (r.pressure == PressureGhost::Extrapolated) pressure_weights(extrapolable, r.surface, x, Condition::None, plain_);
      plain_.resize(cloud_.size(), Real(0));
      rows_.push_back(r);
    });
  }

  // The pressure weights of a row on the last gathered cloud, appended to w, and the weight of
  // its boundary datum: the fit with the condition, or where it cannot be made the cloud's mean.
  Real pressure_weights(bool extrapolable, const SurfacePoint<dim, Real>& surface, const Point& x, Condition condition,
                        std::vector<Real>& w) {
    Real boundary = 0;
    if (LeastSquares<dim, Real>* pressure = extrapolable ? fits_.fit(surface, condition, points_, x) : nullptr) {
      boundary = pressure->value_weights(x, weights_);
    } else {
      weights_.assign(cells_.size(), Real(1) / Real(cells_.size()));
    }
    w.insert(w.end(), weights_.begin(), weights_.end());
    return boundary;
  }

  // ... over a row's cloud, plus its boundary term.
  Real extrapolate(const grid::Field<dim, Real>& f, const Row& r, const std::vector<Real>& w, Real boundary) const {
    return boundary + weighted(cloud_.data() + r.begin, w.data() + r.begin, r.end - r.begin, f);
  }

  // The grid's operator with the replaced rows (linalg/replaced_rows.hpp), the rows weighted
  // by RowScale and their right-hand sides by the boundary terms of the condition.
  template <class Boundary>
  int solve(const linalg::GridOperator<dim, Real>& op, Real* rhs, Real* x, const Precondition& precondition,
            Boundary&& boundary_term, const std::vector<Real>& w, const char* what) {
    const RowScale<dim, Real> scale(op, crossing_rate_);
    replaced_.clear();
    for (const Row& r : rows_) {
      const auto [grid_weight, extrapolation_weight] = scale.weights(r.alpha, r.body);
      rhs[r.index] = grid_weight * rhs[r.index] + extrapolation_weight * boundary_term(r);
      replaced_.push_back({r.index, grid_weight, extrapolation_weight, r.begin, r.end});
    }
    return solver_.solve(
        op, scale.diagonal, replaced_, cloud_, w, [&](std::ptrdiff_t m) { return nodes_.node(m) == Node::Fluid; }, rhs, x,
        precondition, what);
  }

  grid::Grid<dim, Real> grid_;
  Options options_;
  NodeMap<dim, Real> nodes_;
  ConditionedFit<dim, Real> fits_;
  linalg::ReplacedRowSolver<dim, Real> solver_;
  std::vector<linalg::ReplacedRow<Real>> replaced_;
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
  bool moving_ = false;
};

}  // namespace dfsi::sim
