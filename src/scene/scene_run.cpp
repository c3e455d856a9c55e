// Composes the solver a scene names and runs it: the runtime choice happens here, once, by
// dispatching to run_scene<dim, Policies>() (DESIGN: "runtime choice at the edge").
#include "scene_run.hpp"

namespace dfsi::scene {

namespace {

template <int dim>
int run_dim(const Scene& s, const RunOptions& o) {
  if (s.collision.law != "none") return detail::run_with_contacts<dim>(s, o);
  return methods::with_policies(methods::parse_interface(s.interface),
                                [&](auto bundle) { return detail::run_scene<dim, typename decltype(bundle)::type>(s, o); });
}

}  // namespace

std::filesystem::path output_folder(const Scene& s, const std::filesystem::path& output) {
  if (!output.empty()) return output;
  if (const char* env = std::getenv("DFSI_RESULTS_DIR"); env && *env) {
    const auto name = s.output.lexically_normal().filename();
    return std::filesystem::path(env) / (name.empty() ? s.output.lexically_normal().parent_path().filename() : name);
  }
  return s.output;
}

int run(const Scene& s, const RunOptions& o) {
  fmt::print("{}: output in {}\n", s.file.string(), s.output.string());
  std::fflush(stdout);
  return s.dimension == 2 ? run_dim<2>(s, o) : run_dim<3>(s, o);
}

}  // namespace dfsi::scene
