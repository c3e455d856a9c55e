#pragma once
// Exact solves of an operator that differs from an easily inverted one B in a few rows, by the
// capacitance matrix (Sherman–Morrison–Woodbury; Buzbee, Dorr, George & Golub 1971):
//   A = B + Σ_j e_{r_j} v_jᵀ (+ c 1 1ᵀ),
//   A⁻¹ b = x₀ − B⁻¹ U C⁻¹ Vᵀ x₀,   x₀ = B⁻¹ b,   C = I + Vᵀ B⁻¹ U,
// U the unit vectors of the replaced rows (and the constant vector), V their differences from B,
// sparse. Setting up needs the columns B⁻¹ u_i, one solve with B each, but only at the few
// nodes V reads (its support); each solve then costs two solves with B, where an iterative
// solver preconditioned with B needs two an iteration. The sharp-interface method uses it for
// its ghost, hybrid and fresh rows (sim/ghost_fluid.hpp), B the grid's FFT solver. ColumnCache
// keeps the columns of rows that move: a body that moves a fraction of a cell a step replaces
// mostly the same rows with new weights, so only the rows new to it cost a solve.
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "dfsi/core/box.hpp"
#include "dfsi/core/error.hpp"

namespace dfsi::linalg {

// Sparse rows v_j: entries [begin[j], begin[j + 1]) of (column, value).
template <class Real>
struct SparseRows {
  std::vector<std::size_t> begin{0};
  std::vector<std::ptrdiff_t> column;
  std::vector<Real> value;

  void clear() {
    begin.assign(1, 0);
    column.clear();
    value.clear();
  }
  void add(std::ptrdiff_t c, Real v) {
    column.push_back(c);
    value.push_back(v);
  }
  void end_row() { begin.push_back(column.size()); }
  std::size_t rows() const { return begin.size() - 1; }
  Real dot(std::size_t j, const Real* x) const {
    Real s = 0;
    for (std::size_t e = begin[j]; e < begin[j + 1]; ++e) s += value[e] * x[column[e]];
    return s;
  }
};

template <class Real>
class Capacitance {
 public:
  using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

  // rows: the r_j; v: the v_j; constant: the coefficient c of the term c 1 1ᵀ (0 for none);
  // column(i, support, out) writes B⁻¹ u_i at the indices `support` into out and returns the
  // sum of all its n values, read only when constant ≠ 0 (u_i = e_{r_i} for i < k, the
  // constant vector for i = k).
  template <class Column>
  void build(std::ptrdiff_t n, const std::vector<std::ptrdiff_t>& rows, const SparseRows<Real>& v, Real constant,
             Column&& column) {
    n_ = n;
    rows_ = rows;
    v_ = v;
    constant_ = constant;
    const int k = int(rows.size()), m = k + (constant != 0 ? 1 : 0);
    if (v.rows() != rows.size()) fail("capacitance: {} rows replaced but {} differences given", k, v.rows());
    support_ = v.column;  // the nodes V reads, and where each entry of V finds its node there
    std::sort(support_.begin(), support_.end());
    support_.erase(std::unique(support_.begin(), support_.end()), support_.end());
    position_.resize(v.column.size());
    for (std::size_t e = 0; e < v.column.size(); ++e)
      position_[e] = std::size_t(std::lower_bound(support_.begin(), support_.end(), v.column[e]) - support_.begin());
    Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> C = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>::Identity(m, m);
    gathered_.resize(support_.size());
    for (int i = 0; i < m; ++i) {
      const Real total = column(i, support_, gathered_.data());
      for (int j = 0; j < k; ++j)
        for (std::size_t e = v.begin[std::size_t(j)]; e < v.begin[std::size_t(j) + 1]; ++e)
          C(j, i) += v.value[e] * gathered_[position_[e]];
      if (m > k) C(k, i) += constant * total;
    }
    lu_.compute(C);
    for (int i = 0; i < m; ++i)
      if (!(std::abs(lu_.matrixLU()(i, i)) > 0)) fail("capacitance: the matrix of {} replaced rows is singular", k);
    t_.resize(m);
    y_.resize(m);
    unit_.assign(std::size_t(n), Real(0));
    column_.assign(std::size_t(n), Real(0));
  }

  // x = A⁻¹ b (x and b may not alias); solve_b(in, out) applies B⁻¹ to n values.
  template <class SolveB>
  void solve(const Real* b, Real* x, SolveB&& solve_b) {
    const int k = int(rows_.size()), m = int(t_.size());
    solve_b(b, x);
    for (int j = 0; j < k; ++j) t_[j] = v_.dot(std::size_t(j), x);
    if (m > k) t_[k] = constant_ * sum(x);
    y_ = lu_.solve(t_);  // into the sized y_: no allocation
    std::fill(unit_.begin(), unit_.end(), m > k ? y_[k] : Real(0));
    for (int j = 0; j < k; ++j) unit_[std::size_t(rows_[std::size_t(j)])] += y_[j];
    solve_b(unit_.data(), column_.data());
    for (std::ptrdiff_t q = 0; q < n_; ++q) x[q] -= column_[std::size_t(q)];
  }

 private:
  Real sum(const Real* v) const {
    Real s = 0;
    for (std::ptrdiff_t q = 0; q < n_; ++q) s += v[q];
    return s;
  }

  std::ptrdiff_t n_ = 0;
  std::vector<std::ptrdiff_t> rows_;
  SparseRows<Real> v_;
  Real constant_ = 0;
  std::vector<std::ptrdiff_t> support_;
  std::vector<std::size_t> position_;
  std::vector<Real> gathered_;
  Eigen::PartialPivLU<Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>> lu_;
  std::vector<Real> unit_, column_;  // work vectors: a solve allocates nothing
  Vector t_, y_;
};

// The columns B⁻¹ e_r of one operator B on a grid of n[0] × n[1] × n[2] cells (solver order, i
// fastest), each kept on a window of cells around the rows, up to a number of bytes: the
// columns() of Capacitance::build for rows that move. The window is the box of the nodes the
// capacitance matrix reads, grown on each side by its own size, so that it holds the rows of
// every placement that shares a row with the one it was made for; a placement outside it
// starts a new window. When full, the columns unused for longest go first.
template <int dim, class Real>
class ColumnCache {
 public:
  ColumnCache(Box<dim> cells, std::size_t max_bytes) : cells_(cells), max_bytes_(max_bytes) {}

  // Makes the window hold the nodes `support`, a new one if it does not; false if the columns of
  // `count` rows on it would exceed the bytes allowed (then none are kept).
  bool prepare(const std::vector<std::ptrdiff_t>& support, std::size_t count) {
    Box<dim> need;
    need.lo = cells_.hi;
    need.hi = {0, 0, 0};
    for (std::ptrdiff_t m : support) {
      const auto c = cells_.cell(m);
      for (int d = 0; d < 3; ++d) {
        need.lo[d] = std::min(need.lo[d], c[d]);
        need.hi[d] = std::max(need.hi[d], c[d] + 1);
      }
    }
    bool inside = !columns_.empty();
    for (int d = 0; d < 3; ++d) inside = inside && need.lo[d] >= window_.lo[d] && need.hi[d] <= window_.hi[d];
    if (!inside) {
      columns_.clear();
      for (int d = 0; d < 3; ++d) {
        const int grow = need.size(d);
        window_.lo[d] = std::max(0, need.lo[d] - grow);
        window_.hi[d] = std::min(cells_.hi[d], need.hi[d] + grow);
      }
    }
    ++generation_;
    return count * std::size_t(window_.count()) * sizeof(Real) <= max_bytes_;
  }

  // Writes B⁻¹ e_r (r < 0: B⁻¹ 1) at `support` into out and returns its sum; solve_b(in, out)
  // applies B⁻¹ to n values, called only for a column not kept. keep = false solves and keeps
  // nothing (rows held for good: their capacitance matrix is built once).
  template <class SolveB>
  Real gather(std::ptrdiff_t r, const std::vector<std::ptrdiff_t>& support, Real* out, SolveB&& solve_b, bool keep = true) {
    auto found = columns_.find(r);
    if (found == columns_.end()) {
      const std::size_t n = std::size_t(cells_.count());
      if (unit_.size() != n) unit_.assign(n, Real(0));  // kept zero between columns
      if (r < 0) std::fill(unit_.begin(), unit_.end(), Real(1));
      else unit_[std::size_t(r)] = 1;
      full_.resize(n);
      solve_b(unit_.data(), full_.data());
      if (r < 0) std::fill(unit_.begin(), unit_.end(), Real(0));
      else unit_[std::size_t(r)] = 0;
      Real total = 0;
      for (Real x : full_) total += x;
      if (!keep) {
        for (std::size_t s = 0; s < support.size(); ++s) out[s] = full_[std::size_t(support[s])];
        return total;
      }
      make_room();
      found = columns_.emplace(r, Column{}).first;
      Column& c = found->second;
      c.sum = total;
      c.values.resize(std::size_t(window_.count()));
      std::size_t q = 0;
      for_each_cell(window_, [&](int i, int j, int k) { c.values[q++] = full_[std::size_t(cells_.index(i, j, k))]; });
    }
    Column& c = found->second;
    c.used = generation_;
    for (std::size_t s = 0; s < support.size(); ++s) out[s] = c.values[std::size_t(in_window(support[s]))];
    return c.sum;
  }

  // The columns kept.
  std::size_t size() const { return columns_.size(); }
  // How many of the columns of `rows` (and of the constant vector, if asked) are not kept:
  // the solves with B a build would cost.
  std::size_t missing(const std::vector<std::ptrdiff_t>& rows, bool constant) const {
    std::size_t count = constant && !columns_.count(-1) ? 1 : 0;
    for (std::ptrdiff_t r : rows) count += columns_.count(r) ? 0 : 1;
    return count;
  }

 private:
  struct Column {
    std::vector<Real> values;  // on the window
    Real sum = 0;
    long used = 0;
  };

  std::ptrdiff_t in_window(std::ptrdiff_t m) const {
    const auto c = cells_.cell(m);
    return window_.index(c[0], c[1], c[2]);
  }
  // Drops the columns the current build has not used, oldest first, until one more fits.
  void make_room() {
    const std::size_t bytes = std::size_t(window_.count()) * sizeof(Real);
    while (!columns_.empty() && (columns_.size() + 1) * bytes > max_bytes_) {
      auto oldest = columns_.begin();
      for (auto it = columns_.begin(); it != columns_.end(); ++it)
        if (it->second.used < oldest->second.used) oldest = it;
      if (oldest->second.used == generation_) return;  // all in use: prepare() said they fit
      columns_.erase(oldest);
    }
  }

  Box<dim> cells_;  // the operator's, from 0
  std::size_t max_bytes_;
  Box<dim> window_;
  std::unordered_map<std::ptrdiff_t, Column> columns_;
  long generation_ = 0;
  std::vector<Real> unit_, full_;
};

}  // namespace dfsi::linalg
