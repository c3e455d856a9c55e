// A scene and the same scene in other units give the same nondimensional trajectory: nothing
// in the methods (SPM's ξ and band, SIM, the step size, the convergence test) may depend on the
// unit of length, time or mass a user writes the scene in.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dfsi/io/csv.hpp"
#include "dfsi/scene/scene.hpp"
#include "support/scratch.hpp"

namespace {

// A unit system by its units in cgs: length L cm, time T s, mass M g.
struct Units {
  const char* name;
  double length, time, mass;
  double velocity() const { return length / time; }
  double density() const { return mass / std::pow(length, 3); }
  double viscosity() const { return length * length / time; }
  double acceleration() const { return length / (time * time); }
};

// The settling disk of Glowinski et al. (examples/05, d = 0.25 cm, ρs = 1.5 g/cm³ in water) on
// 8 cells per diameter, written in units u.
std::string settling_disk(const Units& u, const std::string& method) {
  return fmt::format(R"(
[domain]
dimension = 2
cells = [64, 96]
lower = [0.0, 0.0]
upper = [{L}, {H}]
[fluid]
viscosity = {nu:.17g}
density = {rho:.17g}
gravity = [0.0, {g:.17g}]
[method]
interface = "{method}"
reynolds = 300
coupling = "aitken"
[time]
end = {end:.17g}
cfl = 0.5
[output]
folder = "{method}_{units}"
[[particle]]
shape = "disk"
radius = {r:.17g}
density = {rhos:.17g}
position = [{x:.17g}, {y:.17g}]
)",
                     fmt::arg("L", 2.0 / u.length), fmt::arg("H", 3.0 / u.length), fmt::arg("nu", 0.01 / u.viscosity()),
                     fmt::arg("rho", 1.0 / u.density()), fmt::arg("g", -980.0 / u.acceleration()), fmt::arg("method", method),
                     fmt::arg("end", 0.06 / u.time), fmt::arg("units", u.name), fmt::arg("r", 0.125 / u.length),
                     fmt::arg("rhos", 1.5 / u.density()), fmt::arg("x", 1.0 / u.length), fmt::arg("y", 2.0 / u.length));
}

// The settling sphere of thesis 3.2.3.1 (examples/10: d = 1, ρs/ρf = 10, Re 30 at U = 1) in a
// small box, 4 cells per diameter, written in units u of a sphere of d = 1 cm in 1 g/cm³; its
// forcing is measured over the step of CFL 0.4 at U = 1 (forcing_time, a time).
std::string settling_sphere(const Units& u) {
  return fmt::format(R"(
[domain]
dimension = 3
cells = [16, 16, 24]
lower = [0.0, 0.0, 0.0]
upper = [{W}, {W}, {H}]
[fluid]
viscosity = {nu:.17g}
density = {rho:.17g}
gravity = [0.0, 0.0, {g:.17g}]
[method]
interface = "spm-2p"
reynolds = 30
forcing_time = {tau:.17g}
coupling = "explicit"
[time]
end = {end:.17g}
cfl = 0.2
[output]
folder = "sphere_{units}"
[[particle]]
shape = "sphere"
radius = {r:.17g}
density = {rhos:.17g}
position = [{c:.17g}, {c:.17g}, {z:.17g}]
)",
                     fmt::arg("W", 4.0 / u.length), fmt::arg("H", 6.0 / u.length), fmt::arg("nu", (1.0 / 30) / u.viscosity()),
                     fmt::arg("rho", 1.0 / u.density()), fmt::arg("g", -0.177614 / u.acceleration()),
                     fmt::arg("end", 5.0 / u.time), fmt::arg("tau", 0.1 / u.time), fmt::arg("units", u.name),
                     fmt::arg("r", 0.5 / u.length), fmt::arg("rhos", 10.0 / u.density()), fmt::arg("c", 2.0 / u.length),
                     fmt::arg("z", 4.5 / u.length));
}

// Runs a scene and returns its trajectory in cgs: t, id, position, velocity, orientation, ω.
std::vector<std::vector<double>> trajectory_in_cgs(const std::string& text, const Units& u, int dim) {
  const auto file = test_support::scratch("dfsi_units_test", fmt::format("scene_{}.toml", u.name));
  { std::ofstream(file) << text; }
  const auto scene = dfsi::scene::read(file);
  dfsi::scene::run(scene);
  auto rows = dfsi::io::read_table(scene.output / "trajectory.csv");
  const int orientation = dim == 2 ? 1 : 4;
  for (auto& r : rows) {
    r[0] *= u.time;
    for (int d = 0; d < dim; ++d) r[2 + d] *= u.length, r[2 + dim + d] *= u.velocity();
    for (std::size_t c = 2 + 2 * dim + orientation; c < r.size(); ++c) r[c] /= u.time;  // ω
  }
  return rows;
}

// The largest difference between two trajectories in the run's own scales: times relative to
// the run's end, positions to the body's size d, velocities to the fastest the body went,
// orientations as they are, angular velocities to that speed over d.
double relative_difference(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b, int dim,
                           double d) {
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() > 10);
  double speed = 0;
  for (const auto& r : a) speed = std::max(speed, std::hypot(r[2 + dim], r[3 + dim], dim == 3 ? r[4 + dim] : 0.0));
  const std::size_t orientation = 2 + 2 * dim, rotation = orientation + (dim == 2 ? 1 : 4);
  double worst = 0;
  for (std::size_t c = 0; c < a[0].size(); ++c) {
    const double scale = c == 0                     ? a.back()[0]
                         : c < std::size_t(2 + dim) ? d
                         : c < orientation          ? speed
                         : c < rotation             ? 1.0
                                                    : speed / d;
    for (std::size_t r = 0; r < a.size(); ++r) worst = std::max(worst, std::abs(a[r][c] - b[r][c]) / scale);
  }
  return worst;
}

const Units cgs{"cgs", 1, 1, 1}, si{"si", 100, 1, 1000};

}  // namespace

TEST_CASE("The settling disk gives the same nondimensional trajectory in units of d and in SI units", "[scene][units]") {
  const Units of_d{"of_d", 0.25, std::sqrt(0.25 / 980), 0.25 * 0.25 * 0.25};  // d, √(d/g), ρf d³
  for (const std::string method : {"spm-2p", "spm-1p", "sim"}) {
    INFO(method);
    const auto a = trajectory_in_cgs(settling_disk(of_d, method), of_d, 2);
    const auto b = trajectory_in_cgs(settling_disk(si, method), si, 2);
    CHECK(a.back()[5] < -1);  // it fell: more than 1 cm/s by 0.06 s
    CHECK(relative_difference(a, b, 2, 0.25) < 1e-10);
  }
}

TEST_CASE("The settling sphere gives the same nondimensional trajectory in units of d and in SI units", "[scene][units]") {
  const auto a = trajectory_in_cgs(settling_sphere(cgs), cgs, 3);
  const auto b = trajectory_in_cgs(settling_sphere(si), si, 3);
  CHECK(a.back()[7] < -0.05);  // it fell
  CHECK(relative_difference(a, b, 3, 1.0) < 1e-10);
}
