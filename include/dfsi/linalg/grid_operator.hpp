#pragma once
// The operators every backend solves: A = diagonal·I − laplacian·L_h on the cells of a uniform
// grid, L_h the compact (2·dim + 1)-point Laplacian with a homogeneous condition on each face:
// Dirichlet at the face (ghost = −mirror), Neumann (ghost = mirror) or periodic. Poisson is
// diagonal = 0, Helmholtz (implicit viscosity) diagonal = α/Δt, laplacian = ν.
#include <array>

#include "dfsi/core/error.hpp"
#include "dfsi/grid/grid.hpp"

namespace dfsi::linalg {

enum class Side { Dirichlet, Neumann, Periodic };

// Constant: the solution of a singular (pure Neumann/periodic Poisson) problem is the one of
// zero mean, after the mean of the right-hand side is removed. None: singular is an error.
enum class NullSpace { None, Constant };

template <int dim, class Real = double>
struct GridOperator {
  std::array<int, dim> cells{};
  std::array<Real, dim> spacing{};
  std::array<Side, 2 * dim> side{};
  Real diagonal = 0;
  Real laplacian = 1;
  NullSpace null_space = NullSpace::Constant;

  GridOperator() = default;
  GridOperator(const grid::Grid<dim, Real>& g, const std::array<Side, 2 * dim>& sides, Real diagonal_ = 0, Real laplacian_ = 1)
      : side(sides), diagonal(diagonal_), laplacian(laplacian_) {
    for (int d = 0; d < dim; ++d) {
      cells[d] = g.cells(d);
      spacing[d] = g.spacing(d);
    }
  }

  Side side_of(int axis, int s) const { return side[2 * axis + s]; }
  std::ptrdiff_t size() const {
    std::ptrdiff_t n = 1;
    for (int d = 0; d < dim; ++d) n *= cells[d];
    return n;
  }
  bool has_dirichlet() const {
    for (Side s : side)
      if (s == Side::Dirichlet) return true;
    return false;
  }
  // Constants are in the kernel: no Dirichlet face and no diagonal shift.
  bool singular() const { return diagonal == 0 && !has_dirichlet(); }

  void validate() const {
    for (int d = 0; d < dim; ++d) {
      if ((side_of(d, 0) == Side::Periodic) != (side_of(d, 1) == Side::Periodic))
        fail("linear operator: axis {} is periodic on one side only", d);
      if (cells[d] < 2) fail("linear operator: axis {} has {} cells; at least 2 are needed", d, cells[d]);
    }
    if (!(laplacian > 0) || diagonal < 0)
      fail(
          "linear operator: diagonal·I − laplacian·L needs laplacian > 0 and diagonal >= 0 "
          "(got {} and {})",
          laplacian, diagonal);
    if (singular() && null_space == NullSpace::None)
      fail(
          "linear operator: the Poisson problem is left singular (every face is Neumann or "
          "periodic, so constants solve the homogeneous problem); set null_space = "
          "NullSpace::Constant or give one face a Dirichlet condition");
  }
};

}  // namespace dfsi::linalg
