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
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "dfsi/core/error.hpp"
#include "dfsi/sim/level_set.hpp"

namespace dfsi::sim {

// None: a plain fit of the cloud, for a value the wall condition does not fix (the wall
// pressure of a traction, where ∂p/∂n holds a viscous term).
enum class Condition { Dirichlet, Neumann, None };

struct ExtrapolationOptions {
  int degree = 2;             // of the polynomial basis: 1 (linear) or 2 (quadratic)
  double cloud_radius = 3.0;  // of the cloud around x_b, in cells
  // the largest Σ |w_j| of a ghost value before the fit falls back to the linear basis, then to
  // the wall's value (conditioned_fit.hpp)
  double amplification_limit = 10;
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
  // The fewest cloud points that can determine the fit besides a condition.
  int minimum_cloud() const { return n_ - 1; }

  // Fits the cloud with the condition at b (the fit the evaluations below read); false when the
  // cloud cannot determine the polynomial: too few fluid nodes, or nodes that lie so that the
  // system is singular (bodies touching, or a gap narrower than the cloud).
  bool fit(const SurfacePoint<dim, Real>& b, Condition condition, const std::vector<Point>& cloud) {
    const int m = int(cloud.size());
    if (m < minimum_cloud()) return false;
    B_.resize(m, n_);
    omega_.resize(m);
    const Real R2 = radius() * radius();
    for (int j = 0; j < m; ++j) {
      const Point offset = cloud[std::size_t(j)] - b.point;
      const Real q = std::max(Real(0), 1 - offset.squaredNorm() / R2);
      omega_[j] = q * q;  // smooth, largest near x_b, zero at the cloud's edge
      monomials(Point(offset / h_), B_.row(j));
    }
    origin_ = b.point;
    constrained_ = condition != Condition::None;
    const int size = n_ + (constrained_ ? 1 : 0);
    K_.setZero(size, size);
    K_.topLeftCorner(n_, n_) = B_.transpose() * omega_.asDiagonal() * B_;
    if (constrained_) {
      constraint_.resize(n_);
      if (condition == Condition::Dirichlet) {
        monomials(Point::Zero(), constraint_);
      } else {
        gradients(b.normal, constraint_);
        constraint_ /= h_;  // d/dn in world units of the monomials of (x − x_b)/h
      }
      K_.col(n_).head(n_) = constraint_;
      K_.row(n_).head(n_) = constraint_.transpose();
    }
    lu_.compute(K_);
    return lu_.isInvertible();
  }

  // The weights of the cloud values (one per point, into `weights`) and, returned, the weight of
  // the boundary datum g, for the value at x of the last fit.
  Real value_weights(const Point& x, std::vector<Real>& weights) {
    target_.resize(n_);
    monomials(Point((x - origin_) / h_), target_);
    return solve(weights);
  }
  // Likewise for ∂/∂x_d of the last fit at x_b itself, d = 0 … dim−1 (the wall gradient a
  // traction needs); one factorisation serves all of them.
  void wall_gradient_weights(std::array<std::vector<Real>, dim>& weights, std::array<Real, dim>& boundary) {
    for (int d = 0; d < dim; ++d) {
      target_.setZero(n_);
      target_[1 + d] = 1 / h_;  // only the linear monomial ξ_d has a slope at ξ = 0
      boundary[std::size_t(d)] = solve(weights[std::size_t(d)]);
    }
  }

  // fit() and value_weights() in one, failing, naming x, where the cloud cannot determine the fit.
  Real weights(const Point& x, const SurfacePoint<dim, Real>& b, Condition condition, const std::vector<Point>& cloud,
               std::vector<Real>& weights) {
    if (!fit(b, condition, cloud)) undetermined(x, int(cloud.size()));
    return value_weights(x, weights);
  }

  // The weights of ∇² of the last fit, anywhere: the quadratic
  // basis has a constant Laplacian, the linear one none (all weights 0).
  Real laplacian_weights(std::vector<Real>& weights) {
    target_.setZero(n_);
    if (options_.degree == 2) {
      int c = 1 + dim;
      for (int d = 0; d < dim; ++d)
        for (int e = d; e < dim; ++e, ++c)
          if (d == e) target_[c] = 2 / (h_ * h_);
    }
    return solve(weights);
  }

 private:
  [[noreturn]] void undetermined(const Point& x, int m) const {
    if (m < minimum_cloud())
      fail(
          "sim: the ghost extrapolation at ({}) has {} fluid nodes within {} cells of the interface, needs {}: "
          "bodies touching or too close for a sharp interface (section 4.2.2)",
          coordinates(x), m, options_.cloud_radius, minimum_cloud());
    fail(
        "sim: the ghost extrapolation at ({}) is singular: its {} fluid nodes do not determine a degree-{} "
        "polynomial (bodies touching or too close for a sharp interface, section 4.2.2)",
        coordinates(x), m, options_.degree);
  }

  // The weights of the functional target_ of the fitted polynomial, per cloud point; returns w_b
  // (0 without a condition).
  Real solve(std::vector<Real>& weights) {
    rhs_.setZero(K_.rows());
    rhs_.head(n_) = target_;
    s_ = lu_.solve(rhs_);
    Bs_ = B_ * s_.head(n_);
    weights.resize(std::size_t(B_.rows()));
    for (Eigen::Index j = 0; j < B_.rows(); ++j) weights[std::size_t(j)] = omega_[j] * Bs_[j];
    return constrained_ ? s_[n_] : Real(0);
  }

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
  bool constrained_ = true;
  Point origin_ = Point::Zero();  // x_b of the last fit
  Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic> B_, K_;
  Eigen::Matrix<Real, Eigen::Dynamic, 1> omega_, rhs_, s_, target_, constraint_, Bs_;
  Eigen::FullPivLU<Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>> lu_;
};

}  // namespace dfsi::sim
