#pragma once
// Whether a grid fits in memory, asked before its fields are allocated: a grid too large for
// the machine should be refused with the estimate, not end in std::bad_alloc or the OOM killer.
#include <cstdint>
#include <fstream>
#include <string>

#include "dfsi/core/error.hpp"

namespace dfsi {

// Bytes a run needs per cell: the peak resident size of dfsi-run on 64³ and 512² grids with
// the heaviest interface method, SIM (620 and 370 bytes a cell; SPM takes 400 and 260),
// rounded up.
inline double bytes_per_cell(int dim) { return dim == 3 ? 640 : 400; }

// What the kernel says is available to a new allocation (MemAvailable), in bytes; 0 if unknown.
inline double available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return 0;
}

// Refuses a grid of `cells` cells whose estimated need exceeds the memory available.
inline void check_memory(double cells, int dim) {
  const double need = cells * bytes_per_cell(dim), have = available_memory();
  if (have > 0 && need > have)
    fail("a grid of {:.3g} cells needs about {:.1f} GiB ({:g} bytes a cell), more than the {:.1f} GiB available", cells,
         need / (1 << 30), bytes_per_cell(dim), have / (1 << 30));
}

}  // namespace dfsi
