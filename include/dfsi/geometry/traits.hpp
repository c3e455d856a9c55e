#pragma once
// What differs between 2D and 3D bodies, chosen by trait rather than by #if: one rotational
// degree of freedom (about z) in 2D, three in 3D.
#include "dfsi/core/box.hpp"

namespace dfsi::geometry {

template <int dim>
constexpr int rotational_dofs = dim == 2 ? 1 : 3;

// Angular velocities, torques and principal moments of inertia.
template <int dim, class Real = double>
using Inertia = Eigen::Matrix<Real, rotational_dofs<dim>, 1>;
template <int dim, class Real = double>
using AngularVector = Eigen::Matrix<Real, rotational_dofs<dim>, 1>;
template <int dim, class Real = double>
using AngularMatrix = Eigen::Matrix<Real, rotational_dofs<dim>, rotational_dofs<dim>>;

// ω × r: in 2D ω is the z component alone.
template <class Real>
Vec<2, Real> cross(const AngularVector<2, Real>& w, const Vec<2, Real>& r) {
  return Vec<2, Real>(-w[0] * r[1], w[0] * r[0]);
}
template <class Real>
Vec<3, Real> cross(const AngularVector<3, Real>& w, const Vec<3, Real>& r) {
  return w.cross(r);
}
// r × F: the torque of a force; a scalar (as a 1-vector) in 2D.
template <class Real>
AngularVector<2, Real> moment(const Vec<2, Real>& r, const Vec<2, Real>& f) {
  return AngularVector<2, Real>(r[0] * f[1] - r[1] * f[0]);
}
template <class Real>
AngularVector<3, Real> moment(const Vec<3, Real>& r, const Vec<3, Real>& f) {
  return r.cross(f);
}

// The inertia tensor of a unit mass at r about the origin, |r|² 1 − r rᵀ (r² in 2D): the
// torque r × (ω × r) of a unit force density moving with the body is this times ω.
template <class Real>
AngularMatrix<2, Real> point_inertia(const Vec<2, Real>& r) {
  return AngularMatrix<2, Real>::Constant(r.squaredNorm());
}
template <class Real>
AngularMatrix<3, Real> point_inertia(const Vec<3, Real>& r) {
  return r.squaredNorm() * AngularMatrix<3, Real>::Identity() - r * r.transpose();
}

}  // namespace dfsi::geometry
