// Broken scenes and particle files, each given to dfsi-run: every one must stop with exit code 1
// and a message that names what is wrong (the key, the column, the folder), never crash and
// never run (a NaN passes every range check unless it is refused by name).
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch.hpp"

namespace fs = std::filesystem;

namespace {
const std::string base = R"([domain]
dimension = 2
cells = [16, 24]
lower = [0.0, 0.0]
upper = [1.0, 1.5]

[fluid]
viscosity = 0.05
density = 1.0
gravity = [0.0, -1.0]

[boundary]
x_low = "wall"
x_high = "wall"

[method]
interface = "spm-2p"
coupling = "aitken"
relaxation = 0.5
epsilon = 0.01
max_subiterations = 50

[time]
end = 0.01
cfl = 0.4
dt_max = 0.01

[output]
folder = "out"
vti_interval = 0

[[particle]]
shape = "disk"
radius = 0.1
density = 1.5
position = [0.5, 0.75]
angle = 0.0
hold_rotation_until = 0.0
hold_until = 0.0
motion = "free"

[[probe]]
name = "p1"
position = [0.5, 1.2]
quantity = "velocity"
)";

const fs::path dir = fs::temp_directory_path() / "dfsi_broken_scenes";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path path = test_support::scratch(dir.filename().string(), name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The base scene with one line replaced (it must be there, once).
std::string with(const std::string& line, const std::string& replacement) {
  const auto at = base.find(line + "\n");
  if (at == std::string::npos || base.find(line + "\n", at + 1) != std::string::npos)
    throw std::logic_error("broken_scenes_test: '" + line + "' is not one line of the base scene");
  return base.substr(0, at) + replacement + "\n" + base.substr(at + line.size() + 1);
}

struct Outcome {
  int code = -1;
  std::string message;
};

Outcome run(const fs::path& scene) {
  const fs::path err = scene.string() + ".err";
  const std::string command = std::string(DFSI_RUN) + " '" + scene.string() + "' > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), text.str()};
}

struct Broken {
  std::string scene;     // the whole text
  std::string expected;  // what the message must name (empty: the scene's file and a line)
};
}  // namespace

TEST_CASE("dfsi-run runs the base scene of the broken ones", "[scene]") {
  const Outcome o = run(write("base.toml", base));
  INFO(o.message);
  CHECK(o.code == 0);
}

TEST_CASE("dfsi-run runs bodies that touch by the collision law the scene names", "[scene]") {
  // two disks a hundredth of a radius into each other (within the collision course) and one on
  // the floor, one with its own surface
  const std::string touching = base + R"(
[collision]
law = "soft_sphere"
restitution = 0.5
friction = 0.2
collision_course = 0.02

[[particle]]
shape = "disk"
radius = 0.1
density = 1.5
position = [0.6999, 0.75]
restitution = 0.8
friction = 0.0

[[particle]]
shape = "disk"
radius = 0.1
density = 1.5
position = [0.5, 0.1]
)";
  const Outcome o = run(write("touching.toml", touching));
  INFO(o.message);
  CHECK(o.code == 0);
  // the thesis's laws (6.3, 6.4), the lubricated soft sphere and the potentials (6-1), (6-2): the
  // same bodies, the surfaces the law's
  for (const std::string law_section :
       {"law = \"simplified_spring\"\ncollision_course = 0.1\nstatic_friction = 0.3\n",
        "law = \"pseudo_pressure\"\nstiffness = 100\nthickness = 0.02\n", "law = \"repulsion\"\nepsilon = 1e-4\nrange = 0.02\n",
        "law = \"lennard_jones\"\nenergy = 1e-4\n", "law = \"soft_sphere\"\nrestitution = 0.9\nlubrication = true\n"}) {
    std::string scene = touching;
    scene.replace(scene.find("law = \"soft_sphere\""),
                  std::string("law = \"soft_sphere\"\nrestitution = 0.5\nfriction = 0.2\ncollision_course = 0.02\n").size(),
                  law_section);
    scene.replace(scene.find("restitution = 0.8\nfriction = 0.0\n"), std::string("restitution = 0.8\nfriction = 0.0\n").size(),
                  "");
    const Outcome thesis = run(write("touching_thesis.toml", scene));
    INFO(law_section << thesis.message);
    CHECK(thesis.code == 0);
  }
}

TEST_CASE("dfsi-run refuses broken scenes by name, with exit code 1", "[scene]") {
  const std::string second_disk = "\n[[particle]]\nshape = \"disk\"\nradius = 0.1\ndensity = 1.5\nposition = [0.55, 0.75]\n";
  const std::string particles_from = "\n[particles]\nfile = ";
  const std::string law = "\n[collision]\nlaw = ";
  write("solid.csv", "shape,size1,density,x,y\ndisk,0.05,1.5abc,0.3,0.4\n");
  write("long_row.csv", "shape,size1,density,x,y\ndisk,0.05,1.5,0.3,0.4,7\n");
  write("empty.csv", "");
  write("colour.csv", "shape,colour,density,x,y\ndisk,red,1.5,0.3,0.4\n");
  write("nan.csv", "shape,size1,density,x,y\ndisk,0.05,1.5,nan,0.4\n");
  write("negative.csv", "shape,size1,density,x,y\ndisk,-0.05,1.5,0.3,0.4\n");
  write("a_file", "not a folder\n");
  const std::vector<Broken> cases{
      {with("dimension = 2", "dimension = 2.5"), "dimension"},
      {with("dimension = 2", "dimension = 4"), "dimension"},
      {with("dimension = 2", "dimension = \"2\""), "dimension"},
      {with("cells = [16, 24]", "cells = [3e9, 24]"), "cells"},
      {with("cells = [16, 24]", "cells = [16.5, 24]"), "cells"},
      {with("cells = [16, 24]", "cells = [1, 24]"), "cells"},
      {with("cells = [16, 24]", "cells = [16]"), "cells"},
      {with("cells = [16, 24]", "cells = [16, -24]"), "cells"},
      {with("cells = [16, 24]", "cells = [16, nan]"), "cells"},
      {with("cells = [16, 24]", "cells = [1000000, 1000000]"), "needs about"},
      {with("lower = [0.0, 0.0]", "lower = [0.0, nan]"), "lower"},
      {with("upper = [1.0, 1.5]", "upper = [inf, 1.5]"), "upper"},
      {with("upper = [1.0, 1.5]", "upper = [0.0, 1.5]"), "upper"},
      {with("viscosity = 0.05", "viscosity = nan"), "viscosity"},
      {with("viscosity = 0.05", "viscosity = -0.05"), "viscosity"},
      {with("viscosity = 0.05", "viscosity = 0.0"), "viscosity"},
      {with("viscosity = 0.05", "viscosity = \"thin\""), "viscosity"},
      {with("density = 1.0", "density = inf"), "density"},
      {with("gravity = [0.0, -1.0]", "gravity = [0.0]"), "gravity"},
      {with("gravity = [0.0, -1.0]", "gravity = [0.0, nan]"), "gravity"},
      {with("x_low = \"wall\"", "x_low = \"wal\""), "x_low"},
      {with("x_low = \"wall\"", "x_low = 3"), "x_low"},
      {with("x_low = \"wall\"", "x_low = { type = \"inflow\" }"), "velocity"},
      {with("x_low = \"wall\"", "x_low = { type = \"inflow\", velocity = [\"1 +\", 0.0] }"), "velocity"},
      {with("x_low = \"wall\"", "x_low = { type = \"moving_wall\", velocity = [\"y\", 0.0] }"), "velocity"},
      {with("x_low = \"wall\"", "x_low = { type = \"inflow\", velocity = [nan, 0.0] }"), "velocity"},
      {with("x_low = \"wall\"", "x_lo = \"wall\""), "x_lo"},
      {with("interface = \"spm-2p\"", "interface = \"spm-3p\""), "interface"},
      {with("coupling = \"aitken\"", "coupling = \"magic\""), "coupling"},
      {with("relaxation = 0.5", "relaxation = nan"), "relaxation"},
      {with("relaxation = 0.5", "relaxation = 5"), "relaxation"},
      {with("epsilon = 0.01", "epsilon = 0"), "epsilon"},
      {with("max_subiterations = 50", "max_subiterations = 1.5"), "max_subiterations"},
      {with("max_subiterations = 50", "max_subiterations = 0"), "max_subiterations"},
      {with("max_subiterations = 50", "max_subiterations = 50\nreynolds = -3"), "reynolds"},
      {with("max_subiterations = 50", "max_subiterations = 50\nreynolds = nan"), "reynolds"},
      {with("max_subiterations = 50", "max_subiterations = 50\nforcing_time = -0.1"), "forcing_time"},
      {with("max_subiterations = 50", "max_subiterations = 50\nthickness = \"3-29\""), "thickness"},
      {with("max_subiterations = 50", "max_subiterations = 50\nthickness = \"thin\""), "thickness"},
      {with("max_subiterations = 50", "max_subiterations = 50\nconverge_fluid = 1"), "converge_fluid"},
      {with("max_subiterations = 50", "max_subiterations = 50\nsim_loads = \"wall\""), "sim_loads"},
      {with("end = 0.01", "end = nan"), "end"},
      {with("end = 0.01", "end = -1"), "end"},
      {with("end = 0.01", "end = inf"), "end"},
      {with("cfl = 0.4", "cfl = 0"), "cfl"},
      {with("cfl = 0.4", "cfl = nan"), "cfl"},
      {with("dt_max = 0.01", "dt_max = -1"), "dt_max"},
      {with("folder = \"out\"", "folder = 3"), "folder"},
      {with("folder = \"out\"", "folder = \"a_file/sub\""), "a_file"},
      {with("vti_interval = 0", "vti_interval = -1"), "vti_interval"},
      {with("vti_interval = 0", "vti_interval = nan"), "vti_interval"},
      {with("shape = \"disk\"", "shape = \"cube\""), "shape"},
      {with("radius = 0.1", "radius = nan"), "radius"},
      {with("radius = 0.1", "radius = -0.1"), "radius"},
      {with("radius = 0.1", ""), "radius"},
      {with("density = 1.5", "density = 0"), "density"},
      {with("density = 1.5", "density = nan"), "density"},
      {with("position = [0.5, 0.75]", "position = [0.5]"), "position"},
      {with("position = [0.5, 0.75]", "position = [0.5, nan]"), "position"},
      {with("position = [0.5, 0.75]", "position = [2.0, 0.75]"), "outside the domain"},
      {with("position = [0.5, 0.75]", "position = [0.05, 0.75]"), "leaves the domain"},
      {with("radius = 0.1", "radius = 2.0"), "leaves the domain"},
      {with("angle = 0.0", "angle = nan"), "angle"},
      {with("angle = 0.0", "angle = inf"), "angle"},
      {with("hold_rotation_until = 0.0", "hold_rotation_until = nan"), "hold_rotation_until"},
      {with("hold_until = 0.0", "hold_until = inf"), "hold_until"},
      {with("motion = \"free\"", "motion = \"spinning\""), "motion"},
      {with("motion = \"free\"", "motion = \"free\"\ncolour = \"red\""), "colour"},
      {base + second_disk, "overlap"},
      {with("[time]", "[timing]"), "timing"},
      {with("[output]", "[outputs]"), "outputs"},
      {with("cells = [16, 24]", "cells = [16, 24"), ""},  // a TOML syntax error: the file and line
      {with("position = [0.5, 1.2]", "position = [0.5, 2.0]"), "position"},
      {with("quantity = \"velocity\"", "quantity = \"vorticity\""), "quantity"},
      {base + "\n[[probe]]\nname = \"p1\"\nposition = [0.5, 1.0]\n", "named twice"},
      {base + particles_from + "\"solid.csv\"\n", "solid.csv:2: column 3 'density'"},
      {base + particles_from + "\"long_row.csv\"\n", "long_row.csv:2: 6 cells"},
      {base + particles_from + "\"empty.csv\"\n", "empty.csv:1"},
      {base + particles_from + "\"colour.csv\"\n", "colour.csv:1: column 2 'colour'"},
      {base + particles_from + "\"nan.csv\"\n", "nan.csv:2: column 4 'x'"},
      {base + particles_from + "\"negative.csv\"\n", "negative.csv:2: [particles] radius"},
      {base + particles_from + "\"missing.csv\"\n", "missing.csv"},
      {base + law + "\"bounce\"\n", "law"},
      {base + "\n[collision]\nrestitution = 0.5\n", "collision law"},
      {base + law + "\"soft_sphere\"\nrestitution = 1.5\n", "restitution"},
      {base + law + "\"soft_sphere\"\nrestitution = nan\n", "restitution"},
      {base + law + "\"soft_sphere\"\nfriction = -0.1\n", "friction"},
      {base + law + "\"soft_sphere\"\ncontact_time = -1\n", "contact_time"},
      {base + law + "\"soft_sphere\"\ncontact_steps = 0.5\n", "contact_steps"},
      {base + law + "\"soft_sphere\"\ncollision_course = 0.7\n", "collision_course"},
      {base + law + "\"soft_sphere\"\nsubsteps = 2\n", "substeps"},
      {base + law + "\"soft_sphere\"\nstiffness = 2\n", "stiffness"},
      {base + law + "\"soft_sphere\"\nlubrication_cells = 2\n", "without lubrication = true"},
      {base + law + "\"soft_sphere\"\nlubrication = true\nlubrication_cells = 0\n", "lubrication_cells"},
      {base + law + "\"soft_sphere\"\nlubrication = true\nlubrication_roughness = 1\n", "lubrication_roughness"},
      {base + law + "\"simplified_spring\"\nlubrication = true\n", "not a parameter of law \"simplified_spring\""},
      {with("motion = \"free\"", "motion = \"free\"\nfriction = 0.2"), "no [collision] law"},
      {base + law + "\"soft_sphere\"\n" + second_disk + "restitution = 0\n", "restitution"},
      {base + law + "\"soft_sphere\"\n" + second_disk, "particles 0 and 1 overlap by 0.15"},
      {base + law + "\"simplified_spring\"\ncollision_course = 0.7\n", "collision_course"},
      {base + law + "\"simplified_spring\"\nstatic_friction = 0.2\nkinetic_friction = 0.3\n", "kinetic_friction"},
      {base + law + "\"simplified_spring\"\nwet = 2\n", "wet"},
      {base + law + "\"simplified_spring\"\ncontact_time = 0.1\n", "not a parameter of law \"simplified_spring\""},
      {base + law + "\"simplified_spring\"\n" + second_disk + "restitution = 0.5\n", "only law = \"soft_sphere\""},
      {base + law + "\"pseudo_pressure\"\nthickness = 0.01\n", "stiffness"},
      {base + law + "\"pseudo_pressure\"\nstiffness = 10\nthickness = 0\n", "thickness"},
      {base + law + "\"pseudo_pressure\"\nstiffness = 10\nthickness = 0.01\nfriction = 0.1\n", "friction"},
      {base + law + "\"repulsion\"\nepsilon = 1e-4\n", "range"},
      {base + law + "\"repulsion\"\nepsilon = 0\nrange = 0.02\n", "epsilon"},
      {base + law + "\"lennard_jones\"\nenergy = 0.4\nrange = 0.02\n", "range"},
      {base + law + "\"lennard_jones\"\n", "energy"},
  };
  REQUIRE(cases.size() >= 100);
  for (std::size_t n = 0; n < cases.size(); ++n) {
    const auto file = write("broken_" + std::to_string(n) + ".toml", cases[n].scene);
    const Outcome o = run(file);
    INFO("case " << n << " (" << file.string() << "): " << o.message);
    CHECK(o.code == 1);
    const std::string expected = cases[n].expected.empty() ? file.filename().string() + ":" : cases[n].expected;
    CHECK(o.message.find(expected) != std::string::npos);
    CHECK(o.message.find("terminate") == std::string::npos);
  }
}

TEST_CASE("A particle file with Windows line ends reads as one with Unix ones", "[scene]") {
  write("crlf.csv", "shape,size1,density,x,y\r\ndisk,0.05,1.5,0.3,0.4\r\n");
  const Outcome o = run(write("crlf.toml", with("[[particle]]", "[particles]\nfile = \"crlf.csv\"\n\n[[particle]]")));
  INFO(o.message);
  CHECK(o.code == 0);
}

namespace {
std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

TEST_CASE("A diverging run stops within 10 steps of the first sign, with its last good state kept", "[scene]") {
  // a disk 20 times lighter than the fluid under explicit coupling: the added-mass instability
  const std::string light = R"([domain]
dimension = 2
cells = [32, 64]
lower = [0.0, 0.0]
upper = [1.0, 2.0]

[fluid]
viscosity = 0.01
gravity = [0.0, -1.0]

[method]
interface = "spm-2p"
coupling = "explicit"

[time]
end = 2.0

[output]
folder = "light"

[[particle]]
shape = "disk"
radius = 0.1
density = 0.05
position = [0.5, 0.7]
)";
  const auto scene = write("light.toml", light);
  fs::remove_all(dir / "light");
  const Outcome o = run(scene);
  INFO(o.message);
  CHECK(o.code == 1);
  const auto at = o.message.find("diverged at step "), sign = o.message.find("the state of step ");
  REQUIRE(at != std::string::npos);
  REQUIRE(sign != std::string::npos);
  const long stopped = std::stol(o.message.substr(at + 17)), good = std::stol(o.message.substr(sign + 18));
  CHECK(stopped - good <= 10);
  CHECK(fs::exists(dir / "light" / "checkpoint"));
  CHECK(read_text(dir / "light" / "summary.toml").find("status = \"diverged\"") != std::string::npos);
  // no row after the kept state: the trajectory has the start and the good steps only
  std::ifstream trajectory(dir / "light" / "trajectory.csv");
  long rows = -1;  // the header
  for (std::string line; std::getline(trajectory, line);) ++rows;
  CHECK(rows == good + 1);
}

TEST_CASE("Two runs of the settling-disk scene write the same bytes", "[scene]") {
  std::string text = read_text(fs::path(DFSI_SOURCE_DIR) / "examples/05-settling-disk/settling_disk.toml");
  const auto end = text.find("end = 0.5");
  REQUIRE(end != std::string::npos);
  text.replace(end, 9, "end = 0.01");
  for (const char* name : {"first", "second"}) {
    const auto folder = text.find("folder = ");
    REQUIRE(folder != std::string::npos);
    const std::string scene = text.substr(0, folder) + "folder = \"" + name + "\"\n" + text.substr(text.find('\n', folder) + 1);
    const Outcome o = run(write(std::string("disk_") + name + ".toml", scene));
    INFO(o.message);
    REQUIRE(o.code == 0);
  }
  for (const char* series : {"trajectory.csv", "loads.csv"}) {
    INFO(series);
    const auto a = read_text(dir / "first" / series), b = read_text(dir / "second" / series);
    CHECK(a.size() > 100);
    CHECK(a == b);
  }
  CHECK(read_text(dir / "first" / "summary.toml").find("status = \"finished\"") != std::string::npos);
}
