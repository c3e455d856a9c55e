#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "dfsi/diagnostics/forces.hpp"
#include "dfsi/diagnostics/trajectory.hpp"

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
