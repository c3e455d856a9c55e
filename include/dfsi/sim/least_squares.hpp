#pragma once
// Ghost values by weighted least squares (thesis section 3.1.4.2): a polynomial of degree 1 or 2
// in the offset from the closest interface point x_b is fitted to the values at a cloud of fluid
// nodes near x_b, meeting the boundary condition at x_b exactly (Dirichlet: its value; Neumann:
// its normal derivative), and evaluated at the node. The result is linear in the data:
//   u(x) ≈ Σ_j w_j u_j + w_b g,
// so the weights can enter a linear system as a row (ghost nodes) or be applied to known values.
//
// The fit minimises Σ_j ω_j (p(x_j) − u_j)² subject to the condition L p = g. Its KKT matrix
// K = [BᵀΩB L; Lᵀ 0] is symmetric, so the value at x is sᵀ[BᵀΩu; g] with K s = [b(x); 0]: one
// small solve per node gives every weight, w_j = ω_j (B s)_j and w_b = s_last.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "dfsi/core/error.hpp"
#include "dfsi/sim/level_set.hpp"

namespace dfsi::sim {

enum class Condition { Dirichlet, Neumann };

struct ExtrapolationOptions {
  int degree = 2;              // of the polynomial basis: 1 (linear) or 2 (quadratic)
  double cloud_radius = 3.0;   // of the cloud around x_b, in cells
};

// The number of monomials of total degree ≤ degree in dim variables.
template <int dim>
constexpr int basis_size(int degree) {
  return degree == 1 ? dim + 1 : (dim + 1) * (dim + 2) / 2;
}

template <int dim, class Real = double>
class LeastSquares {
 public:
  using Point = Vec<dim, Real>;

  LeastSquares(const ExtrapolationOptions& options, Real h) : options_(options), h_(h) {
    if (options.degree != 1 && options.degree != 2)
      fail("sim: the least-squares basis has degree 1 or 2, not {}", options.degree);
    if (!(options.cloud_radius > 1))
      fail("sim: the least-squares cloud radius must exceed one cell, got {} cells", options.cloud_radius);
    if (!(h > 0)) fail("sim: the grid spacing must be positive, got {}", h);
    n_ = options.degree == 1 ? basis_size<dim>(1) : basis_size<dim>(2);
    lu_.setThreshold(Real(1e-10));  // relative to the largest pivot: a nearly degenerate cloud is singular
  }

  Real radius() const { return Real(options_.cloud_radius) * h_; }
  int basis() const { return n_; }
  // The fewest cloud points that can determine the fit besides the condition.
  int minimum_cloud() const { return n_ - 1; }

  // The weights of the cloud values (one per point, into `weights`) and, returned, the weight of
  // the boundary datum g, for the value at x. Fails, naming x, when the cloud cannot determine
  // the polynomial (too few fluid nodes: bodies touching, or a gap narrower than the cloud).
  Real weights(const Point& x, const SurfacePoint<dim, Real>& b, Condition condition, const std::vector<Point>& cloud,
               std::vector<Real>& weights) {
    const int m = int(cloud.size());
    if (m < minimum_cloud())
      fail("sim: the ghost extrapolation at ({}) has {} fluid nodes within {} cells of the interface, needs {}: "
           "bodies touching or too close for a sharp interface (section 4.2.2), use SPM",
           coordinates(x), m, options_.cloud_radius, minimum_cloud());
    B_.resize(m, n_);
    omega_.resize(m);
    const Real R2 = radius() * radius();
    for (int j = 0; j < m; ++j) {
      const Point offset = cloud[std::size_t(j)] - b.point;
      const Real q = std::max(Real(0), 1 - offset.squaredNorm() / R2);
      omega_[j] = q * q;  // smooth, largest near x_b, zero at the cloud's edge
      monomials(Point(offset / h_), B_.row(j));
    }
    K_.setZero(n_ + 1, n_ + 1);
    K_.topLeftCorner(n_, n_) = B_.transpose() * omega_.asDiagonal() * B_;
    Eigen::Matrix<Real, Eigen::Dynamic, 1> L(n_);
    if (condition == Condition::Dirichlet) {
      monomials(Point::Zero(), L);
    } else {
      gradients(b.normal, L);
      L /= h_;  // d/dn in world units of the monomials of (x − x_b)/h
    }
    K_.col(n_).head(n_) = L;
    K_.row(n_).head(n_) = L.transpose();
    rhs_.setZero(n_ + 1);
    monomials(Point((x - b.point) / h_), rhs_.head(n_));
    lu_.compute(K_);
    if (!lu_.isInvertible())
      fail("sim: the ghost extrapolation at ({}) is singular: its {} fluid nodes do not determine a degree-{} "
           "polynomial (bodies touching or too close for a sharp interface, section 4.2.2; use SPM)",
           coordinates(x), m, options_.degree);
    s_ = lu_.solve(rhs_);
    const Eigen::Matrix<Real, Eigen::Dynamic, 1> Bs = B_ * s_.head(n_);
    weights.resize(std::size_t(m));
    for (int j = 0; j < m; ++j) weights[std::size_t(j)] = omega_[j] * Bs[j];
    return s_[n_];
  }

 private:
  static std::string coordinates(const Point& x) {
    std::string s;
    for (int d = 0; d < dim; ++d) s += (d ? ", " : "") + std::to_string(x[d]);
    return s;
  }

  // 1, ξ_d, then (degree 2) ξ_d ξ_e for d ≤ e.
  template <class Row>
  void monomials(const Point& xi, Row&& row) const {
    int c = 0;
    row[c++] = 1;
    for (int d = 0; d < dim; ++d) row[c++] = xi[d];
    if (options_.degree == 2)
      for (int d = 0; d < dim; ++d)
        for (int e = d; e < dim; ++e) row[c++] = xi[d] * xi[e];
  }
  // n · ∇ of each monomial at ξ = 0: only the linear ones survive.
  template <class Row>
  void gradients(const Point& n, Row&& row) const {
    row.setZero();
    for (int d = 0; d < dim; ++d) row[1 + d] = n[d];
  }

  ExtrapolationOptions options_;
  Real h_;
  int n_;
  Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> B_, K_;
  Eigen::Matrix<Real, Eigen::Dynamic, 1> omega_, rhs_, s_;
  Eigen::FullPivLU<Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>> lu_;
};

}  // namespace dfsi::sim
