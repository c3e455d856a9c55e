#pragma once
// The parameters of the collision laws: the soft sphere (collision/soft_sphere.hpp) and a body's
// surface, the simplified spring (simplified_spring.hpp), the pseudo pressure
// (pseudo_pressure.hpp), and the repulsive potentials with their forces (potential.hpp).
#include <algorithm>
#include <cmath>

#include "dfsi/core/error.hpp"

namespace dfsi::collision {

// The lubrication correction of a contact law: the film's normal force between surfaces closer
// than the grid resolves, added while they approach or part and do not touch (the leading term
// of Reynolds's lubrication theory, less its value where the grid takes over, as Brändle de Motta
// et al. 2013 and Costa et al. 2015 add it to the resolved fluid's load):
//   3D  F = −6π μ r*² u_n (1/h − 1/h_Δ),   2D (per unit length)  F = −3√2 π μ r*^{3/2} u_n (h^{−3/2} − h_Δ^{−3/2}),
// r* the pair's reduced radius from the surfaces' curvatures, u_n the approach speed, h the gap
// (at least roughness r*), h_Δ = cells Δx. The contact itself then takes the dry restitution.
struct LubricationParameters {
  double viscosity = 0;     // μ, the fluid's dynamic viscosity; 0: no correction
  double cells = 1;         // h_Δ in cells: below it the grid does not resolve the film
  double roughness = 1e-3;  // of r*: the force stops growing below this gap

  bool on() const { return viscosity > 0; }
  void validate() const {
    if (!(viscosity >= 0 && std::isfinite(viscosity)))
      fail("collision: the lubrication's viscosity must be a number >= 0 (0: none), got {}", viscosity);
    if (!(cells > 0 && std::isfinite(cells)))
      fail("collision: the lubrication's range must be a positive number of cells, got {}", cells);
    if (!(roughness > 0 && roughness < 1))
      fail("collision: the lubrication's roughness must be a fraction of the reduced radius in (0, 1), got {}", roughness);
  }
};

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
  int substeps = 40;                  // sub-steps per contact time
  double range = 0;                   // the gap at which contact begins: surfaces that are smoothed, or rough, touch early
  LubricationParameters lubrication;  // off unless given a viscosity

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
    lubrication.validate();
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

struct SimplifiedSpringParameters {
  double course = 0.1;                               // σ as a fraction of the body's size (the thesis's σ = 0.1 d_p, 6.5.1.1)
  double viscosity = 0;                              // μ of the fluid for the Stokes number (6-18); 0: a dry contact
  double restitution = 1;                            // e of a dry contact; in a fluid, e of (6-19) times this
  double static_friction = 0, kinetic_friction = 0;  // μ_s, μ_k
  int substeps = 40;                                 // per contact time

  void validate() const {
    if (!(course > 0 && course < 1))
      fail("collision: the collision course must be a fraction of the body's size in (0, 1), got {}", course);
    if (!(viscosity >= 0 && std::isfinite(viscosity))) fail("collision: the viscosity must be a number >= 0, got {}", viscosity);
    if (!(restitution >= 0 && restitution <= 1))
      fail("collision: the restitution coefficient must lie in [0, 1], got {}", restitution);
    if (!(static_friction >= 0 && std::isfinite(static_friction) && kinetic_friction >= 0 && kinetic_friction <= static_friction))
      fail("collision: the friction coefficients must satisfy 0 <= μ_k <= μ_s, got μ_s = {} and μ_k = {}", static_friction,
           kinetic_friction);
    if (substeps < 4) fail("collision: at least 4 sub-steps per contact time, got {}", substeps);
  }
};

// (6-19): the restitution coefficient of a wet contact at Stokes number St (Legendre et al.).
inline double wet_restitution(double stokes) { return stokes > 18 ? 1 - 8.65 * std::pow(stokes, -0.75) : 0; }

struct PseudoPressureParameters {
  double stiffness = 0.3;  // ε_P of (6-32), a pressure per length²: case dependent (the thesis's 0.3 at Re 20)
  double thickness = 0;    // ξ of (6-4), a length (the same for every body), at least a cell
  double cutoff = 1e-3;    // ε: a field below it is not evaluated
  double threshold = 0;    // ρ of (6-32): no pressure where η is below it
  int substeps = 10;       // per fluid step

  void validate() const {
    if (!(stiffness > 0 && std::isfinite(stiffness)))
      fail("collision: the pseudo pressure's stiffness ε_P must be > 0, got {}", stiffness);
    if (!(thickness > 0 && std::isfinite(thickness)))
      fail("collision: the overlapping function's thickness ξ must be a length > 0, got {}", thickness);
    if (!(cutoff > 0 && cutoff < 0.5))
      fail("collision: the overlapping function's cut-off ε must lie in (0, 0.5), got {}", cutoff);
    if (!(threshold >= 0 && std::isfinite(threshold)))
      fail("collision: the pseudo pressure's threshold ρ must be >= 0, got {}", threshold);
    if (substeps < 1) fail("collision: at least 1 sub-step per fluid step, got {}", substeps);
  }
};

// (6-2), (6-3): the force's magnitude for a pair at gap g whose centres lie d apart.
struct Repulsion {
  double epsilon = 1e-3, wall_epsilon = 1e-3;  // ε_p, ε_w: the smaller, the stiffer
  double range = 0;                            // ρ: the gap below which bodies repel

  void validate() const {
    if (!(epsilon > 0 && std::isfinite(epsilon))) fail("collision: the repulsion's ε_p must be > 0, got {}", epsilon);
    if (!(wall_epsilon > 0 && std::isfinite(wall_epsilon)))
      fail("collision: the repulsion's ε_w must be > 0, got {}", wall_epsilon);
    if (!(range > 0 && std::isfinite(range))) fail("collision: the repulsion's range ρ must be a length > 0, got {}", range);
  }
  template <class Real>
  Real reach(Real /*sigma*/) const {
    return Real(range);
  }
  template <class Real>
  Real force(Real gap, Real distance, Real /*sigma*/, bool wall) const {
    if (gap >= Real(range)) return 0;
    return Real(1 / (wall ? wall_epsilon : epsilon)) * distance * (Real(range) - gap) * (Real(range) - gap);
  }
};

// (6-1): the repulsive Lennard-Jones force at d = σ + g (σ the sum of the radii).
struct LennardJones {
  double energy = 0.4;  // ε (the thesis's 0.4 in the units of its case)

  void validate() const {
    if (!(energy > 0 && std::isfinite(energy))) fail("collision: the Lennard-Jones energy ε must be > 0, got {}", energy);
  }
  // the cut-off d = 2^(1/6) σ as a gap
  template <class Real>
  Real reach(Real sigma) const {
    return (std::pow(Real(2), Real(1) / 6) - 1) * sigma;
  }
  template <class Real>
  Real force(Real gap, Real /*distance*/, Real sigma, bool /*wall*/) const {
    const Real d = sigma + gap;
    if (d >= std::pow(Real(2), Real(1) / 6) * sigma) return 0;
    const Real s6 = std::pow(sigma / std::max(d, Real(1e-3) * sigma), Real(6));
    return Real(energy) * (12 * s6 * s6 - 6 * s6) / d;
  }
};

}  // namespace dfsi::collision
