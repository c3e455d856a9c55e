// Builds against the installed headers and runs a few steps of a 2D cavity with both the FFT
// and the CHOLMOD backend, the README's Solver example (a disk sinking in a box) and, with the
// scene component, a scene read from a file and changed in code.
#include <dfsi/dfsi.hpp>
#include <dfsi/linalg/cholmod/cholmod.hpp>
#include <dfsi/solver.hpp>
#include <dfsi/spm/two_projection.hpp>
#ifdef CONSUMER_WITH_PETSC
#include <dfsi/linalg/petsc/petsc.hpp>
#endif
#ifdef CONSUMER_WITH_SCENE
#include <filesystem>
#include <fstream>

#include <dfsi/io/csv.hpp>
#include <dfsi/scene/scene.hpp>

// A lid-driven cavity scene whose lid speed is changed in code; the probe at the centre of the
// top row of cells moves with the lid.
double scene_lid() {
  const auto dir = std::filesystem::temp_directory_path() / "dfsi_consumer_scene";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cavity.toml") << R"toml(
[domain]
dimension = 2
cells = [16, 16]
lower = [0.0, 0.0]
upper = [1.0, 1.0]
[fluid]
viscosity = 0.01
[boundary]
y_high = { type = "moving_wall", velocity = [1.0, 0.0] }
[time]
end = 0.1
[[probe]]
name = "top"
position = [0.5, 0.96875]
)toml";
  auto scene = dfsi::scene::read(dir / "cavity.toml");
  scene.faces[3].velocity[0] = 2.0;  // the lid, twice as fast
  scene.output = dir / "out";
  dfsi::scene::run(scene);
  return dfsi::io::read_table(scene.output / "probes.csv").back()[1];
}
#endif

template <class Backend>
double run() {
  dfsi::grid::Grid<2> g({16, 16}, dfsi::Vec<2>(0, 0), dfsi::Vec<2>(1, 1));
  dfsi::grid::BoundaryConditions<2> bc;
  bc.set(1, 1, dfsi::grid::BoundaryCondition<2>::moving_wall(dfsi::Vec<2>(1, 0)));
  dfsi::flow::FractionalStep<2, Backend> s(g, bc, 0.01);
  s.set_initial([](const dfsi::Vec<2>&) { return dfsi::Vec<2>(0, 0); });
  for (int i = 0; i < 10; ++i) s.step(0.01);
  return s.velocity(0)(8, 15);
}

struct Mine : dfsi::DefaultPolicies {
  template <int d>
  using interface = dfsi::spm::TwoProjection<d>;
  using coupling = dfsi::coupling::QuasiNewton;
};

double sink() {
  dfsi::grid::Grid<2> grid({64, 64}, dfsi::Vec<2>(0, 0), dfsi::Vec<2>(1, 1));
  dfsi::grid::BoundaryConditions<2> bc;
  dfsi::spm::Parameters<2> spm;
  spm.interface_thickness = 0.02;
  spm.gravity = dfsi::Vec<2>(0, -1);
  dfsi::Solver<2, Mine> solver(grid, bc, 1e-2, spm);
  dfsi::rigid::State<2> start;
  start.position = dfsi::Vec<2>(0.5, 0.8);
  solver.add(dfsi::particles::Particle<2>(0, dfsi::geometry::Sphere<2>{0.05}, 2.0, start));
  while (solver.time() < 0.05) solver.step(solver.time_step(0.5));
  return solver.particles()[0].state().velocity[1];
}

int main() {
  const double a = run<dfsi::linalg::Fft>(), b = run<dfsi::linalg::Cholmod>();
  fmt::print("consumer: u = {:.12f} (fft), {:.12f} (cholmod)\n", a, b);
  bool ok = std::abs(a - b) < 1e-10 && a > 0;
#ifdef CONSUMER_WITH_PETSC
  const double c = run<dfsi::linalg::Petsc>();
  fmt::print("consumer: u = {:.12f} (petsc)\n", c);
  ok = ok && std::abs(a - c) < 1e-8;
#endif
  const double v = sink();
  fmt::print("consumer: the disk sinks at {:.4f}\n", v);
  ok = ok && v < 0;
#ifdef CONSUMER_WITH_SCENE
  const double lid = scene_lid();
  fmt::print("consumer: under the lid moving at 2 the fluid moves at {:.4f}\n", lid);
  ok = ok && lid > 0.45 && lid < 2;  // 0.63 under the lid at 2, half that at 1
#endif
  return ok ? 0 : 1;
}
