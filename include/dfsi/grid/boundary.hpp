#pragma once
// Boundary conditions of the flow on each face of the box, and the scalar ghost rules they imply
// for every velocity component, the pressure and the pressure increment.
#include <array>
#include <functional>

#include "dfsi/core/box.hpp"
#include "dfsi/core/error.hpp"

namespace dfsi::grid {

enum class BcKind { Periodic, Dirichlet, MovingWall, Slip, ZeroGradient, ConvectiveOutflow };

inline const char* to_string(BcKind kind) {
  switch (kind) {
    case BcKind::Periodic: return "periodic";
    case BcKind::Dirichlet: return "dirichlet";
    case BcKind::MovingWall: return "moving wall";
    case BcKind::Slip: return "slip";
    case BcKind::ZeroGradient: return "zero gradient";
    case BcKind::ConvectiveOutflow: return "convective outflow";
  }
  return "?";
}

// How the ghost cells of one scalar field are filled at one face, second order at the face:
// Dirichlet: ghost = 2 b - mirror; Neumann: ghost = mirror; Extrapolate: linear from inside.
enum class Ghost { Periodic, Dirichlet, Neumann, Extrapolate };

template <int dim, class Real = double>
struct BoundaryCondition {
  using Point = Vec<dim, Real>;
  using VelocityFunction = std::function<Point(const Point& x, Real t)>;

  BcKind kind = BcKind::Dirichlet;
  VelocityFunction velocity;  // Dirichlet and moving wall: the velocity b(x, t) on the face

  static BoundaryCondition periodic() { return {BcKind::Periodic, {}}; }
  static BoundaryCondition dirichlet(VelocityFunction b) { return {BcKind::Dirichlet, std::move(b)}; }
  static BoundaryCondition no_slip() { return moving_wall(Point::Zero()); }
  // A wall moving in its own plane; a normal component would move the wall and is refused.
  static BoundaryCondition moving_wall(const Point& wall_velocity) {
    return {BcKind::MovingWall, [wall_velocity](const Point&, Real) { return wall_velocity; }};
  }
  static BoundaryCondition slip() { return {BcKind::Slip, {}}; }
  static BoundaryCondition zero_gradient() { return {BcKind::ZeroGradient, {}}; }
  // (3-4): the face value is advected out with the bulk velocity; the normal component gets a
  // uniform correction so that the outflow carries exactly the inflow.
  static BoundaryCondition convective_outflow() { return {BcKind::ConvectiveOutflow, {}}; }
};

template <int dim, class Real = double>
class BoundaryConditions {
 public:
  using Condition = BoundaryCondition<dim, Real>;

  // Every face starts as a no-slip wall.
  BoundaryConditions() { faces_.fill(Condition::no_slip()); }

  BoundaryConditions& set(int axis, int side, Condition c) {
    faces_[2 * axis + side] = std::move(c);
    return *this;
  }
  BoundaryConditions& set_axis(int axis, const Condition& c) { return set(axis, 0, c).set(axis, 1, c); }
  const Condition& face(int axis, int side) const { return faces_[2 * axis + side]; }
  BcKind kind(int axis, int side) const { return face(axis, side).kind; }
  bool periodic(int axis) const { return kind(axis, 0) == BcKind::Periodic; }
  // A solid wall, which bodies can touch: no-slip (at rest or moving) or slip; not periodic,
  // inflow or outflow.
  bool wall(int axis, int side) const {
    const BcKind k = kind(axis, side);
    return k == BcKind::MovingWall || k == BcKind::Slip;
  }

  // Stops on conditions that cannot be discretised, naming the face.
  void validate() const {
    static const char* axis_name = "xyz";
    static const char* side_name[2] = {"low", "high"};
    for (int d = 0; d < dim; ++d) {
      const bool p0 = kind(d, 0) == BcKind::Periodic, p1 = kind(d, 1) == BcKind::Periodic;
      if (p0 != p1)
        fail(
            "boundary conditions: a periodic boundary on the {} {} face is paired with a "
            "non-periodic one ({}) on the {} {} face; make both periodic or neither",
            side_name[p0 ? 0 : 1], axis_name[d], to_string(kind(d, p0 ? 1 : 0)), side_name[p0 ? 1 : 0], axis_name[d]);
      for (int s = 0; s < 2; ++s) {
        const Condition& c = face(d, s);
        if ((c.kind == BcKind::Dirichlet || c.kind == BcKind::MovingWall) && !c.velocity)
          fail("boundary conditions: the {} {} face is {} but has no velocity function", side_name[s], axis_name[d],
               to_string(c.kind));
        if (c.kind == BcKind::MovingWall) {
          const auto u = c.velocity(Vec<dim, Real>::Zero(), Real(0));
          if (u[d] != Real(0))
            fail(
                "boundary conditions: the moving wall on the {} {} face has a normal velocity "
                "{}; a wall moves only in its own plane (use dirichlet for an inflow)",
                side_name[s], axis_name[d], u[d]);
        }
      }
    }
  }

  // Rule for velocity component `comp` at a face.
  Ghost velocity_ghost(int axis, int side, int comp) const {
    switch (kind(axis, side)) {
      case BcKind::Periodic: return Ghost::Periodic;
      case BcKind::Slip: return comp == axis ? Ghost::Dirichlet : Ghost::Neumann;
      case BcKind::ZeroGradient: return Ghost::Neumann;
      default: return Ghost::Dirichlet;
    }
  }
  // The face-normal velocity is given by the boundary (walls, inflow, convective outflow)
  // rather than by the projection; there the pressure increment has a homogeneous Neumann
  // condition, elsewhere (an open zero-gradient face) a homogeneous Dirichlet one.
  bool normal_velocity_prescribed(int axis, int side) const {
    const BcKind k = kind(axis, side);
    return k != BcKind::Periodic && k != BcKind::ZeroGradient;
  }
  Ghost pressure_increment_ghost(int axis, int side) const {
    if (kind(axis, side) == BcKind::Periodic) return Ghost::Periodic;
    return normal_velocity_prescribed(axis, side) ? Ghost::Neumann : Ghost::Dirichlet;
  }
  // The pressure itself: its gradient at a wall is whatever the flow makes it, so it is
  // extrapolated; at an open face it is zero.
  Ghost pressure_ghost(int axis, int side) const {
    if (kind(axis, side) == BcKind::Periodic) return Ghost::Periodic;
    return normal_velocity_prescribed(axis, side) ? Ghost::Extrapolate : Ghost::Dirichlet;
  }

 private:
  std::array<Condition, 2 * dim> faces_;
};

}  // namespace dfsi::grid
