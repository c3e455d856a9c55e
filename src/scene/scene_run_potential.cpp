// The scenes whose bodies repel by a potential: Glowinski's repulsion (6-2) or Lennard-Jones
// (6-1), each composed with the interface the scene names.
#include "scene_run.hpp"

namespace dfsi::scene::detail {

template <int dim>
int run_with_potential(const Scene& s, const RunOptions& o) {
  return methods::with_policies(methods::parse_interface(s.interface), [&](auto bundle) {
    using Bundle = typename decltype(bundle)::type;
    if (s.collision.law == "repulsion")
      return run_scene<dim, methods::WithCollision<Bundle, collision::GlowinskiRepulsion>>(s, o);
    return run_scene<dim, methods::WithCollision<Bundle, collision::LennardJonesRepulsion>>(s, o);
  });
}

template int run_with_potential<2>(const Scene&, const RunOptions&);
template int run_with_potential<3>(const Scene&, const RunOptions&);

}  // namespace dfsi::scene::detail
