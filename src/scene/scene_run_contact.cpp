// The scenes whose bodies touch: the solver composed with the collision law [collision] names.
#include "scene_run.hpp"

namespace dfsi::scene::detail {

template <int dim>
int run_with_contacts(const Scene& s, const RunOptions& o) {
  if (s.collision.law == "repulsion" || s.collision.law == "lennard_jones") return run_with_potential<dim>(s, o);
  if (s.collision.law != "soft_sphere") return run_with_thesis_contacts<dim>(s, o);
  return methods::with_policies(methods::parse_interface(s.interface), [&](auto bundle) {
    return run_scene<dim, methods::WithCollision<typename decltype(bundle)::type, collision::SoftSphere>>(s, o);
  });
}

template int run_with_contacts<2>(const Scene&, const RunOptions&);
template int run_with_contacts<3>(const Scene&, const RunOptions&);

}  // namespace dfsi::scene::detail
