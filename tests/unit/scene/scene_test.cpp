#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "dfsi/core/error.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/scene/scene.hpp"

namespace fs = std::filesystem;

namespace {
const char* base_scene = R"(
[domain]
dimension = 2
cells = [16, 24]
lower = [0.0, 0.0]
upper = [1.0, 1.5]

[fluid]
viscosity = 0.05
gravity = [0.0, -1.0]

[boundary]
x_low = "periodic"
x_high = "periodic"
y_high = { type = "moving_wall", velocity = [0.5, 0.0] }

[method]
interface = "spm-1p"
interface_thickness = 0.05
coupling = "constant"

[time]
end = 0.1
cfl = 0.4

[output]
folder = "out"
)";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "dfsi_scene_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}
}  // namespace

TEST_CASE("A scene file is read with every section", "[scene]") {
  const auto file = write("good.toml", std::string(base_scene) + R"(
[[particle]]
shape = "ellipse"
semi_axes = [0.1, 0.05]
density = 2.0
position = [0.5, 0.75]
angle = 0.3
hold_rotation_until = 0.05
hold_until = 0.02
)");
  const auto s = dfsi::scene::read(file);
  CHECK(s.dimension == 2);
  CHECK(s.cells[1] == 24);
  CHECK(s.viscosity == 0.05);
  CHECK(s.faces[0].kind == "periodic");
  CHECK(s.faces[3].kind == "moving_wall");
  CHECK(s.faces[3].velocity[0].is_constant());
  CHECK(s.faces[3].velocity[0](0, 0, 0, 0) == 0.5);
  CHECK(s.faces[2].kind == "wall");
  CHECK(s.interface == "spm-1p");
  CHECK(s.coupling == "constant");
  CHECK(s.sim_loads == "momentum");  // SIM's default loads
  REQUIRE(s.particles.size() == 1);
  CHECK(s.particles[0].size[1] == 0.05);
  CHECK(s.particles[0].euler[0] == 0.3);
  CHECK(s.particles[0].hold_rotation_until == 0.05);
  CHECK(s.particles[0].hold_until == 0.02);
  CHECK(s.output == file.parent_path() / "out");
}

TEST_CASE("A scene chooses SIM's loads", "[scene]") {
  std::string text = base_scene;
  text.replace(text.find("coupling = \"constant\""), 0, "sim_loads = \"tractions\"\n");
  CHECK(dfsi::scene::read(write("tractions.toml", text)).sim_loads == "tractions");
}

TEST_CASE("Scene errors name the file, line, key and reason", "[scene]") {
  SECTION("unknown key") {
    std::string text = base_scene;
    text.replace(text.find("coupling = \"constant\""), 0, "colour = \"red\"\n");
    const auto file = write("unknown.toml", text);
    CHECK_THROWS_WITH(dfsi::scene::read(file), Catch::Contains("unknown.toml:20: [method] colour: unknown key"));
  }
  SECTION("missing key") {
    std::string text = base_scene;
    text.erase(text.find("end = 0.1"), 9);
    CHECK_THROWS_WITH(dfsi::scene::read(write("missing.toml", text)), Catch::Contains("[time] end: missing"));
  }
  SECTION("value out of range") {
    std::string text = base_scene;
    text.replace(text.find("viscosity = 0.05"), 16, "viscosity = -1.0");
    CHECK_THROWS_WITH(dfsi::scene::read(write("range.toml", text)), Catch::Contains("[fluid] viscosity: must be > 0, not -1"));
  }
  SECTION("a choice that does not exist") {
    std::string text = base_scene;
    text.replace(text.find("\"spm-1p\""), 8, "\"ibm\"");
    CHECK_THROWS_WITH(dfsi::scene::read(write("choice.toml", text)),
                      Catch::Contains("[method] interface: 'ibm' is not one of sim, sim-fresh, spm-1p, spm-2p"));
  }
  SECTION("a thickness rule that cannot be applied") {
    std::string text = base_scene;
    text.replace(text.find("coupling = \"constant\""), 0, "thickness = \"3-29\"\n");
    CHECK_THROWS_WITH(dfsi::scene::read(write("both.toml", text)),
                      Catch::Contains("[method] thickness: names a rule for ξ, and interface_thickness gives ξ"));
    text.erase(text.find("interface_thickness = 0.05"), 26);
    CHECK_THROWS_WITH(dfsi::scene::read(write("no_re.toml", text)), Catch::Contains("needs the particle Reynolds number"));
    text.replace(text.find("\"3-29\""), 6, "\"thin\"");
    CHECK_THROWS_WITH(dfsi::scene::read(write("rule.toml", text)), Catch::Contains("'thin' is not one of 3-29, calibrated"));
    text.replace(text.find("\"thin\""), 6, "\"3-29\"\nreynolds = 40");
    CHECK(dfsi::scene::read(write("rule.toml", text)).thickness == "3-29");
  }
  SECTION("a particle outside the domain") {
    const auto file = write("outside.toml", std::string(base_scene) + R"(
[[particle]]
shape = "disk"
radius = 0.1
density = 2.0
position = [0.5, 2.0]
)");
    CHECK_THROWS_WITH(dfsi::scene::read(file), Catch::Contains("lies outside the domain"));
  }
}

TEST_CASE("Particles come from a CSV file, one line each", "[scene]") {
  write("particles.csv",
        "shape,size1,density,x,y,vx,vy\ndisk,0.05,2.0,0.3,0.4,0.0,0.1\ndisk,0.05,1.5,0.7,0.4,0.0,0.0\n"
        "disk,0.04,3.0,0.5,1.0,0.1,0.0\n");
  const auto file = write("csv.toml", std::string(base_scene) + "\n[particles]\nfile = \"particles.csv\"\n");
  const auto s = dfsi::scene::read(file);
  REQUIRE(s.particles.size() == 3);
  CHECK(s.particles[1].density == 1.5);
  CHECK(s.particles[2].size[0] == 0.04);
  CHECK(s.particles[0].velocity[1] == 0.1);
  write("bad.csv", "shape,size1,density,x,y\ndisk,0.05,heavy,0.3,0.4\n");
  const auto bad = write("bad.toml", std::string(base_scene) + "\n[particles]\nfile = \"bad.csv\"\n");
  CHECK_THROWS_WITH(dfsi::scene::read(bad), Catch::Contains("bad.csv:2: column 3 'density': 'heavy' is not a finite number"));
}

TEST_CASE("dfsi-run runs the solver a scene names", "[scene]") {
  const auto file = write("run.toml", std::string(base_scene) + R"(
[[particle]]
shape = "disk"
radius = 0.1
density = 2.0
position = [0.5, 0.75]
)");
  const auto s = dfsi::scene::read(file);
  CHECK(dfsi::scene::run(s) == 0);
  std::ifstream in(s.output / "trajectory.csv");
  std::string header, line, last;
  std::getline(in, header);
  int rows = 0;
  while (std::getline(in, line)) {
    last = line;
    ++rows;
  }
  CHECK(rows > 2);
  CHECK(header.rfind("t,id,x,y,vx,vy", 0) == 0);
}

// The same falling disk with SPM and with SIM, hybridised or not: the scene names the method.
TEST_CASE("A scene runs SIM as it runs SPM", "[scene]") {
  const std::string disk = R"(
[[particle]]
shape = "disk"
radius = 0.15
density = 2.0
position = [0.5, 0.75]
)";
  auto final_fall_speed = [&](const std::string& method) {
    std::string text = std::string(base_scene) + disk;
    auto replace = [&text](const std::string& from, const std::string& to) { text.replace(text.find(from), from.size(), to); };
    replace("interface = \"spm-1p\"", "interface = \"" + method + "\"");
    replace("cells = [16, 24]", "cells = [32, 48]");  // d/dx 9.6
    replace("folder = \"out\"", "folder = \"out_" + method + "\"");
    const auto s = dfsi::scene::read(write("method_" + method + ".toml", text));
    REQUIRE(dfsi::scene::run(s) == 0);
    std::ifstream in(s.output / "trajectory.csv");
    std::string line, last;
    while (std::getline(in, line)) last = line;
    std::vector<double> values;
    std::stringstream row(last);
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::stod(cell));
    return -values.at(5);  // t, id, x, y, vx, vy
  };
  const double spm = final_fall_speed("spm-2p"), sim = final_fall_speed("sim"), fresh = final_fall_speed("sim-fresh");
  INFO("fall speed at t = 0.1: SPM 2P " << spm << ", SIM " << sim << ",\nSIM fresh only " << fresh);
  CHECK(spm > 0.01);
  CHECK(std::abs(sim - spm) < 0.3 * spm);
  CHECK(std::abs(fresh - spm) < 0.3 * spm);
}

TEST_CASE("A Gaussian bump is a fixed body whose origin may lie below the wall", "[scene]") {
  const std::string bump = R"(
[[particle]]
shape = "gaussian_bump"
height = 0.4
width = 20.0
half_length = 0.5
position = [0.5, -0.1]
)";
  const auto file = write("bump.toml", std::string(base_scene) + bump + R"(
[[particle]]
shape = "disk"
radius = 0.1
density = 2.0
position = [0.3, 1.0]
)");
  const auto s = dfsi::scene::read(file);
  REQUIRE(s.particles.size() == 2);
  CHECK(s.particles[0].motion == "fixed");
  CHECK(s.particles[0].bump[1] == 20.0);
  CHECK(s.particles[0].bump[3] == 1.0);  // depth by default
  CHECK(dfsi::scene::run(s) == 0);
  const auto moving = write("bump_moving.toml", std::string(base_scene) + bump + "motion = \"free\"\n");
  CHECK_THROWS_WITH(dfsi::scene::read(moving), Catch::Contains("motion"));
}

TEST_CASE("Every scene file shipped with the examples reads", "[scene]") {
  int scenes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(DFSI_SOURCE_DIR) / "examples"))
    if (entry.path().extension() == ".toml") {
      INFO(entry.path().string());
      CHECK_NOTHROW(dfsi::scene::read(entry.path()));
      ++scenes;
    }
  CHECK(scenes >= 6);
}

// Poiseuille flow between walls at y = 0 and 1, mean speed 1: u = 6 y (1 − y), dp/dx = −12 ν.
TEST_CASE("A scene's inflow and initial flow may be expressions of x, y, z and t, and its probes record the flow", "[scene]") {
  const char* channel = R"toml(
[domain]
dimension = 2
cells = [32, 16]
lower = [0.0, 0.0]
upper = [2.0, 1.0]

[fluid]
viscosity = 0.1
initial_velocity = ["6*y*(1-y)", 0]

[boundary]
x_low = { type = "inflow", velocity = ["6*y*(1-y) * min(1, 1 + t)", "0"] }
x_high = "convective_outflow"

[method]
interface = "spm-2p"

[time]
end = 0.2

[output]
folder = "out_poiseuille"

[[probe]]
name = "centre"
position = [1.0, 0.5]

[[probe]]
name = "upstream"
position = [0.5, 0.5]
quantity = "pressure"

[[probe]]
name = "downstream"
position = [1.5, 0.5]
quantity = "pressure"
)toml";
  const auto s = dfsi::scene::read(write("poiseuille.toml", channel));
  REQUIRE(s.probes.size() == 3);
  CHECK(s.faces[0].velocity[0].text() == "6*y*(1-y) * min(1, 1 + t)");
  CHECK(s.faces[0].velocity[0](0, 0.5, 0, 0.1) == Approx(1.5));
  REQUIRE(dfsi::scene::run(s) == 0);
  const auto rows = dfsi::io::read_table(s.output / "probes.csv");
  REQUIRE(rows.size() > 2);
  const auto& last = rows.back();  // t, centre_u, centre_v, upstream_p, downstream_p
  REQUIRE(last.size() == 5);
  const double between_centres = 6 * (0.5 - 1.0 / 32) * (0.5 + 1.0 / 32);  // the two cells around y = 0.5, linearly
  CHECK(last[1] == Approx(between_centres).epsilon(0.01));
  CHECK(std::abs(last[2]) < 1e-3);
  CHECK((last[4] - last[3]) / 1.0 == Approx(-12 * 0.1).epsilon(0.05));  // dp/dx over the unit between them
}

TEST_CASE("A scene's expressions and probes are refused by name when wrong", "[scene]") {
  auto error_of = [](const std::string& text) {
    try {
      dfsi::scene::read(write("expression_error.toml", text));
    } catch (const dfsi::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto with = [](const std::string& from, const std::string& to) {
    std::string text = base_scene;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  CHECK_THAT(error_of(with("gravity = [0.0, -1.0]", "initial_velocity = [\"6*y*(1-\", 0]")),
             Catch::Contains("expression_error.toml:") && Catch::Contains("initial_velocity[0]") && Catch::Contains("6*y*(1-"));
  CHECK_THAT(error_of(with("gravity = [0.0, -1.0]", "initial_velocity = [\"q*y\", 0]")),
             Catch::Contains("initial_velocity[0]") && Catch::Contains("q*y"));
  CHECK_THAT(error_of(with("velocity = [0.5, 0.0]", "velocity = [\"0.5*t\", 0.0]")),
             Catch::Contains("y_high") && Catch::Contains("moving_wall"));
  CHECK_THAT(error_of(std::string(base_scene) + "\n[[probe]]\nname = \"p\"\nposition = [0.5, 2.0]\n"),
             Catch::Contains("probe 'p'") && Catch::Contains("outside"));
  CHECK_THAT(error_of(std::string(base_scene) + "\n[[probe]]\nname = \"p\"\nposition = [0.5, 0.5]\nquantity = \"vorticity\"\n"),
             Catch::Contains("quantity") && Catch::Contains("vorticity"));
}
