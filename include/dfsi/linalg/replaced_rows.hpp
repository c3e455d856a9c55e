#pragma once
// Solves a grid operator A whose rows r are replaced by
//   g_r (A x)_r + e_r (x_r − Σ_q w_q x_{c_q})
// (the sharp-interface method's ghost, hybrid and fresh rows, sim/ghost_fluid.hpp), exactly by
// the capacitance matrix on the grid's own solver (capacitance.hpp; the columns from the FFT's
// Green's function, green.hpp, or solved for and kept while the rows move), or by BiCGSTAB
// preconditioned with the grid's solver where the capacitance matrix would not fit or would
// cost more than iterating.
//
// A singular operator (every face Neumann or periodic: the pressure increment in a closed box
// or with a convective outflow) has a constant null vector, and a right-hand side it can satisfy
// only if it is orthogonal to the left null vector, which the replaced rows make differ from the
// constant one: the fluxes the extrapolations give through the walls leave a small defect.
// Pinning a node (its row x_p = 0) makes the operator invertible but puts the whole defect on
// that node, a point source (docs/sim.md). Instead the defect is spread evenly over the free
// nodes: with x_b the pinned solution for b and x_s for a unit source s on the free nodes
// (solved once a placement), x = x_b − c x_s with c chosen so that row p holds too solves
// A x = b − c s exactly, the consistent system nearest b.
#include <algorithm>
#include <functional>
#include <vector>

#include "dfsi/core/box.hpp"
#include "dfsi/core/error.hpp"
#include "dfsi/linalg/bicgstab.hpp"
#include "dfsi/linalg/capacitance.hpp"
#include "dfsi/linalg/green.hpp"
#include "dfsi/linalg/grid_operator.hpp"
#include "dfsi/linalg/pcg.hpp"

namespace dfsi::linalg {

// One replaced row: r, its weights g and e, and its cloud [begin, end) in the shared arrays of
// cells c_q and weights w_q.
template <class Real>
struct ReplacedRow {
  std::ptrdiff_t index = 0;
  Real grid = 1, extrapolation = 0;
  std::size_t begin = 0, end = 0;
};

template <int dim, class Real = double>
class ReplacedRowSolver {
 public:
  using Precondition = std::function<void(const Real*, Real*)>;

  struct Options {
    Real tolerance = Real(1e-8);  // of the BiCGSTAB solves, relative to the right-hand side
    int max_iterations = 500;
    // Solved by the capacitance matrix up to this many rows (its dense matrix has their square
    // of entries); 0 always iterates. Rows that move keep their columns, up to this many bytes
    // per operator, so that a step solves only for the rows new to it; rows whose columns do
    // not fit iterate.
    std::size_t direct_max_rows = 4000;
    std::size_t direct_max_bytes = std::size_t(512) << 20;
    // With the FFT backend, the columns are images of its Green's function, tabulated once per
    // operator: a row new to a moving body costs no solve, and no columns are kept. false
    // solves for them as other backends do.
    bool green_columns = true;
  };

  explicit ReplacedRowSolver(const Options& options = {}) : options_(options) {}

  // The rows' cells or clouds have changed (moving: they will change again, so keep columns).
  void new_placement(bool moving) {
    ++placement_;
    spread_ready_ = false;
    moving_ = moving;
  }
  // Whether the grid's solver is the FFT one, whose Green's function gives the columns.
  void set_fft_preconditioner(bool fft) { fft_preconditioner_ = fft; }

  // Solves the replaced system for rhs (its replaced rows already weighted by the caller) into
  // x. D: the grid operator's diagonal, the scale of the pinned row; w: the weight set (one per
  // kind of system, which keys the cached solvers); is_free(m): whether node m may be pinned
  // and takes the spread defect. Returns the iterations (1 for a direct solve).
  template <class IsFree>
  int solve(const GridOperator<dim, Real>& op, Real D, const std::vector<ReplacedRow<Real>>& rows,
            const std::vector<std::ptrdiff_t>& cloud, const std::vector<Real>& w, IsFree&& is_free, Real* rhs, Real* x,
            const Precondition& precondition, const char* what) {
    const std::ptrdiff_t n = op.size();
    std::ptrdiff_t pinned = -1;
    if (op.singular()) {  // a free node next to the rows: pinned in a far corner, fresh-only rows do not converge
      for (std::size_t q = 0; q < cloud.size() && pinned < 0; ++q)
        if (is_free(cloud[q])) pinned = cloud[q];
      for (std::ptrdiff_t m = 0; m < n && pinned < 0; ++m)
        if (is_free(m)) pinned = m;
    }
    auto replaced = [&](const Real* in, Real* out) {
      linalg::apply(op, static_cast<const Real*>(nullptr), in, out);
      for (const ReplacedRow<Real>& r : rows) {
        Real extrapolation = in[r.index];
        for (std::size_t q = r.begin; q < r.end; ++q) extrapolation -= w[q] * in[cloud[q]];
        out[r.index] = r.grid * out[r.index] + r.extrapolation * extrapolation;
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
    Capacitance<Real>* direct = capacitance(op, D, rows, cloud, w, pinned, invertible, entry);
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
          if (is_free(m)) source_[std::size_t(m)] = D;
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
      fail("sim: the {} solve with {} replaced rows failed: {}", what, rows.size(), e.what());
    }
    return iterations_;
  }

  int last_iterations() const { return iterations_; }
  // The defect of the last singular solve spread over the free nodes, as a uniform source in
  // units of the right-hand side: 0 when the system was consistent.
  Real last_defect() const { return defect_; }

 private:
  // A capacitance solver and its columns, per operator (momentum at each BDF order and step,
  // the increment); the placement its rows are for.
  struct Direct {
    GridOperator<dim, Real> op;
    const std::vector<Real>* weights;
    ColumnCache<dim, Real> columns;
    Capacitance<Real> solver;
    long placement;
    std::size_t credit;  // solves with B spent iterating and not yet spent on columns
    long used;           // the solve it last served
  };

  // The capacitance solver of op with the rows' weights w, built for the current rows, or null
  // where iterating is cheaper: more rows than Options::direct_max_rows, rows that move and
  // whose columns cannot be kept, or a build from no kept columns that would cost more solves
  // with B than iterating with this operator has spent so far (its credit; `entry` is where
  // solve() adds what iterating spends). That rule costs at most twice the cheaper of the two.
  // Once a moving body's columns are kept, each step builds (only the rows new to it cost a
  // solve). The rows' differences from the grid's rows are
  // v_jᵀ x = e (x_r − Σ w x_cloud) + (g − 1) (A x)_r, and the pinned row's D x_p − (A x)_p.
  template <class SolveB>
  Capacitance<Real>* capacitance(const GridOperator<dim, Real>& op, Real D, const std::vector<ReplacedRow<Real>>& rows,
                                 const std::vector<std::ptrdiff_t>& cloud, const std::vector<Real>& w, std::ptrdiff_t pinned,
                                 SolveB&& solve_b, Direct*& entry) {
    if (rows.size() > options_.direct_max_rows) return nullptr;
    Direct*& d = entry;
    for (Direct& e : direct_)
      if (e.weights == &w && same_operator(e.op, op)) d = &e;
    if (!d) {
      if (direct_.size() >= 4)  // momentum at a new step size: the one unused for longest goes
        direct_.erase(
            std::min_element(direct_.begin(), direct_.end(), [](const Direct& a, const Direct& b) { return a.used < b.used; }));
      Box<dim> cells;
      for (int a = 0; a < dim; ++a) cells.hi[std::size_t(a)] = op.cells[std::size_t(a)];
      direct_.push_back({op, &w, ColumnCache<dim, Real>(cells, options_.direct_max_bytes), {}, -1, 0, 0});
      d = &direct_.back();
    }
    d->used = ++solves_;
    if (d->placement == placement_) return &d->solver;
    const Stencil<dim, Real> stencil(op);
    std::vector<std::ptrdiff_t>& replaced = replaced_rows_;
    SparseRows<Real>& v = differences_;
    replaced.clear();
    v.clear();
    for (const ReplacedRow<Real>& r : rows) {
      replaced.push_back(r.index);
      v.add(r.index, r.extrapolation);
      for (std::size_t q = r.begin; q < r.end; ++q) v.add(cloud[q], -r.extrapolation * w[q]);
      for_each_row_entry(op, stencil, r.index, [&](std::ptrdiff_t c, Real a) { v.add(c, (r.grid - 1) * a); });
      v.end_row();
    }
    if (pinned >= 0) {
      replaced.push_back(pinned);
      v.add(pinned, D);
      for_each_row_entry(op, stencil, pinned, [&](std::ptrdiff_t c, Real a) { v.add(c, -a); });
      v.end_row();
    }
    if (fft_preconditioner_ && options_.green_columns && GreenColumns<dim, Real>::available(op)) {
      const GreenColumns<dim, Real>& green = green_columns(op);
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
      d->placement = placement_;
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
    d->placement = placement_;
    return &d->solver;
  }
  // The Green's function of op, tabulated on first use; the four used last are kept (momentum
  // at two step sizes and BDF orders, the increment).
  const GreenColumns<dim, Real>& green_columns(const GridOperator<dim, Real>& op) {
    for (std::size_t e = 0; e < green_.size(); ++e)
      if (same_operator(green_[e].op(), op)) {
        std::rotate(green_.begin() + std::ptrdiff_t(e), green_.begin() + std::ptrdiff_t(e) + 1, green_.end());
        return green_.back();
      }
    if (green_.size() >= 4) green_.erase(green_.begin());
    green_.emplace_back(op);
    return green_.back();
  }
  static bool same_operator(const GridOperator<dim, Real>& a, const GridOperator<dim, Real>& b) {
    return a.diagonal == b.diagonal && a.laplacian == b.laplacian && a.side == b.side && a.cells == b.cells &&
           a.spacing == b.spacing;
  }

  Options options_;
  Bicgstab<Real> krylov_;
  int iterations_ = 0;
  // the singular solve's spread defect: a unit source on the free nodes, its pinned solution
  // and row-p defect (valid for one placement), and the last solve's defect per unit source
  std::vector<Real> source_, spread_, work_;
  Real spread_defect_ = 0, defect_ = 0;
  bool spread_ready_ = false;
  std::vector<Direct> direct_;
  std::vector<GreenColumns<dim, Real>> green_;  // least recently used first
  bool fft_preconditioner_ = false, moving_ = false;
  std::vector<std::ptrdiff_t> replaced_rows_;
  SparseRows<Real> differences_;
  long placement_ = 0, solves_ = 0;
};

}  // namespace dfsi::linalg
