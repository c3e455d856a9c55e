#pragma once
// The fractional-step Navier–Stokes solver of DESIGN decisions 1–2 and thesis section 3.1.1:
// variable-step BDF2 (3-5) with implicit viscosity (one Helmholtz solve per component),
// Adams–Bashforth extrapolated conservative convection, and the rotational pressure
// correction (3-7)–(3-12) on a collocated grid with an exact projection of face velocities.
//
// One step, with a = α/Δt = c0 and U the face-normal velocities:
//   (a − ν∇²) u* = −Σ c_j u^{n+1−j} − N* − G p^n      (3-5), u* = b^{n+1} on S
//   U* = faces(u*),  ∇²φ = a ∇·U*                      (3-10) for the increment φ = p_φ − p^n
//   U^{n+1} = U* − G_f φ / a,  u^{n+1} = u* − G φ / a   (3-7)/(3-8) in one
//   p^{n+1} = p^n + φ − ν ∇·U*                         (3-12)
// The increment (Guermond & Shen's incremental form) has homogeneous Neumann data where the
// normal velocity is prescribed, so the pressure gradient at an inflow survives. The face
// projection is exact (compact Laplacian, no checker-boarding); the cell velocities take the
// averaged face gradients of faces(u*), not Almgren–Bell–Colella's faces(u**) − G_f p^n, whose O(h² Δt)
// error spoils the temporal order (docs/verification.md). The fields cover the local box of the
// decomposition (DESIGN decision 3), which fills their ghosts; the linear solvers see the global
// box (parallel::GlobalView). Bodies and convective outflows need the whole box on one rank.
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>

#include "dfsi/bdf/bdf.hpp"
#include "dfsi/core/memory.hpp"
#include "dfsi/core/stopwatch.hpp"
#include "dfsi/flow/boundary_values.hpp"
#include "dfsi/flow/embedded_boundary.hpp"
#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/linalg/fft.hpp"
#include "dfsi/linalg/grid_operator.hpp"
#include "dfsi/linalg/pcg.hpp"
#include "dfsi/ops/operators.hpp"
#include "dfsi/parallel/global_view.hpp"
#include "dfsi/parallel/serial.hpp"

namespace dfsi::flow {

template <int dim, class Backend = linalg::Fft, class Real = double, class Decomposition = parallel::Serial<dim, Real>>
class FractionalStep {
  static_assert(parallel::is_decomposition<Decomposition, dim, Real>::value,
                "flow::FractionalStep: a decomposition has local_box(), global_box(), fill_ghosts(), gather(), scatter() "
                "and maximum(), as parallel::Serial");

 public:
  using Grid = grid::Grid<dim, Real>;
  using Point = Vec<dim, Real>;
  using Field = grid::Field<dim, Real>;
  using FaceField = grid::FaceField<dim, Real>;
  using BoundaryConditions = grid::BoundaryConditions<dim, Real>;
  using LinearSolver = typename Backend::template solver<dim, Real>;
  static constexpr int ghost_layers = 2;
  static constexpr int dimension = dim;

  FractionalStep(const Grid& g, const BoundaryConditions& bcs, Real viscosity)
      : FractionalStep(g, bcs, viscosity, Decomposition(g)) {}
  // The flow on the local box of `decomposition` (one of several ranks).
  FractionalStep(const Grid& g, const BoundaryConditions& bcs, Real viscosity, Decomposition decomposition)
      : grid_(g), bcs_(bcs), boundary_(g, bcs), decomposition_(std::move(decomposition)), nu_(viscosity) {
    if (!(viscosity > 0)) fail("flow: the viscosity must be positive, got {}", viscosity);
    for (int d = 0; d < dim; ++d)
      if (g.cells(d) < 2) fail("flow: at least 2 cells are needed along axis {}, got {}", d, g.cells(d));
    const Box<dim>& box = decomposition_.local_box();
    check_memory(double(box.count()), dim);  // before the fields are allocated
    solver_view_ = parallel::GlobalView<Real>(box, g.box());
    if (!solver_view_.whole_box() && boundary_.has_outflow())
      fail("flow: a convective outflow needs the whole box on one rank, the decomposition gives a part");
    for (int c = 0; c < dim; ++c) {
      for (auto* v : {&u_, &u_old_, &w_}) (*v)[c] = Field(box, ghost_layers);
      for (auto* v : {&conv_, &conv_old_, &grad_p_, &history_, &convection_}) (*v)[c] = Field(box, 0);
    }
    for (Field* f : {&p_, &p_iter_, &phi_}) *f = Field(box, ghost_layers);
    for (Field* f : {&rhs_, &work_, &increment_}) *f = Field(box, 0);
    for (FaceField* f : {&face_u_, &face_star_, &face_grad_}) *f = grid::make_face_field<dim, Real>(box);
    for (int comp = 0; comp < dim; ++comp)
      helmholtz_[comp].setup(linalg::GridOperator<dim, Real>(grid_, boundary_.velocity_sides(comp), Real(1), nu_));
    poisson_.setup(linalg::GridOperator<dim, Real>(grid_, boundary_.increment_sides(), Real(0), Real(1)));
  }

  // A uniform acceleration of the fluid (a mean pressure gradient −G/ρ, or gravity that the
  // pressure does not absorb): the driving force of a flow through a periodic box.
  void set_body_force(const Point& acceleration) { body_force_ = acceleration; }
  const Point& body_force() const { return body_force_; }

  // Initial velocity and (optionally) pressure at time t0. The face velocities are projected
  // so that the first convective fluxes are divergence-free; the cell values stay as given.
  void set_initial(const std::function<Point(const Point&)>& velocity, const std::function<Real(const Point&)>& pressure = {},
                   Real t0 = 0) {
    t_ = t0;
    steps_ = 0;
    have_old_ = false;
    for_each_cell(decomposition_.local_box(), [&](int i, int j, int k) {
      const Point x = grid_.cell_centre(i, j, k);
      const Point u = velocity(x);
      for (int c = 0; c < dim; ++c) u_[c](i, j, k) = u[c];
      p_(i, j, k) = pressure ? pressure(x) : Real(0);
    });
    boundary_.set_initial_outflow(velocity);
    boundary_.update(t0, 0, u_);
    fill_velocity_ghosts(u_);
    // project a copy: the cell values stay as given, the faces become divergence-free
    for (int comp = 0; comp < dim; ++comp) w_[comp] = u_[comp];
    project(w_, 1);
    phi_.fill(0);
  }

  // Bodies with a sharp interface: every later solve of the momentum and pressure increment
  // goes through `boundary` (nullptr: none). It must outlive its use.
  void embed(EmbeddedBoundary<dim, Real>* boundary) {
    if (boundary && !solver_view_.whole_box()) fail("flow: an embedded boundary needs the whole box on one rank");
    embedded_ = boundary;
    if (boundary) boundary->set_fft_preconditioner(std::is_same<Backend, linalg::Fft>::value);
  }

  // One time step: begin_step(), one iterate(), accept().
  void step(Real dt) {
    begin_step(dt);
    iterate();
    accept();
  }

  // Starts the step to t + dt: BDF and extrapolation coefficients, boundary values at t + dt,
  // the history terms and the Adams–Bashforth convection of (3-5).
  void begin_step(Real dt) {
    if (!(dt > 0)) fail("flow: the time step must be positive, got {}", dt);
    if (in_step_) fail("flow: begin_step() again before accept(): a step is already open");
    order_ = have_old_ ? 2 : 1;
    const std::array<Real, bdf::max_order> steps{dt, dt_old_, Real(0)};
    c_ = bdf::derivative(order_, steps.data());
    e_ = bdf::extrapolation(order_, steps.data());
    a_ = c_[0];
    dt_ = dt;
    iterations_ = 0;
    subiteration_ = 0;
    in_step_ = true;
    boundary_.update(t_ + dt, dt, u_);
    for (int comp = 0; comp < dim; ++comp) {
      ops::convection(u_[comp], face_u_, grid_, conv_[comp]);
      std::ptrdiff_t m = 0;
      for_each_cell(rhs_.box(), [&](int i, int j, int k) {
        Real history = c_[1] * u_[comp](i, j, k), convection = e_[0] * conv_[comp][m];
        if (order_ == 2) {
          history += c_[2] * u_old_[comp](i, j, k);
          convection += e_[1] * conv_old_[comp][m];
        }
        history_[comp][m] = -history;
        convection_[comp][m] = convection;
        ++m;
      });
    }
    p_iter_ = p_;
  }

  // One sub-iteration of (4-1): the momentum step (3-5) with the extrapolated convection on the
  // first, the convection of the latest iterate afterwards, and the latest pressure; then the
  // projection (3-7)–(3-12). The iterate is trial_velocity() and trial_pressure().
  // With a penalty (split or by CG, embedded_boundary.hpp) u* is kept as provisional_velocity().
  void iterate(const Penalty<dim, Real>* penalty = nullptr) {
    if (!in_step_) fail("flow: iterate() needs begin_step() first");
    if (subiteration_ > 0)
      for (int comp = 0; comp < dim; ++comp) ops::convection(w_[comp], face_u_, grid_, convection_[comp]);
    if (penalty && embedded_) fail("flow: a penalty (SPM) and a sharp embedded boundary (SIM) in one step");
    if (penalty && !solver_view_.whole_box()) fail("flow: a penalty (SPM) needs the whole box on one rank");
    decomposition_.fill_ghosts(p_iter_, boundary_.pressure_rules());
    if (embedded_) embedded_->extend_pressure(p_iter_, subiteration_ == 0 ? u_ : w_, nu_);
    for (int d = 0; d < dim; ++d) ops::cell_gradient(p_iter_, d, grid_.spacing(d), grad_p_[d]);
    for (int comp = 0; comp < dim; ++comp) {  // (3-5)/(4-1)
      Real* r = rhs_.data();
      const Real *history = history_[comp].data(), *convection = convection_[comp].data(), *gp = grad_p_[comp].data();
      const Real f = body_force_[comp];
      for (std::ptrdiff_t m = 0; m < rhs_.box().count(); ++m) r[m] = history[m] - convection[m] - gp[m] + f;
      r = solver_view_.global(decomposition_, r, 0);
      boundary_.add_dirichlet_lifting(comp, nu_, r);
      (subiteration_ == 0 ? u_ : w_)[comp].copy_interior_to(work_.data());  // guess for iterative backends
      Real* x = solver_view_.global(decomposition_, work_.data(), 1);
      {
        ScopedTimer timer(times_.helmholtz);
        helmholtz_[comp].set_coefficients(a_, nu_);
        if (penalty && !penalty->split) {
          penalty->add_forcing(comp, r);
          auto& solver = helmholtz_[comp];
          iterations_ += pcg_.solve(solver.op(), penalty->coefficient->data(), r, x,
                                    [&solver](const Real* in, Real* out) { solver.solve(in, out); });
        } else if (embedded_) {
          auto& solver = helmholtz_[comp];
          iterations_ +=
              embedded_->solve_momentum(comp, solver.op(), r, x, [&solver](const Real* in, Real* out) { solver.solve(in, out); });
        } else {
          helmholtz_[comp].solve(r, x);
          iterations_ += helmholtz_[comp].iterations();
          if (penalty) penalty->apply_split(comp, a_, x);
        }
      }
      solver_view_.local(decomposition_, x, work_.data());
      w_[comp].copy_interior_from(work_.data());
      if (penalty) provisional_[comp] = w_[comp];
    }
    fill_velocity_ghosts(w_);
    project(w_, a_);  // (3-7)–(3-10): u^{k+1} = u* − G φ / a
    // (3-12) p^{k+1} = p^k + φ − ν ∇·U*  (rhs_ holds a ∇·U*)
    std::ptrdiff_t m = 0;
    const Real rotational = nu_ / a_;
    for_each_cell(rhs_.box(), [&](int i, int j, int k) { p_iter_(i, j, k) += phi_(i, j, k) - rotational * rhs_[m++]; });
    fill_velocity_ghosts(w_);
    ++subiteration_;
  }

  // The next iterate() starts from the accepted pressure pⁿ instead of the latest iterate, as the
  // step's first does: its pass is then a function of the boundary data alone, which SIM's
  // sub-iterations need to converge (docs/sim.md, Findings).
  void restart_pressure() {
    if (!in_step_) fail("flow: restart_pressure() needs an open step");
    p_iter_ = p_;
  }

  // Adds the cell-velocity increment δ to the latest iterate and projects the result; the
  // pressure gains the projection's potential. This is the second projection of SPM with two
  // projections, (3-20)/(3-21)/(3-24)–(3-25), where δ = φ (u_p − u*).
  void add_and_project(const grid::VectorField<dim, Real>& delta) {
    if (!in_step_ || subiteration_ == 0) fail("flow: add_and_project() needs an iterate() of an open step");
    for (int comp = 0; comp < dim; ++comp)
      for_each_cell(decomposition_.local_box(), [&](int i, int j, int k) { w_[comp](i, j, k) += delta[comp](i, j, k); });
    fill_velocity_ghosts(w_);
    project(w_, a_);
    for_each_cell(decomposition_.local_box(), [&](int i, int j, int k) { p_iter_(i, j, k) += phi_(i, j, k); });
    fill_velocity_ghosts(w_);
  }

  // The latest iterate becomes the solution at t + dt.
  void accept() {
    if (!in_step_ || subiteration_ == 0) fail("flow: accept() needs an iterate() of an open step");
    for (int comp = 0; comp < dim; ++comp) {
      std::swap(u_old_[comp], u_[comp]);
      std::swap(u_[comp], w_[comp]);
      std::swap(conv_old_[comp], conv_[comp]);
    }
    std::swap(p_, p_iter_);
    fill_velocity_ghosts(u_);
    dt_old_ = dt_;
    have_old_ = true;
    t_ += dt_;
    ++steps_;
    in_step_ = false;
  }

  // The state between steps, visited with an archive (io/checkpoint.hpp: CheckpointWriter
  // saves it, CheckpointReader restores it): all that the next step reads, so that a solver
  // built the same way and restored takes the steps this one would have, to the last bit. The
  // grid, boundary conditions and backend are the constructor's; the viscosity is checked.
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix = "flow.") {
    if (in_step_) fail("flow: a checkpoint is taken between steps, not in an open one");
    archive.same(prefix + "viscosity", nu_);
    archive.value(prefix + "time", t_);
    archive.value(prefix + "steps", steps_);
    archive.value(prefix + "have_old", have_old_);
    archive.value(prefix + "dt", dt_);
    archive.value(prefix + "dt_old", dt_old_);
    archive.value(prefix + "implicit_coefficient", a_);
    archive.value(prefix + "order", order_);
    archive.value(prefix + "bdf", c_);
    archive.value(prefix + "extrapolation", e_);
    archive.value(prefix + "iterations", iterations_);
    archive.value(prefix + "solve_times", times_);
    const auto field = [&](const std::string& name, Field& f) { archive.array(prefix + name, f.data(), f.size()); };
    for (int c = 0; c < dim; ++c) {
      const std::string n = std::to_string(c);
      field("u" + n, u_[c]);                      // uⁿ
      field("u_old" + n, u_old_[c]);              // uⁿ⁻¹ of BDF2
      field("convection_old" + n, conv_old_[c]);  // N(uⁿ⁻¹) of the extrapolation
      field("faces" + n, face_u_[c]);             // the fluxes the next convection reads
    }
    field("p", p_);
    field("increment", phi_);  // the guess of an embedded boundary's next increment solve
    boundary_.checkpoint(archive, prefix);
  }

  const Field& trial_velocity(int comp) const { return w_[comp]; }
  const Field& provisional_velocity(int comp) const { return provisional_[comp]; }     // u* of the last penalised iterate
  const std::array<Real, bdf::max_order + 1>& bdf_coefficients() const { return c_; }  // c_0 … c_order, c_0 = α/Δt
  int bdf_order() const { return order_; }
  // −Σ_{j≥1} c_j u^{n+1−j} of the open step (ghost-free cells).
  const Field& history_term(int comp) const { return history_[comp]; }
  const grid::VectorField<dim, Real>& trial_velocity() const { return w_; }
  const Field& trial_pressure() const { return p_iter_; }
  int subiterations() const { return subiteration_; }

  // α/Δt of the open (or last) step: force density per velocity change in the BDF momentum equation.
  Real implicit_coefficient() const { return a_; }

  Real time() const { return t_; }
  long steps() const { return steps_; }
  Real viscosity() const { return nu_; }
  const Grid& grid() const { return grid_; }
  const Decomposition& decomposition() const { return decomposition_; }
  const BoundaryConditions& boundary_conditions() const { return bcs_; }
  const Field& velocity(int comp) const { return u_[comp]; }
  const grid::VectorField<dim, Real>& velocity() const { return u_; }
  const grid::VectorField<dim, Real>& previous_velocity() const { return u_old_; }  // uⁿ⁻¹, once a step has been taken
  const Field& pressure() const { return p_; }
  const FaceField& face_velocity() const { return face_u_; }
  int last_iterations() const { return iterations_; }
  const SolveTimes& solve_times() const { return times_; }

  // The largest speed the boundary prescribes now (inflow and moving walls): a speed scale of
  // the flow's own while the fluid is still at rest.
  Real boundary_speed() const { return boundary_.speed(); }

 private:
  void fill_velocity_ghosts(grid::VectorField<dim, Real>& u) const {
    for (int comp = 0; comp < dim; ++comp) decomposition_.fill_ghosts(u[comp], boundary_.velocity_rules(comp));
  }

  // Face-normal velocities from cell values (ghosts filled): the mean of the two cells, and
  // the boundary value itself where the boundary prescribes it.
  void faces_from_cells(const grid::VectorField<dim, Real>& u, FaceField& faces) const {
    for (int d = 0; d < dim; ++d) {
      ops::face_average(u[d], d, faces[d]);
      boundary_.restore_prescribed_faces(faces, d);
    }
  }

  // Projects the cell field w (ghosts filled) with a = α/Δt: U* = faces(w), rhs_ = a ∇·U*,
  // ∇²φ = rhs_ (3-10), face_u_ = U* − G_f φ / a (exact) and w −= G φ / a (averaged face
  // gradients). φ is left in phi_.
  void project(grid::VectorField<dim, Real>& w, Real a) {
    faces_from_cells(w, face_star_);
    ops::divergence(face_star_, grid_, rhs_);
    for (std::ptrdiff_t m = 0; m < rhs_.box().count(); ++m) {
      rhs_[m] *= a;
      work_[m] = -rhs_[m];
    }
    {
      ScopedTimer timer(times_.poisson);
      if (embedded_) {
        phi_.copy_interior_to(increment_.data());  // the last increment as the guess
        iterations_ += embedded_->solve_increment(poisson_.op(), work_.data(), increment_.data(),
                                                  [this](const Real* in, Real* out) { poisson_.solve(in, out); });
        std::swap(work_, increment_);
      } else {
        Real* x = solver_view_.global(decomposition_, work_.data(), 1);
        poisson_.solve(x, x);
        iterations_ += poisson_.iterations();
        solver_view_.local(decomposition_, x, work_.data());
      }
    }
    phi_.copy_interior_from(work_.data());
    decomposition_.fill_ghosts(phi_, boundary_.increment_rules());
    for (int d = 0; d < dim; ++d) {
      ops::face_gradient(phi_, d, grid_.spacing(d), face_grad_[d]);
      for_each_cell(face_star_[d].box(),
                    [&](int i, int j, int k) { face_u_[d](i, j, k) = face_star_[d](i, j, k) - face_grad_[d](i, j, k) / a; });
      boundary_.restore_prescribed_faces(face_u_, d);
      ops::cell_gradient(phi_, d, grid_.spacing(d), grad_p_[d]);
      const Real* gphi = grad_p_[d].data();
      std::ptrdiff_t m = 0;
      for_each_cell(rhs_.box(), [&](int i, int j, int k) { w[d](i, j, k) -= gphi[m++] / a; });
    }
    if (embedded_) embedded_->extend_velocity(w);
  }

  Grid grid_;
  BoundaryConditions bcs_;
  BoundaryValues<dim, Real> boundary_;
  Decomposition decomposition_;
  parallel::GlobalView<Real> solver_view_;  // the global box the linear solvers work on
  Real nu_;
  Point body_force_ = Point::Zero();
  Real t_ = 0, dt_old_ = 0, dt_ = 0, a_ = 0;
  long steps_ = 0;
  bool have_old_ = false, in_step_ = false;
  int order_ = 1, subiteration_ = 0;
  std::array<Real, bdf::max_order + 1> c_{};
  std::array<Real, bdf::max_order> e_{};
  int iterations_ = 0;
  SolveTimes times_;

  // u_ = u^n, u_old_ = u^{n−1}, w_ the iterate; conv_ = N(u^n), conv_old_ = N(u^{n−1});
  // history_ and convection_ the explicit terms of the open step
  grid::VectorField<dim, Real> u_, u_old_, w_, conv_, conv_old_, grad_p_, history_, convection_;
  Field p_, p_iter_, phi_, rhs_, work_, increment_;
  FaceField face_u_, face_star_, face_grad_;
  std::array<LinearSolver, dim> helmholtz_;
  linalg::Pcg<Real> pcg_;
  grid::VectorField<dim, Real> provisional_;
  LinearSolver poisson_;
  EmbeddedBoundary<dim, Real>* embedded_ = nullptr;
};

}  // namespace dfsi::flow
