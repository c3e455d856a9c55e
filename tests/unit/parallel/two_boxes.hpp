#pragma once
// A decomposition of the grid into two boxes split across one axis, one per thread: what an MPI
// decomposition does, in one process, to test that the flow works on the local box it is given.
// Ghost layers between the two boxes (and across a periodic split axis) are copied from the
// other box, gather() assembles the global array on both ranks, maximum() reduces. Both
// threads make the same sequence of these calls, as MPI ranks would; each waits for the other.
#include <algorithm>
#include <condition_variable>
#include <mutex>

#include "dfsi/parallel/serial.hpp"

namespace dfsi::test_support {

// What the two ranks share: a barrier and one posted pointer and number per rank.
class Rendezvous {
 public:
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    const long generation = generation_;
    if (++arrived_ == 2) {
      arrived_ = 0;
      ++generation_;
      changed_.notify_all();
    } else {
      changed_.wait(lock, [&] { return generation_ != generation; });
    }
  }
  const void* posted[2]{};
  double number[2]{};

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int arrived_ = 0;
  long generation_ = 0;
};

template <int dim, class Real = double>
class TwoBoxes {
 public:
  using Field = grid::Field<dim, Real>;

  // Rank 0 takes the lower half of `axis`, rank 1 the upper.
  TwoBoxes(const grid::Grid<dim, Real>& g, int axis, int rank, Rendezvous& shared)
      : global_(g.box()), local_(g.box()), axis_(axis), rank_(rank), shared_(&shared) {
    const int middle = (global_.lo[axis] + global_.hi[axis]) / 2;
    (rank == 0 ? local_.hi : local_.lo)[axis] = middle;
  }

  const Box<dim>& local_box() const { return local_; }
  const Box<dim>& global_box() const { return global_; }

  void fill_ghosts(Field& f, const parallel::GhostRules<dim, Real>& rules) const {
    shared_->posted[rank_] = &f;
    shared_->wait();
    const Field& other = *static_cast<const Field*>(shared_->posted[1 - rank_]);
    const bool periodic = rules.rule[2 * axis_] == grid::Ghost::Periodic;
    if (rank_ == 1 || periodic) copy_layers(other, f, 0);
    if (rank_ == 0 || periodic) copy_layers(other, f, 1);
    shared_->wait();  // the other box is read: it may change again
    for (int d = 0; d < dim; ++d)
      for (int side = 0; side < 2; ++side)
        if (d != axis_ || !periodic) parallel::fill_boundary_ghosts(f, d, side, rules, global_);
  }

  void gather(const Real* local, Real* global) const {
    shared_->posted[rank_] = local;
    shared_->wait();
    for (int r = 0; r < 2; ++r) {
      const Real* part = static_cast<const Real*>(shared_->posted[r]);
      const Box<dim> box = r == rank_ ? local_ : other_box();
      std::ptrdiff_t m = 0;
      for_each_cell(box, [&](int i, int j, int k) { global[global_.index(i, j, k)] = part[m++]; });
    }
    shared_->wait();
  }
  void scatter(const Real* global, Real* local) const {
    std::ptrdiff_t m = 0;
    for_each_cell(local_, [&](int i, int j, int k) { local[m++] = global[global_.index(i, j, k)]; });
  }
  Real maximum(Real x) const {
    shared_->number[rank_] = x;
    shared_->wait();
    const Real both = std::max(shared_->number[0], shared_->number[1]);
    shared_->wait();
    return both;
  }

 private:
  Box<dim> other_box() const {
    Box<dim> b = global_;
    (rank_ == 0 ? b.lo : b.hi)[axis_] = (rank_ == 0 ? local_.hi : local_.lo)[axis_];
    return b;
  }
  // The ghost layers of f beyond its `side` along the split axis, from the other box's cells
  // (across the periodic boundary where they lie outside the global box).
  void copy_layers(const Field& other, Field& f, int side) const {
    const int n = global_.size(axis_);
    const int edge = side == 0 ? local_.lo[axis_] : local_.hi[axis_] - 1;
    for (int l = 1; l <= f.ghost(); ++l) {
      const int ghost = side == 0 ? edge - l : edge + l;
      const int source = ghost < global_.lo[axis_] ? ghost + n : ghost >= global_.hi[axis_] ? ghost - n : ghost;
      for_each_cell(local_.slab(axis_, edge), [&](int i, int j, int k) {
        std::array<int, 3> to{i, j, k}, from{i, j, k};
        to[axis_] = ghost;
        from[axis_] = source;
        f(to[0], to[1], to[2]) = other(from[0], from[1], from[2]);
      });
    }
  }

  Box<dim> global_, local_;
  int axis_, rank_;
  Rendezvous* shared_;
};

}  // namespace dfsi::test_support
