#pragma once
#include "dfsi/core/box.hpp"
#include "dfsi/geometry/traits.hpp"

namespace dfsi::sim {

// The loads on one body from its surface tractions (sim/ghost_fluid.hpp), its pressure and
// viscous parts apart (Figures 3-8/3-9); the torque is about the body's centre.
template <int dim, class Real = double>
struct SurfaceLoads {
  using Point = Vec<dim, Real>;
  using Angular = geometry::AngularVector<dim, Real>;
  Point pressure_force = Point::Zero(), viscous_force = Point::Zero();
  Angular pressure_torque = Angular::Zero(), viscous_torque = Angular::Zero();
  Point force() const { return pressure_force + viscous_force; }
  Angular torque() const { return pressure_torque + viscous_torque; }
};

}  // namespace dfsi::sim
