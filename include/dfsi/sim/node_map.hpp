#pragma once
// The grid's nodes as the sharp-interface method sees them (sim/ghost_fluid.hpp): each node's
// level ψ (the nearest body's, positive in the fluid), the body it belongs to and its type of
// Table 3-1, for the bodies at one placement, and the levels of the accepted step before, which
// tell fresh nodes. Only each body's box is visited and reset (DESIGN decision 5).
#include <array>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "dfsi/core/box.hpp"
#include "dfsi/core/error.hpp"
#include "dfsi/grid/grid.hpp"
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
  }

  // Levels, owners and types for the bodies at `placement` (one state per body), each over the
  // cells within `band` of its box; nodes within the hybrid threshold of a surface are hybrid.
  // Bodies within a cell of each other stop the run (section 4.2.2).
  void place(const std::vector<Particle>& bodies, const std::vector<rigid::State<dim, Real>>& placement, Real band,
             Real threshold) {
    for (const Box<dim>& box : boxes_)
      for_each_cell(box, [&](int i, int j, int k) {
        const std::size_t m = std::size_t(index(i, j, k));
        level_[m] = far();
        owner_[m] = -1;
        node_[m] = Node::Fluid;
      });
    boxes_.clear();
    const Real h = grid_.min_spacing();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const auto& s = placement[b];
      boxes_.push_back(grid::cells_near(grid_, s.position, bodies[b].world_half_extent(), band));
      int contact = -1;  // a body this one touches
      std::array<int, 3> contact_cell{};
      bool overlap = false;
      std::visit(
          [&](const auto& shape) {
            for_each_cell(boxes_.back(), [&](int i, int j, int k) {
              const std::size_t m = std::size_t(index(i, j, k));
              const Real psi = sim::level(shape, s, grid_.cell_centre(i, j, k));
              // touching bodies: a node within a cell of two surfaces has no fluid between them
              // to extrapolate from
              if (psi < h && level_[m] < h && owner_[m] >= 0 && owner_[m] != int(b)) {
                if (contact < 0) contact = owner_[m], contact_cell = {i, j, k};
                overlap = overlap || (psi <= 0 && level_[m] <= 0);
              }
              if (psi < level_[m]) {
                level_[m] = psi;
                owner_[m] = int(b);
              }
            });
          },
          bodies[b].shape());
      if (contact >= 0)
        fail(
            "sim: bodies {} and {} are {} near cell ({}, {}, {}); a sharp interface needs at least two cells of "
            "fluid between bodies (section 4.2.2): use SPM, or a collision law that keeps them apart",
            bodies[std::size_t(contact)].id(), bodies[b].id(), overlap ? "overlapping" : "touching", contact_cell[0],
            contact_cell[1], contact_cell[2]);
    }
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
  }
  // The accepted levels, visited with an archive (io/checkpoint.hpp).
  template <class Archive>
  void checkpoint(Archive& archive, const std::string& prefix) {
    archive.value(prefix + "have_previous", have_previous_);
    archive.array(prefix + "previous_level", previous_.data(), previous_.size());
  }

  // The node's index in the solvers' cell order.
  std::ptrdiff_t index(int i, int j, int k) const { return grid_.box().index(i, j, dim == 3 ? k : 0); }
  Real level(std::ptrdiff_t m) const { return level_[std::size_t(m)]; }
  int owner(std::ptrdiff_t m) const { return owner_[std::size_t(m)]; }
  Node node(std::ptrdiff_t m) const { return node_[std::size_t(m)]; }
  // Body b's cells at the placement.
  const Box<dim>& box(std::size_t b) const { return boxes_[b]; }
  // The fluid-side nodes (ψ > 0) within R of a point, but the node `self`: their indices and
  // centres.
  void fluid_cloud(const Vec<dim, Real>& at, Real R, std::ptrdiff_t self, std::vector<std::ptrdiff_t>& cells,
                   std::vector<Vec<dim, Real>>& points) const {
    cells.clear();
    points.clear();
    for_each_cell(grid::cells_near(grid_, at, Vec<dim, Real>(Vec<dim, Real>::Zero()), R), [&](int a, int c, int e) {
      const std::ptrdiff_t q = index(a, c, e);
      const Vec<dim, Real> y = grid_.cell_centre(a, c, e);
      if (q == self || !(level_[std::size_t(q)] > 0) || (y - at).norm() >= R) return;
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
  bool have_previous_ = false;
  std::vector<Box<dim>> boxes_;
};

}  // namespace dfsi::sim
