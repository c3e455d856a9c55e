#pragma once
// Orientation of a rigid body, chosen by dimension: an angle about z in 2D, a unit quaternion
// (the Euler parameters (4-18)–(4-21)) in 3D. Both map body coordinates to world ones, give
// the rate of change for a body-frame angular velocity ((4-24) in 3D) and renormalise.
#include <Eigen/Geometry>

#include <cmath>

#include "dfsi/geometry/traits.hpp"

namespace dfsi::rigid {

template <int dim, class Real = double>
class Orientation;

template <class Real>
class Orientation<2, Real> {
 public:
  using Coefficients = Eigen::Matrix<Real, 1, 1>;  // what the BDF integrates
  Orientation() = default;
  explicit Orientation(Real angle) : angle_(angle) {}

  Real angle() const { return angle_; }
  Vec<2, Real> to_world(const Vec<2, Real>& body) const {
    const Real c = std::cos(angle_), s = std::sin(angle_);
    return Vec<2, Real>(c * body[0] - s * body[1], s * body[0] + c * body[1]);
  }
  Vec<2, Real> to_body(const Vec<2, Real>& world) const {
    const Real c = std::cos(angle_), s = std::sin(angle_);
    return Vec<2, Real>(c * world[0] + s * world[1], -s * world[0] + c * world[1]);
  }
  // In 2D the body and world angular velocities coincide.
  geometry::AngularVector<2, Real> to_world(const geometry::AngularVector<2, Real>& w) const { return w; }
  geometry::AngularVector<2, Real> to_body(const geometry::AngularVector<2, Real>& w) const { return w; }

  Coefficients coefficients() const { return Coefficients(angle_); }
  static Orientation from_coefficients(const Coefficients& c) { return Orientation(c[0]); }
  static Coefficients rate(const Coefficients&, const geometry::AngularVector<2, Real>& w_body) { return w_body; }

 private:
  Real angle_ = 0;
};

template <class Real>
class Orientation<3, Real> {
 public:
  using Coefficients = Eigen::Matrix<Real, 4, 1>;  // (ε1, ε2, ε3, η)
  Orientation() = default;
  explicit Orientation(const Eigen::Quaternion<Real>& q) : q_(q.normalized()) {}

  // Goldstein's x-convention (z, x', z''), the angles of (4-16)–(4-21).
  static Orientation from_euler(Real phi, Real theta, Real psi) {
    using A = Eigen::AngleAxis<Real>;
    return Orientation(
        Eigen::Quaternion<Real>(A(phi, Vec<3, Real>::UnitZ()) * A(theta, Vec<3, Real>::UnitX()) * A(psi, Vec<3, Real>::UnitZ())));
  }
  // (φ, θ, ψ) with θ in [0, π].
  Vec<3, Real> euler() const {
    const Vec<3, Real> a = q_.toRotationMatrix().eulerAngles(2, 0, 2);
    Vec<3, Real> e(a[0], a[1], a[2]);
    if (e[1] < 0) e = Vec<3, Real>(e[0] + Real(M_PI), -e[1], e[2] + Real(M_PI));
    return e;
  }
  const Eigen::Quaternion<Real>& quaternion() const { return q_; }
  // (4-23) is the transpose of this matrix (it maps world-parallel axes to body axes).
  Eigen::Matrix<Real, 3, 3> body_to_world() const { return q_.toRotationMatrix(); }

  Vec<3, Real> to_world(const Vec<3, Real>& body) const { return q_ * body; }
  Vec<3, Real> to_body(const Vec<3, Real>& world) const { return q_.conjugate() * world; }

  Coefficients coefficients() const { return Coefficients(q_.x(), q_.y(), q_.z(), q_.w()); }
  // Renormalised after each update, as the thesis does after (4-24).
  static Orientation from_coefficients(const Coefficients& c) {
    return Orientation(Eigen::Quaternion<Real>(c[3], c[0], c[1], c[2]));
  }
  // (4-24): d(ε, η)/dt = ½ q ⊗ (ω_body, 0)
  static Coefficients rate(const Coefficients& c, const Vec<3, Real>& w) {
    const Real e1 = c[0], e2 = c[1], e3 = c[2], eta = c[3];
    return Real(0.5) * Coefficients(eta * w[0] - e3 * w[1] + e2 * w[2], e3 * w[0] + eta * w[1] - e1 * w[2],
                                    -e2 * w[0] + e1 * w[1] + eta * w[2], -e1 * w[0] - e2 * w[1] - e3 * w[2]);
  }

 private:
  // The identity as (w, x, y, z): Quaternion::Identity() in a default member initializer is left
  // undefined at link time by GCC 12 when first instantiated inside a generic lambda.
  Eigen::Quaternion<Real> q_{Real(1), Real(0), Real(0), Real(0)};
};

}  // namespace dfsi::rigid
