#pragma once
// A shape given by samples of its signed distance (positive inside) on a regular grid of
// nodes in body coordinates, interpolated multilinearly: for bodies without a formula
// (scanned cells, CAD). The body origin must be the centroid and the body axes its principal
// axes (the rigid-body equations are written there); the constructor checks both from the
// samples and says how far off they are. The samples are shared between copies.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Eigenvalues>

#include "dfsi/core/error.hpp"
#include "dfsi/geometry/traits.hpp"

namespace dfsi::geometry {

template <int dim, class Real = double>
class DistanceGrid {
 public:
  // values[i + n0 (j + n1 k)] is the signed distance at lower + (i, j, k) spacing.
  DistanceGrid(const Vec<dim, Real>& lower, Real spacing, const std::array<int, dim>& nodes, std::vector<Real> values)
      : lower_(lower), spacing_(spacing), nodes_(nodes) {
    long count = 1;
    for (int d = 0; d < dim; ++d) {
      if (nodes[d] < 2) fail("distance grid: at least 2 nodes per axis, got {} along {}", nodes[d], "xyz"[d]);
      count *= nodes[d];
    }
    if (!(spacing > 0)) fail("distance grid: the spacing must be positive, got {}", spacing);
    if (long(values.size()) != count) fail("distance grid: {} values for {} nodes", values.size(), count);
    values_ = std::make_shared<const std::vector<Real>>(std::move(values));
    measure();
  }

  // Samples a distance function (e.g. another shape's signed_distance) on the given nodes.
  static DistanceGrid sampled(const std::function<Real(const Vec<dim, Real>&)>& distance, const Vec<dim, Real>& lower,
                              Real spacing, const std::array<int, dim>& nodes) {
    std::vector<Real> v;
    for_each_node(nodes, [&](const std::array<int, 3>& n) { v.push_back(distance(node(lower, spacing, n))); });
    return DistanceGrid(lower, spacing, nodes, std::move(v));
  }

  // Multilinear within the grid; outside, the value at the nearest grid point minus the
  // distance to the grid (so that points beyond the samples count as outside).
  Real signed_distance(const Vec<dim, Real>& x) const {
    std::array<int, dim> cell;
    std::array<Real, dim> w;
    Real beyond = 0;
    for (int d = 0; d < dim; ++d) {
      const Real top = lower_[d] + spacing_ * (nodes_[d] - 1);
      const Real clamped = std::min(std::max(x[d], lower_[d]), top);
      beyond += (x[d] - clamped) * (x[d] - clamped);
      const Real s = (clamped - lower_[d]) / spacing_;
      cell[d] = std::min(int(s), nodes_[d] - 2);
      w[d] = s - cell[d];
    }
    Real value = 0;
    for (int corner = 0; corner < (1 << dim); ++corner) {
      Real weight = 1;
      long index = 0, stride = 1;
      for (int d = 0; d < dim; ++d) {
        const int up = (corner >> d) & 1;
        weight *= up ? w[d] : 1 - w[d];
        index += stride * (cell[d] + up);
        stride *= nodes_[d];
      }
      value += weight * (*values_)[std::size_t(index)];
    }
    return value - std::sqrt(beyond);
  }
  Real surface(const Vec<dim, Real>& x) const { return signed_distance(x); }
  Real surface_length() const { return 1; }  // f is the signed distance
  Vec<dim, Real> half_extent() const { return half_extent_; }
  Real volume() const { return volume_; }
  Inertia<dim, Real> principal_inertia(Real density) const { return density * unit_inertia_; }

 private:
  template <class F>
  static void for_each_node(const std::array<int, dim>& nodes, F&& f) {
    std::array<int, 3> n{0, 0, 0};
    const int nz = dim == 3 ? nodes[dim - 1] : 1;
    for (n[2] = 0; n[2] < nz; ++n[2])
      for (n[1] = 0; n[1] < nodes[1]; ++n[1])
        for (n[0] = 0; n[0] < nodes[0]; ++n[0]) f(n);
  }
  static Vec<dim, Real> node(const Vec<dim, Real>& lower, Real spacing, const std::array<int, 3>& n) {
    Vec<dim, Real> x;
    for (int d = 0; d < dim; ++d) x[d] = lower[d] + spacing * n[d];
    return x;
  }

  // Volume, centroid, inertia and extent from the samples, each node weighted by the volume
  // fraction of its cell that the distance puts inside (a linear ramp over one spacing).
  void measure() {
    const Real cell = std::pow(spacing_, Real(dim));
    Vec<dim, Real> first = Vec<dim, Real>::Zero(), lo = Vec<dim, Real>::Zero(), hi = Vec<dim, Real>::Zero();
    Eigen::Matrix<Real, dim, dim> second = Eigen::Matrix<Real, dim, dim>::Zero();
    volume_ = 0;
    std::size_t m = 0;
    for_each_node(nodes_, [&](const std::array<int, 3>& n) {
      const Real fraction = std::min(Real(1), std::max(Real(0), Real(0.5) + (*values_)[m++] / spacing_));
      if (fraction == 0) return;
      const Vec<dim, Real> x = node(lower_, spacing_, n);
      volume_ += fraction * cell;
      first += fraction * cell * x;
      second += fraction * cell * x * x.transpose();
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    });
    if (!(volume_ > 0)) fail("distance grid: no sample is inside the body (the distance is positive inside)");
    half_extent_ = lo.cwiseAbs().cwiseMax(hi.cwiseAbs()) + Vec<dim, Real>::Constant(spacing_);
    const Vec<dim, Real> centroid = first / volume_;
    if (centroid.norm() > spacing_)
      fail(
          "distance grid: the centroid of the samples is at ({:.4g}, {:.4g}{}), more than a spacing from the body "
          "origin; shift the grid's lower corner by minus that",
          centroid[0], centroid[1], dim == 3 ? fmt::format(", {:.4g}", centroid[dim - 1]) : std::string());
    const Eigen::Matrix<Real, dim, dim> J =
        second.trace() * Eigen::Matrix<Real, dim, dim>::Identity() - second;  // inertia for unit density
    if constexpr (dim == 2) {
      unit_inertia_[0] = second.trace();
    } else {
      const Real off = std::max({std::abs(J(0, 1)), std::abs(J(0, 2)), std::abs(J(1, 2))});
      if (off > Real(1e-3) * J.trace())
        fail(
            "distance grid: the body axes are not principal axes (largest product of inertia {:.3g} of trace "
            "{:.3g}); rotate the samples to the principal axes",
            off, J.trace());
      unit_inertia_ = J.diagonal();
    }
  }

  Vec<dim, Real> lower_;
  Real spacing_;
  std::array<int, dim> nodes_;
  std::shared_ptr<const std::vector<Real>> values_;
  Real volume_ = 0;
  Vec<dim, Real> half_extent_;
  Inertia<dim, Real> unit_inertia_;
};

}  // namespace dfsi::geometry
