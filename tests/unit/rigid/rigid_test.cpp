#include <catch2/catch.hpp>

#include <random>

#include "dfsi/io/checkpoint.hpp"
#include "dfsi/rigid/integrator.hpp"
#include "support/scratch.hpp"

using namespace dfsi;
using rigid::Scheme;

namespace {
// Steps with ratios drawn in [0.75, 1.25] around `base`, scaled to end exactly at T.
std::vector<double> variable_steps(double base, double T, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(0.75, 1.25);
  std::vector<double> steps;
  double sum = 0, dt = base;
  while (sum < T) {
    steps.push_back(dt);
    sum += dt;
    double ratio = r(rng);
    if (dt * ratio > 1.5 * base || dt * ratio < 0.66 * base) ratio = 1 / ratio;
    dt *= ratio;
  }
  for (double& s : steps) s *= T / sum;
  return steps;
}

Eigen::Quaterniond exact_rotation(const Eigen::Quaterniond& q0, const Vec<3>& w_body, double t) {
  return q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w_body.norm() * t, w_body.normalized()));
}
}  // namespace

// Renormalisation removes the amplitude part of the error of q̇ = ½ q ⊗ ω, so for a constant
// rotation BDF1 and BDF3 measure one order more than nominal (2 and 4: their leading error
// for an imaginary eigenvalue is real, i.e. a change of |q|); BDF2's leading error is a phase
// error and stays at 2. The test asserts at least the nominal order.
TEST_CASE("Quaternion integration of a constant rotation has the order of its BDF, with variable steps", "[rigid]") {
  const Vec<3> w(0.3, -0.8, 0.5);
  const Eigen::Quaterniond q0 = rigid::Orientation<3>::from_euler(0.3, 1.1, -0.4).quaternion();
  const rigid::MassProperties<3> sphere{1.0, Vec<3>::Ones()};  // isotropic: ω stays constant
  const double T = 2.0;
  for (Scheme scheme : {Scheme::Bdf1, Scheme::Bdf2, Scheme::Bdf3}) {
    const int order = int(scheme);
    std::vector<double> dts, errors;
    for (int n : {40, 80, 160, 320}) {
      const auto steps = variable_steps(T / n, T, 11u + n);
      // exact start-up history, so that the first steps do not lower the order
      std::vector<rigid::State<3>> past;
      std::vector<double> past_steps;
      double t = 0;
      for (int j = 0; j < order; ++j) {
        rigid::State<3> s;
        s.angular_velocity = w;
        s.orientation = rigid::Orientation<3>(exact_rotation(q0, w, t));
        past.push_back(s);
        past_steps.push_back(steps[0]);
        t -= steps[0];
      }
      rigid::Integrator<3> integ(scheme, sphere, past.front());
      integ.set_history(past, past_steps);
      for (double dt : steps) {
        integ.solve(dt, Vec<3>::Zero(), Vec<3>::Zero());
        integ.accept(dt);
      }
      const Eigen::Quaterniond q = integ.current().orientation.quaternion();
      const Eigen::Quaterniond e = exact_rotation(q0, w, T);
      errors.push_back(std::min((q.coeffs() - e.coeffs()).norm(), (q.coeffs() + e.coeffs()).norm()));
      dts.push_back(T / n);
      REQUIRE(std::abs(q.norm() - 1) < 1e-14);  // renormalised
    }
    const double observed = std::log(errors[2] / errors[3]) / std::log(2.0);
    INFO("BDF" << order << " errors " << errors[0] << " … " << errors[3]);
    CHECK(observed > order - 0.15);
  }
}

TEST_CASE("Velocity and position under a time-dependent force converge at the BDF order", "[rigid]") {
  // F = m cos t: V = sin t, X = 1 − cos t
  for (Scheme scheme : {Scheme::Bdf1, Scheme::Bdf2, Scheme::Bdf3}) {
    const int order = int(scheme);
    std::vector<double> errors;
    std::vector<double> hs;
    for (int n : {50, 100, 200, 400, 800}) {
      hs.push_back(3.0 / n);
      double error = 0;  // mean over four random step sequences, so the slope is not one draw's
      for (unsigned seed = 0; seed < 4; ++seed) {
        const auto steps = variable_steps(3.0 / n, 3.0, 5u + n + 1000 * seed);
        std::vector<rigid::State<2>> past;
        std::vector<double> past_steps;
        double t = 0;
        for (int j = 0; j < order; ++j) {
          rigid::State<2> s;
          s.velocity = Vec<2>(std::sin(t), 0);
          s.position = Vec<2>(1 - std::cos(t), 0);
          past.push_back(s);
          past_steps.push_back(steps[0]);
          t -= steps[0];
        }
        rigid::Integrator<2> integ(scheme, {1.0, geometry::Inertia<2>::Ones()}, past.front());
        integ.set_history(past, past_steps);
        t = 0;
        for (double dt : steps) {
          t += dt;
          integ.solve(dt, Vec<2>(std::cos(t), 0), geometry::AngularVector<2>::Zero());
          integ.accept(dt);
        }
        error += 0.25 * (std::abs(integ.current().position[0] - (1 - std::cos(3.0))) +
                         std::abs(integ.current().velocity[0] - std::sin(3.0)));
      }
      errors.push_back(error);
    }
    // least-squares slope: each level draws its own random ratios
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < hs.size(); ++i) {
      const double x = std::log(hs[i]), y = std::log(errors[i]);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    const double k = double(hs.size()), observed = (k * sxy - sx * sy) / (k * sxx - sx * sx);
    INFO("BDF" << order << " order " << observed << ", errors " << errors.front() << " … " << errors.back());
    CHECK(observed > order - 0.15);
    CHECK(observed < order + 0.3);
  }
}

TEST_CASE("Torque-free rotation conserves kinetic energy and angular momentum", "[rigid]") {
  const rigid::MassProperties<3> body{2.0, Vec<3>(1.0, 2.0, 3.0)};  // three distinct moments
  rigid::State<3> s;
  s.angular_velocity = Vec<3>(0.4, 1.0, -0.3);
  s.orientation = rigid::Orientation<3>::from_euler(0.2, 0.5, 0.1);
  const double e0 = rigid::kinetic_energy(body, s);
  const Vec<3> l0 = rigid::angular_momentum(body, s);
  rigid::Integrator<3> integ(Scheme::Bdf3, body, s);
  const double dt = 1e-3;
  double worst_e = 0, worst_l = 0;
  for (int i = 0; i < 10000; ++i) {  // t = 10, several tumbling periods
    integ.solve(dt, Vec<3>::Zero(), Vec<3>::Zero());
    integ.accept(dt);
    worst_e = std::max(worst_e, std::abs(rigid::kinetic_energy(body, integ.current()) - e0) / e0);
    worst_l = std::max(worst_l, (rigid::angular_momentum(body, integ.current()) - l0).norm() / l0.norm());
  }
  INFO("relative drift: energy " << worst_e << ", angular momentum " << worst_l);
  CHECK(worst_e < 1e-5);
  CHECK(worst_l < 1e-5);
}

TEST_CASE("A tumbling body restored from a checkpoint takes the steps of one that never stopped", "[rigid][checkpoint]") {
  const rigid::MassProperties<3> body{2.0, Vec<3>(1.0, 2.0, 3.0)};
  rigid::State<3> s;
  s.angular_velocity = Vec<3>(0.4, 1.0, -0.3);
  s.orientation = rigid::Orientation<3>::from_euler(0.2, 0.5, 0.1);
  const auto step = [](rigid::Integrator<3>& b, int n) {  // variable steps: the BDF3 coefficients change
    const double dt = 0.01 * (1 + 0.3 * (n % 3)), t = 0.01 * n;
    b.solve(dt, Vec<3>(std::sin(t), 1, 0), Vec<3>(0, std::cos(t), 0.5));
    b.accept(dt);
  };
  rigid::Integrator<3> straight(Scheme::Bdf3, body, s), first(Scheme::Bdf3, body, s);
  for (int n = 0; n < 12; ++n) step(straight, n);
  for (int n = 0; n < 5; ++n) step(first, n);
  const auto path = test_support::scratch("dfsi_rigid_test", "tumbling.checkpoint");
  io::write_checkpoint(path, [&](io::CheckpointWriter& w) { first.checkpoint(w, "body."); });
  rigid::Integrator<3> resumed(Scheme::Bdf3, body, rigid::State<3>{});  // at rest, unturned, until restored
  io::CheckpointReader in(path);
  resumed.checkpoint(in, "body.");
  for (int n = 5; n < 12; ++n) step(resumed, n);
  const auto& a = resumed.current();
  const auto& b = straight.current();
  CHECK((a.position - b.position).norm() < 1e-14);
  CHECK((a.velocity - b.velocity).norm() < 1e-14);
  CHECK((a.angular_velocity - b.angular_velocity).norm() < 1e-14);
  CHECK((a.orientation.coefficients() - b.orientation.coefficients()).norm() < 1e-14);
  CHECK(b.angular_velocity.norm() > 0.5);  // and it turned
  // another body's checkpoint is refused
  rigid::Integrator<3> lighter(Scheme::Bdf3, rigid::MassProperties<3>{1.0, Vec<3>(1.0, 2.0, 3.0)}, s);
  io::CheckpointReader again(path);
  CHECK_THROWS_WITH(lighter.checkpoint(again, "body."), Catch::Contains("mass"));
  std::filesystem::remove(path);
}

TEST_CASE("Rotation about the middle principal axis is unstable, about the others stable", "[rigid]") {
  const rigid::MassProperties<3> body{1.0, Vec<3>(1.0, 2.0, 3.0)};
  auto growth = [&](int axis) {
    rigid::State<3> s;
    s.angular_velocity = Vec<3>::Constant(1e-4);
    s.angular_velocity[axis] = 1.0;
    rigid::Integrator<3> integ(Scheme::Bdf3, body, s);
    double largest = 0;
    for (int i = 0; i < 20000; ++i) {  // t = 20
      integ.solve(1e-3, Vec<3>::Zero(), Vec<3>::Zero());
      integ.accept(1e-3);
      Vec<3> off = integ.current().angular_velocity;
      off[axis] = 0;
      largest = std::max(largest, off.norm());
    }
    return largest / (std::sqrt(2.0) * 1e-4);
  };
  const double minor = growth(0), middle = growth(1), major = growth(2);
  INFO("perturbation growth: axis 1 " << minor << ", axis 2 " << middle << ", axis 3 " << major);
  CHECK(middle > 1000);
  CHECK(minor < 10);
  CHECK(major < 10);
}

TEST_CASE("Euler angles convert to Euler parameters as (4-18)-(4-21) and back", "[rigid]") {
  const double phi = 0.7, theta = 1.2, psi = -0.4;
  const auto o = rigid::Orientation<3>::from_euler(phi, theta, psi);
  const auto c = o.coefficients();
  CHECK(c[0] == Approx(std::cos((phi - psi) / 2) * std::sin(theta / 2)));
  CHECK(c[1] == Approx(std::sin((phi - psi) / 2) * std::sin(theta / 2)));
  CHECK(c[2] == Approx(std::sin((phi + psi) / 2) * std::cos(theta / 2)));
  CHECK(c[3] == Approx(std::cos((phi + psi) / 2) * std::cos(theta / 2)));
  const Vec<3> back = o.euler();
  const auto again = rigid::Orientation<3>::from_euler(back[0], back[1], back[2]);
  CHECK(again.quaternion().angularDistance(o.quaternion()) < 1e-12);
}

TEST_CASE("A falling body under constant force follows the exact parabola with BDF2 and BDF3", "[rigid]") {
  for (Scheme scheme : {Scheme::Bdf2, Scheme::Bdf3, Scheme::SymplecticEuler}) {
    rigid::MassProperties<2> m{2.0, geometry::Inertia<2>::Constant(1.0)};
    rigid::State<2> s;
    s.velocity = Vec<2>(1.0, 0.0);
    rigid::Integrator<2> integ(scheme, m, s);
    const Vec<2> force(0.0, -4.0);  // g = 2
    const auto steps = variable_steps(0.01, 1.0, 3);
    for (double dt : steps) {
      integ.solve(dt, force, geometry::AngularVector<2>::Zero());
      integ.accept(dt);
    }
    const Vec<2> exact(1.0, -1.0);  // x = t, y = −g t²/2 at t = 1
    INFO("scheme " << int(scheme));
    CHECK((integ.current().position - exact).norm() < (scheme == Scheme::SymplecticEuler ? 1e-12 : 1e-3));
  }
}

TEST_CASE("Rigid bodies refuse non-positive mass or inertia", "[rigid]") {
  CHECK_THROWS_WITH(rigid::Integrator<2>(Scheme::Bdf3, {0.0, geometry::Inertia<2>::Ones()}, {}),
                    Catch::Contains("must be positive"));
}

// Loads that drag a light body towards a stream (F = −D (V − U), T = −K (ω − Ω) in the world
// frame) make the plain sub-iteration diverge (the gain is D/(M c0) ~ 1e6); given their damping
// the body converges in one pass to the same fixed point.
TEST_CASE("A light body's sub-iteration converges with the loads' damping, to the undamped fixed point", "[rigid]") {
  const rigid::MassProperties<3> light{1e-6, Vec<3>(1e-6, 2e-6, 3e-6)};
  rigid::State<3> s;
  s.orientation = rigid::Orientation<3>::from_euler(0.3, 0.5, 0.7);
  const Vec<3> U(1, 0.5, 0), Omega(0.1, 0.2, 0.3);
  rigid::Damping<3> damping;
  damping.translation = 2.0;
  damping.rotation << 3, 0.5, 0.2, 0.5, 2, 0.1, 0.2, 0.1, 1;
  const double dt = 0.01;
  rigid::Integrator<3> body(Scheme::Bdf2, light, s);
  auto pass = [&](const rigid::Damping<3>& d) {
    const auto& trial = body.trial();
    const Vec<3> w_world = trial.orientation.to_world(trial.angular_velocity);
    const auto& next = body.solve(dt, -damping.translation * (trial.velocity - U), -damping.rotation * (w_world - Omega), d);
    return next;
  };
  double change = 0;
  for (int k = 0; k < 3; ++k) {
    const auto before = body.trial();
    const auto& after = pass(damping);
    change = (after.velocity - before.velocity).norm() + (after.angular_velocity - before.angular_velocity).norm();
  }
  CHECK(change < 1e-9);
  const auto converged = body.trial();
  const auto& undamped = pass({});  // the undamped equations hold at the damped fixed point
  CHECK((undamped.velocity - converged.velocity).norm() < 1e-6);
  CHECK((undamped.angular_velocity - converged.angular_velocity).norm() < 1e-6);
  rigid::Integrator<3> plain(Scheme::Bdf2, light, s);  // without the damping the iterates blow up
  body = plain;
  for (int k = 0; k < 3; ++k) pass({});
  CHECK(body.trial().velocity.norm() > 1e3);
}
