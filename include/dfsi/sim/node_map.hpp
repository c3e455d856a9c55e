#pragma once
// The grid's nodes as the sharp-interface method sees them (sim/ghost_fluid.hpp): each node's
// level ψ (the nearest body's, positive in the fluid), the body it belongs to and its type of
// Table 3-1, for the bodies at one placement, and the levels of the accepted step before, which
// tell fresh nodes. Only each body's box is visited and reset (DESIGN decision 5).
//
// Where two bodies come within about two cells of each other (a collision law lets them touch),
// the nodes within a cell of both surfaces have no fluid between them to extrapolate from: they
// are the contact's nodes, put in the nearer body (ψ = 0) so that they are ghost or solid and no
// fluid row or cloud reads them as fluid (section 4.2.2 would stop the run here).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "dfsi/core/box.hpp"
#include "dfsi/grid/grid.hpp"
#include "dfsi/io/checkpoint.hpp"
#include "dfsi/particles/particle.hpp"
#include "dfsi/sim/level_set.hpp"
#include "dfsi/sim/nodes.hpp"

namespace dfsi::sim {

template <int dim, class Real = double>
class NodeMap {
 public:
  using Particle = particles::Particle<dim, Real>;

  explicit NodeMap(const grid::Grid<dim, Real>& g) : grid_(g) {
    const std::size_t n = std::size_t(g.box().count());
    level_.assign(n, far());
    previous_.assign(n, far());
    owner_.assign(n, -1);
    node_.assign(n, Node::Fluid);
    contact_.assign(n, 0);
    was_contact_.assign(n, 0);
  }

  // Levels, owners and types for the bodies at `placement` (one state per body), each over the
  // cells within `band` of its box; nodes within the hybrid threshold of a surface are hybrid,
  // and nodes within a cell of two surfaces are the contact's.
  void place(const std::vector<Particle>& bodies, const std::vector<rigid::State<dim, Real>>& placement, Real band,
             Real threshold) {
    for (const Box<dim>& box : boxes_)
      for_each_cell(box, [&](int i, int j, int k) {
        const std::size_t m = std::size_t(index(i, j, k));
        level_[m] = far();
        owner_[m] = -1;
        node_[m] = Node::Fluid;
        contact_[m] = 0;
      });
    boxes_.clear();
    contact_cells_.clear();
    const Real h = grid_.min_spacing();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const auto& s = placement[b];
      boxes_.push_back(grid::cells_near(grid_, s.position, bodies[b].world_half_extent(), band));
      std::visit(
          [&](const auto& shape) {
            for_each_cell(boxes_.back(), [&](int i, int j, int k) {
              const std::size_t m = std::size_t(index(i, j, k));
              const Real psi = sim::level(shape, s, grid_.cell_centre(i, j, k));
              if (psi < h && level_[m] < h && owner_[m] >= 0 && owner_[m] != int(b) && !contact_[m]) {
                contact_[m] = 1;
                contact_cells_.push_back(m);
              }
              if (psi < level_[m]) {
                level_[m] = psi;
                owner_[m] = int(b);
              }
            });
          },
          bodies[b].shape());
    }
    for (std::size_t m : contact_cells_) level_[m] = std::min(level_[m], Real(0));
    if (!have_previous_) previous_ = level_;
    for (const Box<dim>& box : boxes_)
      for_each_cell(box, [&](int i, int j, int k) {
        const std::size_t m = std::size_t(index(i, j, k));
        node_[m] = classify(level_[m], previous_[m], fluid_neighbour(i, j, k), threshold);
      });
  }

  // The levels of the accepted step: nodes in the bodies now and in the fluid after the next
  // placement are fresh.
  void accept() {
    previous_ = level_;
    have_previous_ = true;
    for (std::size_t m : previous_contact_cells_) was_contact_[m] = 0;
    previous_contact_cells_ = contact_cells_;
    for (std::size_t m : previous_contact_cells_) was_contact_[m] = 1;
  }
  // The accepted levels, visited with an archive (io/checkpoint.hpp).
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix) {
    archive.value(prefix + "have_previous", have_previous_);
    archive.array(prefix + "previous_level", previous_.data(), previous_.size());
    for (std::size_t m : previous_contact_cells_) was_contact_[m] = 0;  // restoring replaces them
    io::checkpoint_vector(archive, prefix + "previous_contact", previous_contact_cells_);
    for (std::size_t m : previous_contact_cells_) was_contact_[m] = 1;
  }

  // The node's index in the solvers' cell order.
  std::ptrdiff_t index(int i, int j, int k) const { return grid_.box().index(i, j, dim == 3 ? k : 0); }
  Real level(std::ptrdiff_t m) const { return level_[std::size_t(m)]; }
  int owner(std::ptrdiff_t m) const { return owner_[std::size_t(m)]; }
  Node node(std::ptrdiff_t m) const { return node_[std::size_t(m)]; }
  // Whether the node lies within a cell of two bodies' surfaces: the contact's, in the nearer body.
  bool in_contact(std::ptrdiff_t m) const { return contact_[std::size_t(m)] != 0; }
  // Body b's cells at the placement.
  const Box<dim>& box(std::size_t b) const { return boxes_[b]; }
  // The fluid-side nodes (ψ > 0) within R of a point, but the node `self` and the nodes that
  // were the contact's a step ago: their indices and centres. Those are fresh where a contact
  // opens, a column of them whose values would be extrapolated from each other alone.
  void fluid_cloud(const Vec<dim, Real>& at, Real R, std::ptrdiff_t self, std::vector<std::ptrdiff_t>& cells,
                   std::vector<Vec<dim, Real>>& points) const {
    cells.clear();
    points.clear();
    for_each_cell(grid::cells_near(grid_, at, Vec<dim, Real>(Vec<dim, Real>::Zero()), R), [&](int a, int c, int e) {
      const std::ptrdiff_t q = index(a, c, e);
      const Vec<dim, Real> y = grid_.cell_centre(a, c, e);
      if (q == self || !(level_[std::size_t(q)] > 0) || was_contact_[std::size_t(q)] || (y - at).norm() >= R) return;
      cells.push_back(q);
      points.push_back(y);
    });
  }

 private:
  static constexpr Real far() { return std::numeric_limits<Real>::max(); }
  bool inside_grid(int i, int j, int k) const {
    const int idx[3] = {i, j, k};
    for (int d = 0; d < dim; ++d)
      if (idx[d] < 0 || idx[d] >= grid_.cells(d)) return false;
    return true;
  }
  bool fluid_neighbour(int i, int j, int k) const {
    for (int d = 0; d < dim; ++d)
      for (int s : {-1, 1}) {
        int n[3] = {i, j, k};
        n[d] += s;
        if (inside_grid(n[0], n[1], n[2]) && level_[std::size_t(index(n[0], n[1], n[2]))] > 0) return true;
      }
    return false;
  }

  grid::Grid<dim, Real> grid_;
  std::vector<Real> level_, previous_;
  std::vector<int> owner_;
  std::vector<Node> node_;
  std::vector<std::uint8_t> contact_;
  std::vector<std::size_t> contact_cells_;
  std::vector<std::uint8_t> was_contact_;  // the contact's a step ago (the accepted placement)
  std::vector<std::size_t> previous_contact_cells_;
  bool have_previous_ = false;
  std::vector<Box<dim>> boxes_;
};

}  // namespace dfsi::sim
