#pragma once
// Discrete operators of the collocated cell-centred scheme (DESIGN decision 1): face gradients
// and the divergence of face-normal velocities form the compact Laplacian of the exact
// projection; cell gradients are the average of the two face gradients (central differences
// through the ghost cells, so the ghost rules carry the boundary conditions).
#include <array>
#include <type_traits>

#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"

namespace dfsi::ops {

template <int dim, class Real>
using Field = grid::Field<dim, Real>;

// Face fields are std::array<Field, dim>, whose size_t extent cannot deduce `int dim`: take
// them in a non-deduced context and let the grid or field argument fix dim.
template <int dim, class Real>
using Faces = typename std::common_type<grid::FaceField<dim, Real>>::type;

// g(face) = (p(c) − p(c − e_d)) / h_d on every face normal to `axis` (box of g).
template <int dim, class Real>
void face_gradient(const Field<dim, Real>& p, int axis, Real h, Field<dim, Real>& g) {
  const std::ptrdiff_t s = p.stride(axis);
  const Real inv_h = 1 / h;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    const std::ptrdiff_t c = p.index(i, j, k);
    g(i, j, k) = (p[c] - p[c - s]) * inv_h;
  });
}

// g(c) = (p(c + e_d) − p(c − e_d)) / (2 h_d) on the cells of g's box.
template <int dim, class Real>
void cell_gradient(const Field<dim, Real>& p, int axis, Real h, Field<dim, Real>& g) {
  const std::ptrdiff_t s = p.stride(axis);
  const Real inv_2h = Real(0.5) / h;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    const std::ptrdiff_t c = p.index(i, j, k);
    g(i, j, k) = (p[c + s] - p[c - s]) * inv_2h;
  });
}

// Face value as the mean of the two cells beside the face.
template <int dim, class Real>
void face_average(const Field<dim, Real>& u, int axis, Field<dim, Real>& f) {
  const std::ptrdiff_t s = u.stride(axis);
  for_each_cell(f.box(), [&](int i, int j, int k) {
    const std::ptrdiff_t c = u.index(i, j, k);
    f(i, j, k) = Real(0.5) * (u[c] + u[c - s]);
  });
}

// div(c) = Σ_d (U_d(c + e_d) − U_d(c)) / h_d on the cells of `div`.
template <int dim, class Real>
void divergence(const Faces<dim, Real>& u, const grid::Grid<dim, Real>& g, Field<dim, Real>& div) {
  div.fill(0);
  for (int d = 0; d < dim; ++d) {
    const std::ptrdiff_t s = u[d].stride(d);
    const Real inv_h = 1 / g.spacing(d);
    for_each_cell(div.box(), [&](int i, int j, int k) {
      const std::ptrdiff_t f = u[d].index(i, j, k);
      div(i, j, k) += (u[d][f + s] - u[d][f]) * inv_h;
    });
  }
}

// Conservative convection ∇·(U φ) with the face-normal (discretely divergence-free)
// velocities U and central face values of φ: second order, and it conserves kinetic energy.
template <int dim, class Real>
void convection(const Field<dim, Real>& phi, const Faces<dim, Real>& u, const grid::Grid<dim, Real>& g, Field<dim, Real>& out) {
  out.fill(0);
  for (int d = 0; d < dim; ++d) {
    const std::ptrdiff_t sp = phi.stride(d), su = u[d].stride(d);
    const Real half_inv_h = Real(0.5) / g.spacing(d);
    for_each_cell(out.box(), [&](int i, int j, int k) {
      const std::ptrdiff_t c = phi.index(i, j, k), f = u[d].index(i, j, k);
      const Real high = u[d][f + su] * (phi[c] + phi[c + sp]);
      const Real low = u[d][f] * (phi[c - sp] + phi[c]);
      out(i, j, k) += (high - low) * half_inv_h;
    });
  }
}

}  // namespace dfsi::ops
