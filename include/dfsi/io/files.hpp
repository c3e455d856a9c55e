#pragma once
// Files are written to a temporary name and renamed (DESIGN decision 6): a run that dies
// leaves the last complete file, never a half-written one.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dfsi/core/error.hpp"

namespace dfsi::io {

// The folder studies write their CSV to: $DFSI_RESULTS_DIR, else the build's results/.
inline std::filesystem::path results_dir() {
  std::filesystem::path dir;
  if (const char* env = std::getenv("DFSI_RESULTS_DIR"); env && *env) dir = env;
  else {
#ifdef DFSI_RESULTS_DIR_DEFAULT
    dir = DFSI_RESULTS_DIR_DEFAULT;
#else
    dir = "results";
#endif
  }
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes through `write(std::ostream&)` to path.tmp, then renames it over path.
template <class Writer>
void write_atomically(const std::filesystem::path& path, Writer&& write, bool binary = false) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
    if (!out) fail("io: cannot open {} for writing", tmp.string());
    write(out);
    out.flush();
    if (!out) fail("io: writing {} failed (disk full?)", tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace dfsi::io
