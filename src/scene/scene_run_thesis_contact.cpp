// The scenes whose bodies touch by the thesis's laws: the simplified spring (6.3) and the pseudo
// pressure (6.4), each composed with the interface the scene names.
#include "scene_run.hpp"

namespace dfsi::scene::detail {

template <int dim>
int run_with_thesis_contacts(const Scene& s, const RunOptions& o) {
  return methods::with_policies(methods::parse_interface(s.interface), [&](auto bundle) {
    using Bundle = typename decltype(bundle)::type;
    if (s.collision.law == "simplified_spring")
      return run_scene<dim, methods::WithCollision<Bundle, collision::SimplifiedSpring>>(s, o);
    return run_scene<dim, methods::WithCollision<Bundle, collision::PseudoPressure>>(s, o);
  });
}

template int run_with_thesis_contacts<2>(const Scene&, const RunOptions&);
template int run_with_thesis_contacts<3>(const Scene&, const RunOptions&);

}  // namespace dfsi::scene::detail
