#pragma once
// A scalar array over a box with ghost layers: cell fields (ghosts for the stencils) and face
// fields (a box grown by one along the face normal, no ghosts) share it. Storage is i fastest.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "dfsi/core/box.hpp"

namespace dfsi::grid {

template <int dim, class Real = double>
class Field {
 public:
  Field() = default;
  Field(const Box<dim>& box, int ghost) : box_(box), ghost_(ghost) {
    const int gz = dim == 3 ? ghost : 0;
    const std::ptrdiff_t nx = box.size(0) + 2 * ghost, ny = box.size(1) + 2 * ghost, nz = box.size(2) + 2 * gz;
    stride_[0] = 1;
    stride_[1] = nx;
    stride_[2] = nx * ny;
    offset_ = (ghost - box.lo[0]) + (ghost - box.lo[1]) * stride_[1] + (gz - box.lo[2]) * stride_[2];
    data_.assign(nx * ny * nz, Real(0));
  }

  std::ptrdiff_t index(int i, int j, int k = 0) const { return offset_ + i + j * stride_[1] + k * stride_[2]; }
  Real& operator()(int i, int j, int k = 0) { return data_[index(i, j, k)]; }
  Real operator()(int i, int j, int k = 0) const { return data_[index(i, j, k)]; }
  Real& operator[](std::ptrdiff_t n) { return data_[n]; }
  Real operator[](std::ptrdiff_t n) const { return data_[n]; }

  // Distance in storage between neighbours along `axis` (0 for the unused third axis in 2D).
  std::ptrdiff_t stride(int axis) const { return axis < dim ? stride_[axis] : 0; }
  const Box<dim>& box() const { return box_; }
  int ghost() const { return ghost_; }
  Real* data() { return data_.data(); }
  const Real* data() const { return data_.data(); }
  std::size_t size() const { return data_.size(); }  // of the storage, ghosts included
  void fill(Real v) { std::fill(data_.begin(), data_.end(), v); }

  // Interior values to and from a contiguous array in box order (the linear solvers' layout).
  void copy_interior_to(Real* out) const {
    for_each_cell(box_, [&](int i, int j, int k) { *out++ = (*this)(i, j, k); });
  }
  void copy_interior_from(const Real* in) {
    for_each_cell(box_, [&](int i, int j, int k) { (*this)(i, j, k) = *in++; });
  }

 private:
  Box<dim> box_;
  int ghost_ = 0;
  std::ptrdiff_t stride_[3] = {0, 0, 0};
  std::ptrdiff_t offset_ = 0;
  std::vector<Real> data_;
};

template <int dim, class Real = double>
using VectorField = std::array<Field<dim, Real>, dim>;

// Face-normal velocities: component d lives on the faces normal to axis d.
template <int dim, class Real = double>
using FaceField = std::array<Field<dim, Real>, dim>;

template <int dim, class Real>
FaceField<dim, Real> make_face_field(const Box<dim>& cells) {
  FaceField<dim, Real> f;
  for (int d = 0; d < dim; ++d) f[d] = Field<dim, Real>(cells.faces(d), 0);
  return f;
}

}  // namespace dfsi::grid
