#include <catch2/catch.hpp>

#include "dfsi/flow/fractional_step.hpp"
#include "dfsi/particles/motion.hpp"
#include "dfsi/solver.hpp"
#include "dfsi/spm/one_projection.hpp"
#include "dfsi/spm/two_projection.hpp"

using namespace dfsi;

TEMPLATE_TEST_CASE_SIG("Indicator volume integrals approach the shape volumes as dx and xi shrink", "[spm]", ((int D), D), 2, 3) {
  geometry::Ellipsoid<D> e;
  for (int d = 0; d < D; ++d) e.semi_axes[d] = 0.3 + 0.1 * d;
  const std::vector<geometry::Shape<D>> shapes{geometry::Sphere<D>{0.35}, e};
  for (const auto& shape : shapes) {
    rigid::State<D> s;
    s.position = Vec<D>::Constant(0.03);  // off the grid's symmetry
    if constexpr (D == 3) s.orientation = rigid::Orientation<3>::from_euler(0.3, 0.4, 0.5);
    else s.orientation = rigid::Orientation<2>(0.3);
    particles::Particle<D> p(0, shape, 1.0, s, particles::Motion::Fixed);
    std::vector<double> errors;
    for (int n : (D == 2 ? std::vector<int>{32, 64, 128} : std::vector<int>{16, 32, 64})) {
      std::array<int, D> cells;
      cells.fill(n);
      grid::Grid<D> g(cells, Vec<D>::Constant(-0.5), Vec<D>::Constant(0.5));
      const double xi = 0.5 * g.spacing(0);
      errors.push_back(std::abs(spm::TwoProjection<D>::indicator_volume(g, p, xi) - geometry::volume(shape)) /
                       geometry::volume(shape));
    }
    INFO("relative volume errors " << errors[0] << " " << errors[1] << " " << errors[2]);
    CHECK(errors[2] < errors[0]);
    CHECK(errors[2] < 0.02);
  }
}

TEMPLATE_TEST_CASE("A neutrally buoyant particle moving with a uniform stream feels no force", "[spm]", spm::TwoProjection<2>,
                   spm::OneProjection<2>) {
  grid::Grid<2> g({48, 32}, Vec<2>(0, 0), Vec<2>(3, 2));
  grid::BoundaryConditions<2> bc;
  bc.set_axis(0, grid::BoundaryCondition<2>::periodic()).set_axis(1, grid::BoundaryCondition<2>::periodic());
  flow::FractionalStep<2> flow(g, bc, 0.01);
  const Vec<2> U(0.7, 0.2);
  flow.set_initial([&](const Vec<2>&) { return U; });
  rigid::State<2> s;
  s.position = Vec<2>(1.2, 1.0);
  s.velocity = U;
  std::vector<particles::Particle<2>> ps;
  ps.emplace_back(0, geometry::Ellipsoid<2>{Vec<2>(0.3, 0.2)}, 1.0, s);
  spm::Parameters<2> prm;
  prm.interface_thickness = g.spacing(0);
  TestType coupling(g, prm);
  for (int i = 0; i < 40; ++i) {
    coupling.step(flow, ps, 0.02);
    REQUIRE(coupling.loads()[0].force.norm() < 1e-10);
    REQUIRE(std::abs(coupling.loads()[0].torque[0]) < 1e-10);
  }
  CHECK((ps[0].state().velocity - U).norm() < 1e-12);
  CHECK((ps[0].state().position - (Vec<2>(1.2, 1.0) + 0.8 * U)).norm() < 1e-10);
  double deviation = 0;
  for (int c = 0; c < 2; ++c)
    for_each_cell(g.box(),
                  [&](int i, int j, int k) { deviation = std::max(deviation, std::abs(flow.velocity(c)(i, j, k) - U[c])); });
  CHECK(deviation < 1e-10);
}

TEST_CASE("The interface-thickness correlation (3-29) is the thesis's for d = 1 and scales with the body", "[spm]") {
  // Δx = 0.125, Re = 100, CFL = 0.4 (the thesis's sphere set-up); the thesis's ξ divides its
  // f = 1 − r²/a², four times the distance at a unit sphere's surface
  const double xi = spm::interface_thickness(0.125, 1.0, 100.0, 0.4);
  const double thesis =
      std::pow(0.125, 0.1) * (0.17 + 1.44 * std::pow(100.0, -0.35)) * std::pow(4.0, 0.4 + 0.001) * std::pow(100.0, -0.2) * 0.125;
  CHECK(xi == Approx(thesis / 4));
  // the same grid in cells per diameter in other units: ξ scales with the body
  CHECK(spm::interface_thickness(0.125 * 0.003, 0.003, 100.0, 0.4) == Approx(0.003 * xi).epsilon(1e-13));
  CHECK(spm::interface_thickness(0.125, 1.0, 10.0, 0.4) > xi);  // thicker at lower Re
  CHECK_THROWS_WITH(spm::interface_thickness(0.125, 1.0, -1.0, 0.4), Catch::Contains("(3-29)"));
}

TEMPLATE_TEST_CASE_SIG("The smoothed profile of a sphere has the width ξ in length whatever its size", "[spm]", ((int D), D), 2,
                       3) {
  for (const double radius : {0.5, 0.004, 30.0}) {
    const geometry::Shape<D> shape = geometry::Sphere<D>{radius};
    const double l = geometry::surface_length(shape), xi = 0.01 * radius;
    // across the surface along an axis, ℓ f is the signed distance to first order
    Vec<D> inside = Vec<D>::Zero(), outside = Vec<D>::Zero();
    inside[0] = radius - xi;
    outside[0] = radius + xi;
    const auto& sphere = std::get<geometry::Sphere<D>>(shape);
    CHECK(l * sphere.surface(inside) == Approx(xi).epsilon(0.02));
    CHECK(l * sphere.surface(outside) == Approx(-xi).epsilon(0.02));
    CHECK(geometry::size(shape) == Approx(2 * radius));
  }
}

TEST_CASE("Sub-iterations with Aitken relaxation converge for a heavy and a light particle", "[spm]") {
  for (double density : {10.0, 0.5}) {
    grid::Grid<2> g({32, 64}, Vec<2>(0, 0), Vec<2>(1, 2));
    flow::FractionalStep<2> flow(g, grid::BoundaryConditions<2>{}, 0.05);
    flow.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
    rigid::State<2> s;
    s.position = Vec<2>(0.5, 1.0);
    std::vector<particles::Particle<2>> ps;
    ps.emplace_back(0, geometry::Sphere<2>{0.15}, density, s);
    spm::Parameters<2> prm;
    prm.interface_thickness = g.spacing(0);
    prm.gravity = Vec<2>(0, -1);
    spm::TwoProjection<2> coupling(g, prm);
    coupling::Options o;  // Aitken, ε = 0.01
    o.converge_fluid = false;
    int most = 0;
    for (int i = 0; i < 20; ++i) most = std::max(most, coupling.step(flow, ps, 0.01, o));
    INFO("density " << density << ": at most " << most << " sub-iterations");
    CHECK(most < 30);
    // heavy particles sink, light ones rise
    CHECK((density > 1 ? -1.0 : 1.0) * ps[0].state().velocity[1] > 0);
  }
}

TEST_CASE("A particle outside the domain stops the coupling with its id", "[spm]") {
  grid::Grid<2> g({16, 16}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;
  flow::FractionalStep<2> flow(g, bc, 0.1);
  flow.set_initial([](const Vec<2>&) { return Vec<2>(0, 0); });
  rigid::State<2> s;
  s.position = Vec<2>(1.5, 0.5);
  std::vector<particles::Particle<2>> ps;
  ps.emplace_back(7, geometry::Sphere<2>{0.1}, 2.0, s);
  spm::Parameters<2> prm;
  prm.interface_thickness = 0.05;
  spm::TwoProjection<2> coupling(g, prm);
  CHECK_THROWS_WITH(coupling.step(flow, ps, 0.01), Catch::Contains("particle 7 is outside the domain"));
}

// The split penalty (flow::Penalty::split) drops ν∇²(u* − ũ)/(a + χ): it is the penalised
// solve in the inviscid limit, inside the penalty and out, and differs from it with viscosity.
TEST_CASE("The split penalty is the penalised solve without viscosity and departs from it with viscosity", "[spm][flow]") {
  grid::Grid<2> g({32, 32}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> bc;
  bc.set_axis(0, grid::BoundaryCondition<2>::periodic()).set_axis(1, grid::BoundaryCondition<2>::periodic());
  grid::Field<2> chi(g.box(), 0);
  grid::VectorField<2> forcing;
  for (int c = 0; c < 2; ++c) forcing[c] = grid::Field<2>(g.box(), 0);
  const double dt = 0.01;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    const Vec<2> x = g.cell_centre(i, j, k);
    if ((x - Vec<2>(0.5, 0.5)).norm() < 0.2) {
      chi(i, j, k) = 1 / dt;
      forcing[0](i, j, k) = chi(i, j, k) * 0.3;  // u_target = (0.3, 0)
    }
  });
  auto provisional = [&](double nu, bool split) {
    flow::FractionalStep<2> flow(g, bc, nu);
    flow.set_initial([](const Vec<2>& x) { return Vec<2>(std::sin(2 * M_PI * x[1]), std::cos(2 * M_PI * x[0])); });
    flow.begin_step(dt);
    const flow::Penalty<2, double> penalty{&chi, &forcing, split};
    flow.iterate(&penalty);
    return flow.provisional_velocity(0);
  };
  auto largest_difference = [&](const grid::Field<2>& a, const grid::Field<2>& b, bool penalised) {
    double d = 0;
    for_each_cell(g.box(), [&](int i, int j, int k) {
      if ((chi(i, j, k) > 0) == penalised) d = std::max(d, std::abs(a(i, j, k) - b(i, j, k)));
    });
    return d;
  };
  const auto inviscid_split = provisional(1e-12, true), inviscid = provisional(1e-12, false);
  CHECK(largest_difference(inviscid_split, inviscid, true) < 1e-9);
  CHECK(largest_difference(inviscid_split, inviscid, false) < 1e-9);
  const auto viscous_split = provisional(0.01, true), viscous = provisional(0.01, false);
  CHECK(largest_difference(viscous_split, viscous, true) > 1e-3);  // the dropped term, where χ > 0
}

// The force on a disk accelerated from rest at a through fluid at rest is, in the inviscid
// limit, its added mass: F = −C_a ρ_f V a with C_a = 1. The 1P loads carry the rate of the
// inner fluid's momentum: without it they hold that fluid's inertia too (about −2.5 ρ_f V a here).
TEST_CASE("The 1P load on a disk accelerated through fluid at rest converges to its added mass", "[spm]") {
  const double a = 1, nu = 1e-4, L = 6;  // Re = a t d/ν = 4000 at the end: the inviscid limit
  std::vector<double> load;
  for (int n : {8, 16, 32}) {
    grid::Grid<2> g({int(n * L), int(n * L)}, Vec<2>(0, 0), Vec<2>(L, L));
    grid::BoundaryConditions<2> bc;
    bc.set_axis(0, grid::BoundaryCondition<2>::no_slip()).set_axis(1, grid::BoundaryCondition<2>::no_slip());
    flow::FractionalStep<2> flow(g, bc, nu);
    const Vec<2> start(L / 2 + 0.013, L / 2 + 0.021);  // off the grid's symmetry
    std::vector<particles::Particle<2>> ps;
    ps.emplace_back(0, geometry::Sphere<2>{0.5}, 1.0, [&](double t) {
      rigid::State<2> s;
      s.position = start + Vec<2>(0.5 * a * t * t, 0);
      s.velocity = Vec<2>(a * t, 0);
      return s;
    });
    spm::Parameters<2> prm;
    prm.interface_thickness = 0.5 * g.spacing(0);
    spm::OneProjection<2> coupling(g, prm);
    const double V = geometry::volume(ps[0].shape()), dt = 0.16 / n;  // CFL 0.064 at the end
    double sum = 0;
    int count = 0;
    while (flow.time() < 0.4 - 1e-9) {
      coupling.step(flow, ps, dt, coupling::Options{coupling::Method::Aitken});
      if (flow.time() > 0.2) sum += coupling.loads()[0].force[0] / (V * a), ++count;
    }
    load.push_back(sum / count);  // F / (ρ_f V a) over t 0.2–0.4
  }
  // the distance from the added mass shrinks by r1, r2 per halving of Δx
  const double r1 = (load[1] + 1) / (load[0] + 1), r2 = (load[2] + 1) / (load[1] + 1);
  // and the three grids' own limit (Richardson with the observed ratio): −1.10 measured
  const double ratio = (load[2] - load[1]) / (load[1] - load[0]);
  const double limit = load[2] + (load[2] - load[1]) * ratio / (1 - ratio);
  INFO("F/(rho V a) at d/dx 8, 16, 32: " << load[0] << " " << load[1] << " " << load[2] << "; extrapolated " << limit);
  CHECK(load[2] < -1);
  CHECK(r1 > 0.3);
  CHECK(r1 < 0.9);
  CHECK(r2 < 0.9);
  CHECK(ratio > 0);
  CHECK(ratio < 0.9);
  CHECK(std::abs(limit + 1) < 0.15);
}

TEST_CASE("A prescribed particle follows its trajectory and, moving with the stream, feels no force", "[spm]") {
  grid::Grid<2> g({48, 32}, Vec<2>(0, 0), Vec<2>(3, 2));
  grid::BoundaryConditions<2> bc;
  bc.set_axis(0, grid::BoundaryCondition<2>::periodic()).set_axis(1, grid::BoundaryCondition<2>::periodic());
  flow::FractionalStep<2> flow(g, bc, 0.01);
  const Vec<2> U(0.5, -0.25);
  flow.set_initial([&](const Vec<2>&) { return U; });
  std::vector<particles::Particle<2>> ps;
  ps.emplace_back(3, geometry::Sphere<2>{0.25}, 5.0, [&](double t) {
    rigid::State<2> s;
    s.position = Vec<2>(1.5, 1.0) + t * U;
    s.velocity = U;
    return s;
  });
  spm::Parameters<2> prm;
  prm.interface_thickness = g.spacing(0);
  spm::TwoProjection<2> coupling(g, prm);
  for (int i = 0; i < 25; ++i) {
    coupling.step(flow, ps, 0.02);
    REQUIRE(coupling.loads()[0].force.norm() < 1e-10);
  }
  CHECK((ps[0].state().position - (Vec<2>(1.5, 1.0) + 0.5 * U)).norm() < 1e-12);
}

TEST_CASE("Prescribed motions: the in-line oscillation (3-30)/(3-31) and plunging with hold and ramp (4-28)-(4-32)", "[spm]") {
  rigid::State<2> start;
  start.position = Vec<2>(10, 10);
  const auto oscillate = particles::inline_oscillation(start, 0, 1.0, 0.2);
  const auto plunge = particles::plunging(start, 1, 0.5, 0.5, 2.0);
  CHECK(oscillate(2.5).position[0] == Approx(10 - 2 / (2 * M_PI * 0.2)));  // half a period: farthest
  CHECK(plunge(1.9).position[1] == 10);                                    // held for one cycle
  CHECK(plunge(1.9).velocity.norm() == 0);
  // the velocity is the derivative of the position (central differences, O(δ²))
  for (double t : {0.3, 1.7, 2.05, 2.4, 3.3}) {
    const double d = 1e-5;
    for (const auto& motion :
         {std::function<rigid::State<2>(double)>(oscillate), std::function<rigid::State<2>(double)>(plunge)}) {
      const Vec<2> rate = (motion(t + d).position - motion(t - d).position) / (2 * d);
      CHECK((rate - motion(t).velocity).norm() < 1e-6);
    }
  }
  // the ramp: 99% of h0 in a quarter cycle, (1 − e^{−9.2·0.5}) = 0.990
  CHECK(plunge(2.5).position[1] - 10 == Approx(0.5 * (1 - std::exp(-9.2 * 0.5)) * std::sin(M_PI / 2)));
}

TEST_CASE("A body held, or its rotation held, neither moves nor turns until its release", "[spm]") {
  // an ellipse at 45° in a uniform stream feels a force and a torque; held until t = 0.1 it must
  // not turn, and held in place it must not move either
  for (const bool in_place : {false, true}) {
    INFO((in_place ? "held in place" : "rotation held"));
    grid::Grid<2> g({64, 32}, Vec<2>(0, 0), Vec<2>(4, 2));
    grid::BoundaryConditions<2> bc;
    bc.set_axis(0, grid::BoundaryCondition<2>::periodic()).set_axis(1, grid::BoundaryCondition<2>::periodic());
    flow::FractionalStep<2> flow(g, bc, 0.02);
    flow.set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });
    rigid::State<2> s;
    s.position = Vec<2>(2, 1);
    s.orientation = rigid::Orientation<2>(M_PI / 4);
    std::vector<particles::Particle<2>> ps;
    ps.emplace_back(0, geometry::Ellipsoid<2>{Vec<2>(0.4, 0.15)}, 2.0, s,
                    in_place ? particles::Motion::Free : particles::Motion::Rotating);
    if (in_place) ps[0].hold_until(0.1);
    else ps[0].hold_rotation_until(0.1);
    spm::Parameters<2> prm;
    prm.interface_thickness = g.spacing(0);
    spm::TwoProjection<2> coupling(g, prm);
    coupling::Options options;
    options.converge_fluid = false;
    while (flow.time() < 0.1 - 1e-12) coupling.step(flow, ps, 0.02, options);
    CHECK(std::abs(coupling.loads()[0].torque[0]) > 1e-3);  // the flow does push on it
    CHECK(coupling.loads()[0].force.norm() > 1e-3);
    CHECK(ps[0].state().angular_velocity[0] == 0);
    CHECK(ps[0].state().orientation.angle() == Approx(M_PI / 4));
    CHECK(ps[0].state().velocity.norm() == 0);
    CHECK((ps[0].state().position - s.position).norm() < 1e-12);
    for (int n = 0; n < 5; ++n) coupling.step(flow, ps, 0.02, options);
    CHECK(std::abs(ps[0].state().angular_velocity[0]) > 1e-3);  // released, it turns
    if (in_place) CHECK(ps[0].state().velocity.norm() > 1e-3);  // and moves
  }
}

TEST_CASE("A fixed Gaussian bump blocks the channel where it stands and the stream speeds up over it", "[spm]") {
  grid::Grid<2> g({96, 48}, Vec<2>(-4, 0), Vec<2>(8, 4));
  grid::BoundaryConditions<2> bc;
  const auto stream = grid::BoundaryCondition<2>::dirichlet([](const Vec<2>&, double) { return Vec<2>(1, 0); });
  bc.set(0, 0, stream).set(0, 1, grid::BoundaryCondition<2>::convective_outflow()).set(1, 1, grid::BoundaryCondition<2>::slip());
  flow::FractionalStep<2> flow(g, bc, 0.02);
  flow.set_initial([](const Vec<2>&) { return Vec<2>(1, 0); });
  rigid::State<2> s;
  s.position = Vec<2>(0, -0.5);  // the wings lie below the wall
  std::vector<particles::Particle<2>> ps;
  ps.emplace_back(0, geometry::GaussianBump<2>{2.5, 1.0, 3.5, 1.0}, 1.0, s, particles::Motion::Fixed);
  spm::Parameters<2> prm;
  prm.interface_thickness = 0.5 * g.spacing(0);
  spm::TwoProjection<2> coupling(g, prm);
  for (int n = 0; n < 40; ++n) coupling.step(flow, ps, 0.02);
  auto u_at = [&](double x, double y) {
    const int i = int((x + 4) / g.spacing(0)), j = int(y / g.spacing(1));
    return flow.velocity(0)(i, j, 0);
  };
  CHECK(std::abs(u_at(0.0, 0.6)) < 0.05);           // inside the bump (its crest is at y = 2)
  CHECK(u_at(0.0, 3.0) > 1.5);                      // the gap above is 2 of the 4: the stream about doubles
  CHECK(u_at(-3.5, 2.0) == Approx(1).margin(0.3));  // upstream, near the inflow
}

TEST_CASE("The calibrated thickness follows the viscous Courant number and bounds the step", "[spm]") {
  const auto& rule = spm::TwoProjection<2>::calibrated_thickness;
  const double dx = 0.01, nu = 0.5;
  auto xi_over_dx = [&](double sigma) { return rule(dx, nu, sigma * dx * dx / nu) / dx; };
  CHECK(xi_over_dx(0.1) == Approx(0.17 + 1.5 * std::pow(0.1, 0.75)));
  CHECK(xi_over_dx(0.01) < xi_over_dx(0.1));                             // a shorter step lets less fluid into the body
  CHECK_THROWS_WITH(xi_over_dx(0.6), Catch::Contains("max_time_step"));  // beyond what it is trusted for
  CHECK(rule(3 * dx, 9 * nu, 0.1 * dx * dx / nu) == Approx(3 * xi_over_dx(0.1) * dx));  // in any units
  // 1P's default forcing (η = 3) pulls the fluid at the profile's edge twice as hard as 2P's projection (ηφ/(α + ηφ)
  // against φ): its body is the thicker for one ξ, so its calibrated ξ is the thinner
  CHECK(spm::OneProjection<2>::calibrated_thickness(dx, nu, 0.1 * dx * dx / nu) < rule(dx, nu, 0.1 * dx * dx / nu));
  CHECK_THROWS_WITH(rule(dx, 0.0, 1.0), Catch::Contains("calibrated"));
  // in a stream the viscous part is divided by 1 + Re/Re_c: halved at Re_c, the floor c0 kept
  const double dt = 0.1 * dx * dx / nu, re_c = spm::CalibratedThickness::reynolds_scale;
  CHECK(rule(dx, nu, dt, re_c) / dx == Approx(0.17 + 0.5 * 1.5 * std::pow(0.1, 0.75)));
  CHECK(rule(dx, nu, dt, 1e9) / dx == Approx(0.17).epsilon(1e-6));
  CHECK(rule(dx, nu, dt, 0.0) == rule(dx, nu, dt));
  CHECK_THROWS_WITH(rule(dx, nu, dt, -1.0), Catch::Contains("Re ≥ 0"));

  // with it the solver's step stays within σ ≤ 0.5; with a given ξ it does not
  grid::Grid<2> g({32, 32}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::BoundaryConditions<2> lid;
  lid.set(1, 1, grid::BoundaryCondition<2>::moving_wall(Vec<2>(1e-3, 0)));
  spm::Parameters<2> calibrated;
  Solver<2> slow(g, lid, 1.0, calibrated);
  CHECK(slow.time_step(0.5) == Approx(0.5 * g.spacing(0) * g.spacing(0) / 1.0));
  spm::Parameters<2> given;
  given.interface_thickness = g.spacing(0);
  Solver<2> fast(g, lid, 1.0, given);
  CHECK(fast.time_step(0.5) == Approx(0.5 * g.spacing(0) / 1e-3));
}

// A disk towed at U = 1 through fluid at rest (Re 10, d/Δx 8), its mean drag over t 1.5–2 at
// the steps Δt (CFL 0.4) to Δt/8: forcing each step as a whole, the profile's body widens as the
// step shrinks (each halving changes the drag by 0.6–0.9 of the last); with a forcing time τ = Δt
// the drag converges in the step (measured 0.45 for 2P, 0.52 for 1P).
TEMPLATE_TEST_CASE("With a forcing time SPM's drag converges in the step, and at Δt = τ it is the thesis's", "[spm]",
                   spm::TwoProjection<2>, spm::OneProjection<2>) {
  const double h = 1.0 / 8, step = 0.4 * h;
  auto mean_drag = [&](double dt, double forcing_time) {
    grid::Grid<2> g({32, 32}, Vec<2>(0, 0), Vec<2>(4, 4));
    grid::BoundaryConditions<2> bc;
    bc.set_axis(0, grid::BoundaryCondition<2>::periodic()).set_axis(1, grid::BoundaryCondition<2>::periodic());
    flow::FractionalStep<2> flow(g, bc, 0.1);
    std::vector<particles::Particle<2>> ps;
    ps.emplace_back(0, geometry::Sphere<2>{0.5}, 1.0, [](double t) {
      rigid::State<2> s;
      s.position = Vec<2>(1.03 + t, 2.01);
      s.velocity = Vec<2>(1, 0);
      return s;
    });
    spm::Parameters<2> prm;
    prm.interface_thickness = 0.25 * h;
    prm.forcing_time = forcing_time;
    TestType coupling(g, prm);
    double sum = 0;
    int count = 0;
    while (flow.time() < 2 - 1e-9) {
      coupling.step(flow, ps, dt);
      if (flow.time() > 1.5 + 1e-9) sum += coupling.loads()[0].force[0], ++count;
    }
    return sum / count;
  };
  CHECK(mean_drag(step, step) == mean_drag(step, 0));  // τ = Δt: the thesis's forcing exactly
  std::vector<double> own, fixed;
  for (double dt : {step, step / 2, step / 4, step / 8}) own.push_back(mean_drag(dt, 0)), fixed.push_back(mean_drag(dt, step));
  auto last_ratio = [](const std::vector<double>& d) { return (d[3] - d[2]) / (d[2] - d[1]); };
  INFO("drag at dt to dt/8, each step its own forcing: "
       << own[0] << " " << own[1] << " " << own[2] << " " << own[3] << " (last ratio " << last_ratio(own)
       << "); forcing time dt: " << fixed[0] << " " << fixed[1] << " " << fixed[2] << " " << fixed[3] << " (last ratio "
       << last_ratio(fixed) << ")");
  CHECK(std::abs(fixed[3] - fixed[0]) < 0.6 * std::abs(own[3] - own[0]));
  CHECK(std::abs(last_ratio(fixed)) < 0.6);  // first order in the step
  // the calibrated thickness is taken at τ, whatever the step
  spm::Parameters<2> calibrated;
  calibrated.forcing_time = step;
  grid::Grid<2> g({32, 32}, Vec<2>(0, 0), Vec<2>(4, 4));
  grid::BoundaryConditions<2> bc;
  flow::FractionalStep<2> flow(g, bc, 0.1);
  std::vector<particles::Particle<2>> none;
  TestType coupling(g, calibrated);
  coupling.step(flow, none, step / 4);
  CHECK(coupling.interface_thickness() == Approx(TestType::calibrated_thickness(h, 0.1, step)));
  // and a step longer than it holds for is refused with a forcing time too, as max_time_step says
  const double longest = spm::CalibratedThickness::max_step(h, 0.1);
  CHECK(coupling.max_time_step(flow) == Approx(longest));
  calibrated.forcing_time = 1.0;  // ν τ/Δx² = 6.4
  TestType too_long(g, calibrated);
  CHECK_THROWS_WITH(too_long.step(flow, none, step), Catch::Contains("forcing time"));
  flow::FractionalStep<2> other(g, bc, 0.1);  // a refused step leaves its flow's step open
  CHECK_THROWS_WITH(coupling.step(other, none, 1.5 * longest), Catch::Contains("the step Δt"));
}
