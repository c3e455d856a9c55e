#pragma once
// Probes: the velocity or the pressure at named points over time, read between cell centres
// (grid/sampling.hpp). dfsi::run writes them as probes.csv: t, then for each probe its velocity
// components <name>_u, <name>_v[, <name>_w] or its pressure <name>_p.
#include <string>
#include <vector>

#include "dfsi/core/error.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/grid/sampling.hpp"

namespace dfsi::diagnostics {

enum class ProbeQuantity { Velocity, Pressure };

template <int dim>
struct Probe {
  std::string name;
  Vec<dim> position = Vec<dim>::Zero();
  ProbeQuantity quantity = ProbeQuantity::Velocity;
};

// The CSV columns of a list of probes; refuses a probe outside the grid or a name given twice.
template <int dim>
std::vector<std::string> probe_columns(const std::vector<Probe<dim>>& probes, const grid::Grid<dim>& g) {
  std::vector<std::string> columns{"t"};
  for (std::size_t n = 0; n < probes.size(); ++n) {
    const Probe<dim>& p = probes[n];
    if (p.name.empty()) fail("probe {}: it needs a name", n);
    for (std::size_t m = 0; m < n; ++m)
      if (probes[m].name == p.name) fail("probe '{}': the name is given twice", p.name);
    for (int d = 0; d < dim; ++d)
      if (!(p.position[d] >= g.lower(d) && p.position[d] <= g.upper(d)))
        fail("probe '{}': coordinate {} = {} lies outside the domain [{}, {}]", p.name, "xyz"[d], p.position[d], g.lower(d),
             g.upper(d));
    if (p.quantity == ProbeQuantity::Pressure) columns.push_back(p.name + "_p");
    else
      for (int d = 0; d < dim; ++d) columns.push_back(p.name + "_" + "uvw"[d]);
  }
  return columns;
}

// Appends each probe's values now to row (after its time).
template <int dim, class Flow>
void append_probe_values(const std::vector<Probe<dim>>& probes, const Flow& flow, std::vector<double>& row) {
  for (const Probe<dim>& p : probes) {
    if (p.quantity == ProbeQuantity::Pressure) {
      row.push_back(double(grid::sample(flow.pressure(), flow.grid(), p.position)));
    } else {
      const Vec<dim> u = grid::sample<dim, double>(flow.velocity(), flow.grid(), p.position);
      for (int d = 0; d < dim; ++d) row.push_back(u[d]);
    }
  }
}

}  // namespace dfsi::diagnostics
