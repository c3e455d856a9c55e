#pragma once
// Contact geometry of two bodies, or of a body and a wall of the domain: the gap between their
// surfaces (negative where they overlap: minus the depth), the unit normal from the first
// towards the second, and the contact point midway between the surfaces. Any shape with a
// signed distance takes part (disk, ellipse, rectangle, sphere, ellipsoid, block, distance
// grid); spheres and walls have closed forms, other pairs a search over the surface.
#include <algorithm>
#include <cmath>
#include <variant>

#include "dfsi/core/error.hpp"
#include "dfsi/geometry/shape.hpp"
#include "dfsi/rigid/orientation.hpp"

namespace dfsi::collision {

// A shape where a body is: what the geometry needs of a particle's state, so that the collision
// sub-steps can ask it of states they make themselves.
template <int dim, class Real = double>
struct Placed {
  const geometry::Shape<dim, Real>* shape;
  Vec<dim, Real> position;
  rigid::Orientation<dim, Real> orientation;

  Real signed_distance(const Vec<dim, Real>& x) const {
    return geometry::signed_distance(*shape, Vec<dim, Real>(orientation.to_body(Vec<dim, Real>(x - position))));
  }
  // The unit normal out of the body at x, from the signed distance's gradient.
  Vec<dim, Real> outward_normal(const Vec<dim, Real>& x) const {
    const Real h = Real(1e-7) * geometry::size(*shape);
    Vec<dim, Real> g;
    for (int d = 0; d < dim; ++d) {
      Vec<dim, Real> e = Vec<dim, Real>::Zero();
      e[d] = h;
      g[d] = signed_distance(x - e) - signed_distance(x + e);
    }
    return g.normalized();
  }
  // The radius of a sphere about the centre that holds the body.
  Real bounding_radius() const { return geometry::half_extent(*shape).norm(); }
};

template <int dim, class Real = double>
struct Contact {
  Real gap = std::numeric_limits<Real>::infinity();  // < 0: overlapping by −gap
  Vec<dim, Real> normal = Vec<dim, Real>::Zero();    // unit, from the first body towards the second
  Vec<dim, Real> point = Vec<dim, Real>::Zero();     // midway between the two surfaces
};

namespace detail {

// The point of a body's surface in the body-frame direction u from its centre: closed for the
// analytic shapes; along the ray by bisection for a distance grid (its body is star-shaped about
// its centroid, as every cell and grain it stands for).
template <int dim, class Real>
Vec<dim, Real> surface_point(const geometry::Shape<dim, Real>& shape, const Vec<dim, Real>& u) {
  return std::visit(
      [&](const auto& s) -> Vec<dim, Real> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, geometry::Sphere<dim, Real>>) {
          return s.radius * u;
        } else if constexpr (std::is_same_v<S, geometry::Ellipsoid<dim, Real>>) {
          return u / u.cwiseQuotient(s.semi_axes).norm();
        } else if constexpr (std::is_same_v<S, geometry::Block<dim, Real>>) {
          Real t = std::numeric_limits<Real>::infinity();
          for (int d = 0; d < dim; ++d)
            if (u[d] != 0) t = std::min(t, s.half[d] / std::abs(u[d]));
          return t * u;
        } else if constexpr (std::is_same_v<S, geometry::DistanceGrid<dim, Real>>) {
          Real inside = 0, outside = s.half_extent().norm();
          for (int it = 0; it < 60; ++it) {
            const Real mid = Real(0.5) * (inside + outside);
            (s.signed_distance(Vec<dim, Real>(mid * u)) > 0 ? inside : outside) = mid;
          }
          return Real(0.5) * (inside + outside) * u;
        } else {
          fail("collision: a Gaussian bump has no closed surface to touch; contact needs a body with one");
          return u;
        }
      },
      shape);
}

// The direction of the angle(s) a in the body frame: a[0] about z in 2D; (polar, azimuth) in 3D.
template <int dim, class Real>
Vec<dim, Real> direction(const Real* a) {
  if constexpr (dim == 2) return Vec<2, Real>(std::cos(a[0]), std::sin(a[0]));
  else return Vec<3, Real>(std::sin(a[0]) * std::cos(a[1]), std::sin(a[0]) * std::sin(a[1]), std::cos(a[0]));
}

// The least of f over the surface of a body, f taking the world point of the surface: sampled
// on a lattice of directions, then refined about the best sample by a compass search that halves
// its step down to 1e-10 rad. Returns that world point.
template <int dim, class Real, class F>
Vec<dim, Real> minimise_over_surface(const Placed<dim, Real>& body, F&& f) {
  auto point = [&](const Real* a) {
    return Vec<dim, Real>(body.position + body.orientation.to_world(surface_point(*body.shape, direction<dim, Real>(a))));
  };
  constexpr int m = dim == 2 ? 256 : 48;  // samples per angle
  const Real step0 = Real(2 * M_PI) / m;
  Real best[2] = {0, 0}, best_value = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < (dim == 2 ? 1 : m); ++j) {
      const Real a[2] = {dim == 2 ? i * step0 : Real(M_PI) * (i + Real(0.5)) / m, j * step0};
      const Real v = f(point(a));
      if (v < best_value) best_value = v, best[0] = a[0], best[1] = a[1];
    }
  for (Real step = step0; step > Real(1e-10);) {
    bool moved = false;
    for (int axis = 0; axis < dim - 1 && !moved; ++axis)
      for (int sign = -1; sign <= 1 && !moved; sign += 2) {
        Real a[2] = {best[0], best[1]};
        a[axis] += sign * step;
        const Real v = f(point(a));
        if (v < best_value) best_value = v, best[0] = a[0], best[1] = a[1], moved = true;
      }
    if (!moved) step /= 2;
  }
  return point(best);
}

// The surface point of `body` deepest inside `other` (or nearest it), as a contact of body with
// other; exact for convex bodies apart, and for the depth of a vertex or a curved surface in
// another body.
template <int dim, class Real>
Contact<dim, Real> deepest_point(const Placed<dim, Real>& body, const Placed<dim, Real>& other) {
  const Vec<dim, Real> p = minimise_over_surface(body, [&](const Vec<dim, Real>& x) { return -other.signed_distance(x); });
  Contact<dim, Real> c;
  c.gap = -other.signed_distance(p);
  c.normal = -other.outward_normal(p);
  c.point = p + c.gap / 2 * c.normal;
  return c;
}

}  // namespace detail

// The contact of bodies a and b. Two spheres, or a sphere and a convex body, are closed forms;
// otherwise the deeper (or nearer) of a's surface in b and b's surface in a.
template <int dim, class Real>
Contact<dim, Real> contact(const Placed<dim, Real>& a, const Placed<dim, Real>& b) {
  using Sphere = geometry::Sphere<dim, Real>;
  const auto* sa = std::get_if<Sphere>(a.shape);
  const auto* sb = std::get_if<Sphere>(b.shape);
  Contact<dim, Real> c;
  if (sa && sb) {
    const Vec<dim, Real> r = b.position - a.position;
    const Real d = r.norm();
    c.normal = d > 0 ? Vec<dim, Real>(r / d) : Vec<dim, Real>(Vec<dim, Real>::UnitX());
    c.gap = d - sa->radius - sb->radius;
    c.point = a.position + (sa->radius + c.gap / 2) * c.normal;
    return c;
  }
  if (sa || sb) {
    // a sphere's centre outside a convex body: gap = the centre's distance minus the radius
    const Placed<dim, Real>& ball = sa ? a : b;
    const Placed<dim, Real>& body = sa ? b : a;
    const Real radius = (sa ? sa : sb)->radius;
    const Real distance = -body.signed_distance(ball.position);
    if (distance > 0) {
      const Vec<dim, Real> out = body.outward_normal(ball.position);  // from the body to the ball
      c.gap = distance - radius;
      c.normal = sa ? Vec<dim, Real>(-out) : out;
      c.point = ball.position - (radius + c.gap / 2) * out;
      return c;
    }
  }
  const Contact<dim, Real> ab = detail::deepest_point(a, b);
  Contact<dim, Real> ba = detail::deepest_point(b, a);
  if (ab.gap <= ba.gap) return ab;
  ba.normal = -ba.normal;
  return ba;
}

namespace detail {

// A block's point of contact with the wall x_axis = plane with normal n (into the wall; nb in
// the body frame), body frame: the vertex deepest towards the wall, or, where more than one vertex is past the wall,
// their centre weighted by how deep each is. A face lying nearly flat then touches near its
// centre, and the point moves smoothly towards the deeper edge as it tilts: a restoring torque,
// where the deepest vertex alone would jump from corner to corner and rock the block.
template <int dim, class Real>
Vec<dim, Real> block_support(const geometry::Block<dim, Real>& block, const Placed<dim, Real>& body, int axis,
                             const Vec<dim, Real>& n, const Vec<dim, Real>& nb, Real plane) {
  constexpr int corners = 1 << dim;
  Vec<dim, Real> vertex[corners];
  Real depth[corners], most = -std::numeric_limits<Real>::infinity();
  int deepest = 0;
  for (int k = 0; k < corners; ++k) {
    for (int d = 0; d < dim; ++d) vertex[k][d] = k >> d & 1 ? block.half[d] : -block.half[d];
    depth[k] = n[axis] * ((body.position + body.orientation.to_world(vertex[k]))[axis] - plane);  // > 0: past the wall
    if (depth[k] > most) most = depth[k], deepest = k;
  }
  // apart from the wall, the vertices as near as the nearest (a flat face: its centre) weigh alike
  const Real level = most > 0 ? Real(0) : most - Real(1e-9) * block.half.maxCoeff();
  Vec<dim, Real> point = Vec<dim, Real>::Zero();
  Real total = 0;
  for (int k = 0; k < corners; ++k)
    if (depth[k] > level) point += (depth[k] - level) * vertex[k], total += depth[k] - level;
  point /= total;
  // the weighted centre lies on the face or edge the deep vertices share; as deep as the deepest
  const Vec<dim, Real>& v = vertex[deepest];
  return point + (v - point).dot(nb) * nb;
}

}  // namespace detail

// The contact of a body with the wall of the domain on face (axis, side), the wall being the
// plane x_axis = plane and the body on the domain's side of it: the body's surface point
// farthest towards the wall (its support point; a block's as block_support gives it), the
// normal pointing into the wall.
template <int dim, class Real>
Contact<dim, Real> wall_contact(const Placed<dim, Real>& body, int axis, int side, Real plane) {
  Vec<dim, Real> n = Vec<dim, Real>::Zero();
  n[axis] = side ? 1 : -1;
  const Vec<dim, Real> nb = body.orientation.to_body(n);
  const Vec<dim, Real> support_body = std::visit(
      [&](const auto& s) -> Vec<dim, Real> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, geometry::Sphere<dim, Real>>) {
          return s.radius * nb;
        } else if constexpr (std::is_same_v<S, geometry::Ellipsoid<dim, Real>>) {
          // the point of x·a⁻²·x = 1 whose normal is n: A² n / |A n|
          const Vec<dim, Real> a2n = s.semi_axes.cwiseProduct(s.semi_axes).cwiseProduct(nb);
          return a2n / s.semi_axes.cwiseProduct(nb).norm();
        } else if constexpr (std::is_same_v<S, geometry::Block<dim, Real>>) {
          return detail::block_support(s, body, axis, n, nb, plane);
        } else {
          return body.orientation.to_body(Vec<dim, Real>(
              detail::minimise_over_surface(body, [&](const Vec<dim, Real>& x) { return -x.dot(n); }) - body.position));
        }
      },
      *body.shape);
  const Vec<dim, Real> p = body.position + body.orientation.to_world(support_body);
  Contact<dim, Real> c;
  c.gap = side ? plane - p[axis] : p[axis] - plane;
  c.normal = n;
  c.point = p + c.gap / 2 * n;
  return c;
}

}  // namespace dfsi::collision
