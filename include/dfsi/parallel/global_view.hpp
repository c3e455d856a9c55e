#pragma once
// What a linear solver on the global box sees of a flow's cells on a local box: the local array
// itself when the decomposition's local box is the whole box (no copy), else the
// decomposition's gather of it into a buffer of the global box; local() scatters a solution back.
#include <array>
#include <vector>

#include "dfsi/core/box.hpp"

namespace dfsi::parallel {

template <class Real>
class GlobalView {
 public:
  GlobalView() = default;
  template <int dim>
  GlobalView(const Box<dim>& local, const Box<dim>& global) : whole_(local.lo == global.lo && local.hi == global.hi) {
    if (!whole_)
      for (auto& b : buffers_) b.resize(global.count());
  }
  bool whole_box() const { return whole_; }

  // The global array of `cells` (in local-box order), in buffer `slot` (0 or 1) if gathered.
  template <class Decomposition>
  Real* global(const Decomposition& d, Real* cells, int slot) {
    if (whole_) return cells;
    d.gather(cells, buffers_[slot].data());
    return buffers_[slot].data();
  }
  template <class Decomposition>
  void local(const Decomposition& d, const Real* global, Real* cells) const {
    if (global != cells) d.scatter(global, cells);
  }

 private:
  bool whole_ = true;
  std::array<std::vector<Real>, 2> buffers_;
};

}  // namespace dfsi::parallel
