#pragma once
// Mass conservation of a flow (flow::FractionalStep): the divergence its projection leaves in
// the face velocities, and the net volume flux through the boundary.
#include <algorithm>
#include <cmath>

#include "dfsi/flow/fractional_step.hpp"
#include "dfsi/ops/operators.hpp"

namespace dfsi::diagnostics {

// Largest |∇·U| of the face velocities: the projection makes it vanish to solver tolerance.
template <int dim, class Backend, class Real, class Decomposition>
double max_divergence(const flow::FractionalStep<dim, Backend, Real, Decomposition>& flow) {
  grid::Field<dim, Real> div(flow.grid().box(), 0);
  ops::divergence(flow.face_velocity(), flow.grid(), div);
  double worst = 0;
  for (std::ptrdiff_t m = 0; m < div.box().count(); ++m) worst = std::max(worst, double(std::abs(div[m])));
  return worst;
}

// Net volume flux out through the boundary faces (zero when mass is conserved).
template <int dim, class Backend, class Real, class Decomposition>
double boundary_outflux(const flow::FractionalStep<dim, Backend, Real, Decomposition>& flow) {
  const auto& g = flow.grid();
  const auto& faces = flow.face_velocity();
  double q = 0;
  for (int d = 0; d < dim; ++d) {
    const double area = double(g.cell_volume() / g.spacing(d));
    for (int s = 0; s < 2; ++s) {
      const int index = s == 0 ? 0 : g.cells(d);
      for_each_cell(faces[d].box().slab(d, index),
                    [&](int i, int j, int k) { q += (s == 0 ? -1 : 1) * double(faces[d](i, j, k)) * area; });
    }
  }
  return q;
}

}  // namespace dfsi::diagnostics
