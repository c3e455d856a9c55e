#pragma once
// The parameters of the soft-sphere law (collision/soft_sphere.hpp) and of a body's surface.
#include <cmath>

#include "dfsi/core/error.hpp"

namespace dfsi::collision {

struct SoftSphereParameters {
  double restitution = 0.9;             // normal, of a dry contact: e in (0, 1]
  double tangential_restitution = 0.9;  // of the contact point's tangential velocity while it sticks
  double friction = 0;                  // Coulomb: |F_t| ≤ μ |F_n|
  // T_c. If 0: contact_steps fluid steps of the step a contact begins in, or shorter, so that the
  // spring stops the approach, and holds the bodies' loads, within max_overlap of the smaller
  // body's size (the collision course σ of thesis (6-22)).
  double contact_time = 0;
  double contact_steps = 8;
  double max_overlap = 0.01;
  int substeps = 40;  // sub-steps per contact time
  double range = 0;   // the gap at which contact begins: surfaces that are smoothed, or rough, touch early

  void validate() const {
    if (!(restitution > 0 && restitution <= 1))
      fail("collision: the restitution coefficient must lie in (0, 1], got {}", restitution);
    if (!(tangential_restitution > 0 && tangential_restitution <= 1))
      fail("collision: the tangential restitution coefficient must lie in (0, 1], got {}", tangential_restitution);
    if (!(friction >= 0 && std::isfinite(friction)))
      fail("collision: the friction coefficient must be a number >= 0, got {}", friction);
    if (!(contact_time >= 0 && std::isfinite(contact_time)))
      fail("collision: the contact time must be a duration >= 0 (0: a number of fluid steps), got {}", contact_time);
    if (!(contact_steps >= 1)) fail("collision: a contact must last at least 1 fluid step, got {}", contact_steps);
    if (!(max_overlap > 0 && max_overlap < 1))
      fail("collision: the largest overlap must be a fraction of the body's size in (0, 1), got {}", max_overlap);
    if (substeps < 4) fail("collision: at least 4 sub-steps per contact time, got {}", substeps);
    if (!(range >= 0 && std::isfinite(range))) fail("collision: the contact range must be a length >= 0, got {}", range);
  }
};

// A body's surface where it differs from the law's parameters. A pair of bodies takes the
// geometric mean of each coefficient (a frictionless surface is frictionless against any); a
// body and a wall take the body's.
struct ContactMaterial {
  double restitution = 0.9, tangential_restitution = 0.9, friction = 0;

  void validate() const {
    SoftSphereParameters p;
    p.restitution = restitution, p.tangential_restitution = tangential_restitution, p.friction = friction;
    p.validate();
  }
};

}  // namespace dfsi::collision
