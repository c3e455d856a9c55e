#pragma once
// The serial domain decomposition (DESIGN decision 3): one rank owns the whole box. Every loop
// runs over local_box(), ghost layers are filled by fill_ghosts(), the linear solvers see the
// global box through gather() and scatter(), and maximum() reduces over the ranks. A
// decomposition over several boxes provides the same calls, exchanging the layers between its
// boxes (tests/unit/parallel/two_boxes.hpp is one). The decomposition is a policy of the solver
// (DefaultPolicies::decomposition), handed to the flow it builds.
#include <algorithm>
#include <array>
#include <type_traits>
#include <utility>
#include <vector>

#include "dfsi/grid/boundary.hpp"
#include "dfsi/grid/field.hpp"
#include "dfsi/grid/grid.hpp"

namespace dfsi::parallel {

// Ghost rules of one scalar field on the 2·dim faces, with Dirichlet values per boundary cell
// (in for_each_cell order over the global box's boundary layer; an empty vector means zero).
template <int dim, class Real = double>
struct GhostRules {
  std::array<grid::Ghost, 2 * dim> rule{};
  std::array<const std::vector<Real>*, 2 * dim> value{};
};

// Whether D is a decomposition of dim-dimensional fields: local_box(), global_box(),
// fill_ghosts(field, rules), gather(local, global), scatter(global, local) and maximum(x)
// (checked where a flow is given one).
template <class D, int dim, class Real, class = void>
struct is_decomposition : std::false_type {};
template <class D, int dim, class Real>
struct is_decomposition<
    D, dim, Real,
    std::void_t<decltype(std::declval<const D&>().local_box()), decltype(std::declval<const D&>().global_box()),
                decltype(std::declval<const D&>().fill_ghosts(std::declval<grid::Field<dim, Real>&>(),
                                                              std::declval<const GhostRules<dim, Real>&>())),
                decltype(std::declval<const D&>().gather(std::declval<const Real*>(), std::declval<Real*>())),
                decltype(std::declval<const D&>().scatter(std::declval<const Real*>(), std::declval<Real*>())),
                decltype(std::declval<const D&>().maximum(std::declval<Real>()))>> : std::true_type {};

// Fills the ghost layers of f (whose box lies in `global`) on the face (axis, side) of the
// global box by the face's rule. A periodic rule copies from f's own far side, so it serves
// only an axis that f's box spans whole.
template <int dim, class Real>
void fill_boundary_ghosts(grid::Field<dim, Real>& f, int axis, int side, const GhostRules<dim, Real>& rules,
                          const Box<dim>& global) {
  const Box<dim>& box = f.box();
  const int n = box.size(axis), g = f.ghost();
  const std::ptrdiff_t s = f.stride(axis);
  const int first = side == 0 ? global.lo[axis] : global.hi[axis] - 1;
  if (first < box.lo[axis] || first >= box.hi[axis]) return;  // the face is another box's
  const std::ptrdiff_t out = side == 0 ? -s : s;              // towards the ghosts
  const grid::Ghost rule = rules.rule[2 * axis + side];
  const std::vector<Real>* values = rules.value[2 * axis + side];
  const bool has_values = values && !values->empty();
  const Box<dim> layer = global.slab(axis, first);
  for_each_cell(box.slab(axis, first), [&](int i, int j, int k) {
    const std::ptrdiff_t c = f.index(i, j, k);  // boundary cell
    const Real b = has_values ? (*values)[layer.index(i, j, k)] : Real(0);
    for (int l = 1; l <= g; ++l) {
      const std::ptrdiff_t ghost = c + l * out;
      const std::ptrdiff_t mirror = c - (l - 1) * out;
      switch (rule) {
        case grid::Ghost::Periodic: f[ghost] = f[ghost - n * out]; break;
        case grid::Ghost::Dirichlet: f[ghost] = 2 * b - f[mirror]; break;
        case grid::Ghost::Neumann: f[ghost] = f[mirror]; break;
        case grid::Ghost::Extrapolate: f[ghost] = f[c] + l * (f[c] - f[c - out]); break;
      }
    }
  });
}

template <int dim, class Real = double>
class Serial {
 public:
  explicit Serial(const grid::Grid<dim, Real>& g) : global_(g.box()) {}

  const Box<dim>& local_box() const { return global_; }
  const Box<dim>& global_box() const { return global_; }

  void fill_ghosts(grid::Field<dim, Real>& f, const GhostRules<dim, Real>& rules) const {
    for (int d = 0; d < dim; ++d)
      for (int side = 0; side < 2; ++side) fill_boundary_ghosts(f, d, side, rules, global_);
  }
  // Cell values in local_box() order to global_box() order and back: one box, a copy.
  void gather(const Real* local, Real* global) const { std::copy(local, local + global_.count(), global); }
  void scatter(const Real* global, Real* local) const { std::copy(global, global + global_.count(), local); }
  Real maximum(Real x) const { return x; }

 private:
  Box<dim> global_;
};

}  // namespace dfsi::parallel
