// dfsi-run scene.toml: reads a scene, composes the solver it names and runs it.
#include <fmt/format.h>

#include "dfsi/core/error.hpp"
#include "scene.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    fmt::print(stderr, "usage: dfsi-run scene.toml\n");
    return 2;
  }
  try {
    return dfsi::scene::run(dfsi::scene::read(argv[1]));
  } catch (const dfsi::Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}
