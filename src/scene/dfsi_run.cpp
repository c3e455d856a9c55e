// dfsi-run [options] scene.toml: reads a scene, composes the solver it names and runs it.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>

#include "dfsi/core/error.hpp"
#include "dfsi/scene/scene.hpp"

namespace {
constexpr const char* usage =
    "usage: dfsi-run [--output DIR] [--end T] [--restart] [--checkpoint-seconds S] [--fft-wisdom FILE] scene.toml\n"
    "  --output DIR            write into DIR (default: $DFSI_RESULTS_DIR/<the scene's folder name> if\n"
    "                          DFSI_RESULTS_DIR is set, else the scene's [output] folder)\n"
    "  --end T                 end at time T instead of the scene's [time] end (a shortened run)\n"
    "  --restart               go on from DIR/checkpoint, left by a run that was stopped\n"
    "  --checkpoint-seconds S  write DIR/checkpoint every S seconds of wall time (default 300)\n"
    "  --fft-wisdom FILE       FFTW's plans from FILE if it is there, and into it: runs given the same\n"
    "                          FILE plan alike and agree to the last bit (default: $DFSI_FFT_WISDOM, else\n"
    "                          ~/.cache/dfsi/fftw_wisdom, shared by the runs on this machine)\n";

double positive_number(const std::string& option, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v > 0) || !std::isfinite(v))
    dfsi::fail("{} takes a finite number > 0, not '{}'", option, text);
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    dfsi::scene::RunOptions options;
    std::filesystem::path output, file;
    double end_time = 0;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const bool has_value = i + 1 < argc;
      if (a == "--help" || a == "-h") {
        fmt::print("{}", usage);
        return 0;
      } else if (a == "--restart") {
        options.restart = true;
      } else if (a == "--output" && has_value) {
        output = argv[++i];
      } else if (a == "--end" && has_value) {
        end_time = positive_number(a, argv[++i]);
      } else if (a == "--fft-wisdom" && has_value) {
        options.fft_wisdom = argv[++i];
      } else if (a == "--checkpoint-seconds" && has_value) {
        options.checkpoint_seconds = positive_number(a, argv[++i]);
      } else if (a.rfind("--", 0) == 0 || !file.empty()) {
        fmt::print(stderr, "dfsi-run: unknown or incomplete argument '{}'\n{}", a, usage);
        return 2;
      } else {
        file = a;
      }
    }
    if (file.empty()) {
      fmt::print(stderr, "{}", usage);
      return 2;
    }
    auto scene = dfsi::scene::read(file);
    scene.output = dfsi::scene::output_folder(scene, output);
    if (end_time > 0) scene.end_time = end_time;
    return dfsi::scene::run(scene, options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}
