#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "dfsi/diagnostics/forces.hpp"
#include "dfsi/diagnostics/periodic_array.hpp"
#include "dfsi/diagnostics/sphere_wake.hpp"
#include "dfsi/diagnostics/trajectory.hpp"
#include "dfsi/grid/grid.hpp"

using namespace dfsi;

TEST_CASE("Strouhal number of a sampled oscillation after its transient", "[diagnostics]") {
  std::vector<double> t, lift;
  const double f = 0.165;  // a cylinder's shedding frequency at Re ≈ 100, D = U = 1
  for (int i = 0; i < 4000; ++i) {
    t.push_back(0.05 * i);
    lift.push_back(0.3 + 0.8 * std::sin(2 * M_PI * f * t.back() + 0.4) * (1 - std::exp(-t.back() / 20)) +
                   (t.back() < 30 ? 2.0 * std::exp(-t.back()) : 0.0));
  }
  CHECK(diagnostics::strouhal(t, lift, 1.0, 1.0, 60.0) == Approx(f).epsilon(2e-3));
  CHECK(diagnostics::force_coefficient(1.0, 1.0, 2.0, 0.5) == Approx(1.0));
  CHECK_THROWS_WITH(diagnostics::strouhal(t, std::vector<double>(t.size(), 1.0), 1.0, 1.0, 10.0),
                    Catch::Contains("no period to measure"));
}

TEST_CASE("Trajectories are written one row per particle and time", "[diagnostics]") {
  const auto path = std::filesystem::temp_directory_path() / "dfsi_trajectory.csv";
  std::vector<particles::Particle<3>> ps;
  rigid::State<3> s;
  s.position = Vec<3>(1, 2, 3);
  ps.emplace_back(4, geometry::Sphere<3>{0.5}, 2.0, s);
  {
    diagnostics::TrajectoryWriter<3> w(path);
    w.write(0.0, ps);
    w.write(0.5, ps);
  }
  std::ifstream in(path);
  std::string header, first, second;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  CHECK(header == "t,id,x,y,z,vx,vy,vz,e1,e2,e3,eta,omega_body_x,omega_body_y,omega_body_z");
  CHECK(first.rfind("0,4,1,2,3,0,0,0,0,0,0,1,", 0) == 0);
  CHECK(second.rfind("0.5,4,", 0) == 0);
}

// A field along a sphere's wall, u_t = τ(θ) δ + c δ² at δ off the wall with τ = k (θ_s − θ):
// the wall shear changes sign at θ_s = 120°. c > 0 (an adverse pressure gradient) keeps the
// flow half a cell off the wall forward for longer: the sign of u_t there read 123.9°. The
// wall-shear estimate reads 121.3°, the rest being the error of trilinear sampling.
TEST_CASE("The sphere wake's separation angle is where the wall shear changes sign", "[diagnostics]") {
  const int n = 48;
  const grid::Grid<3> g({n, n, n}, Vec<3>(-1.5, -1.5, -1.5), Vec<3>(1.5, 1.5, 1.5));
  const double R = 0.5, k = 1.0, c = 1.0, separation = 120 * M_PI / 180;
  grid::VectorField<3> u{grid::Field<3>(g.box(), 1), grid::Field<3>(g.box(), 1), grid::Field<3>(g.box(), 1)};
  for_each_cell(g.box(), [&](int i, int j, int l) {
    const Vec<3> x = g.cell_centre(i, j, l);
    const double r = x.norm(), rho = std::hypot(x[1], x[2]);
    if (rho < 1e-12) return;
    const double theta = std::acos(-x[0] / r), delta = r - R;
    const Vec<3> e(0, x[1] / rho, x[2] / rho);
    const Vec<3> tangent = std::sin(theta) * Vec<3>::UnitX() + std::cos(theta) * e;
    const Vec<3> v = (k * (separation - theta) * delta + c * delta * delta) * tangent;
    for (int d = 0; d < 3; ++d) u[std::size_t(d)](i, j, l) = v[d];
  });
  const auto w = dfsi::diagnostics::measure_sphere_wake(u, g, Vec<3>::Zero());
  CHECK(w.separation_angle == Approx(120).margin(1.5));
  CHECK(w.length == 0);  // no reversed flow on the axis
}

TEST_CASE("The Stokes drag of a periodic array matches Zick and Homsy, and the hydrodynamic radius inverts it", "[diagnostics]") {
  // Zick & Homsy (1982), Table 2, simple cubic: K = 2.008 at c = 0.027, 2.810 at 0.064
  CHECK(diagnostics::array_drag_factor<3>(0.027) == Approx(2.008).epsilon(1e-3));
  CHECK(diagnostics::array_drag_factor<3>(0.064) == Approx(2.810).epsilon(2e-3));
  CHECK(diagnostics::array_drag_factor<3>(1e-9) == Approx(1).epsilon(2e-3));  // an isolated sphere: Stokes
  CHECK_THROWS_WITH(diagnostics::array_drag_factor<3>(0.6), Catch::Contains("solid fraction"));
  for (const double a : {0.5, 0.9}) {
    const double L = 3, U = 0.01;
    const double c3 = 4 * M_PI / 3 * a * a * a / (L * L * L), c2 = M_PI * a * a / (L * L);
    const double f3 = 6 * M_PI * a * U * diagnostics::array_drag_factor<3>(c3);
    const double f2 = 4 * M_PI * U * diagnostics::array_drag_factor<2>(c2);
    CHECK(diagnostics::hydrodynamic_radius<3>(f3, 1.0, U, L) == Approx(a).epsilon(1e-10));
    CHECK(diagnostics::hydrodynamic_radius<2>(f2, 1.0, U, L) == Approx(a).epsilon(1e-10));
  }
}
