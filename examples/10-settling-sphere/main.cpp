// A sphere (d = 1, ρs/ρf = 10) settling from rest in a closed box of fluid (thesis section
// 3.2.3.1): gravity is set so that the drag law (3-28) balances the net weight at U = 1,
// Re = 30 (g = ¾ C_D(30) U² / ((ρs/ρf − 1) d), Froude number U²/(g d) = 5.63 as in the thesis),
// so the terminal velocity should come out as 1. Writes the fall history as CSV.
//   usage: settling_sphere [cells per diameter = 6] [2p|1p|sim|sim-fresh] [explicit|aitken] [width = 15] [height = 40]
//                          [end time = 40] [CFL = 0.2] [SIM's hybrid blend C_H = 0.25; 0 the thesis's, inf the spatial]
#include <cstdlib>
#include <string>

#include "interface_method.hpp"

namespace {

using namespace dfsi;

constexpr double reynolds = 30, density_ratio = 10;

double drag_law(double re) {  // (3-28)
  return 24 / re * std::pow(1 + 0.27 * re, 0.43) + 0.47 * (1 - std::exp(-0.04 * std::pow(re, 0.38)));
}

struct Sample {
  double t, z, w;
};

std::vector<Sample> fall(int cells, examples::Interface interface, coupling::Method method, double width, double height,
                         double end_time, double cfl, double hybrid_cells_a_step, io::CsvWriter& csv) {
  const double h = 1.0 / cells, gravity = 0.75 * drag_law(reynolds) / (density_ratio - 1);
  grid::Grid<3> g({int(width * cells), int(width * cells), int(height * cells)}, Vec<3>(0, 0, 0),
                  Vec<3>(width, width, height));
  flow::FractionalStep<3> flow(g, grid::BoundaryConditions<3>{}, 1.0 / reynolds);  // six walls
  flow.set_initial([](const Vec<3>&) { return Vec<3>(0, 0, 0); });
  rigid::State<3> s;
  s.position = Vec<3>(width / 2, width / 2, height - 8);  // 8 diameters below the lid, as in the thesis
  std::vector<particles::Particle<3>> sphere;
  sphere.emplace_back(0, geometry::Sphere<3>{0.5}, density_ratio, s, particles::Motion::Free, rigid::Scheme::Bdf3);
  examples::InterfaceSettings<3> settings;
  settings.reynolds = reynolds;
  settings.cfl = cfl;
  settings.sim.ghost.hybrid_cells_a_step = hybrid_cells_a_step;
  settings.spm.gravity = settings.sim.gravity = Vec<3>(0, 0, -gravity);
  return examples::with_interface(interface, g, settings, [&](auto& coupling) {
    coupling::Options options;
    options.method = method;
    options.converge_fluid = false;

    std::vector<Sample> history{{0, s.position[2], 0}};
    csv.row({0, s.position[2], 0});
    Progress progress(end_time, 10.0);
    long subiterations = 0;
    double dt = 0;
    while (flow.time() < end_time - 1e-12 && sphere[0].state().position[2] > 4) {  // stop 4 d above the floor
      dt = flow::held_step(dt, cfl / std::max(1.0 / h, flow.speed_over_spacing()));  // SIM's columns are per Δt
      subiterations += coupling.step(flow, sphere, dt, options);
      const auto& st = sphere[0].state();
      history.push_back({flow.time(), st.position[2], -st.velocity[2]});
      csv.row({flow.time(), st.position[2], -st.velocity[2]});  // row by row: a run that dies keeps its history
      progress.update(flow.steps(), flow.time(), dt, flow.cfl(dt), int(subiterations / flow.steps()));
    }
    fmt::print("{} steps, {:.1f} sub-iterations a step, {:.0f} s\n", flow.steps(),
               double(subiterations) / flow.steps(), progress.elapsed());
    return history;
  });
}

}  // namespace

int main(int argc, char** argv) try {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 6;
  const auto interface = examples::parse_interface(argc > 2 ? argv[2] : "2p");
  const auto method = argc > 3 && std::string(argv[3]) == "aitken" ? coupling::Method::Aitken : coupling::Method::Explicit;
  const double width = argc > 4 ? std::atof(argv[4]) : 15, height = argc > 5 ? std::atof(argv[5]) : 40;
  const double end_time = argc > 6 ? std::atof(argv[6]) : 40, cfl = argc > 7 ? std::atof(argv[7]) : 0.2;
  if (!(cfl > 0 && cfl <= 1)) fail("settling_sphere: the CFL number is in (0, 1], not {}", cfl);
  const double default_blend = sim::GhostFluid<3>::Options{}.hybrid_cells_a_step;
  const double hybrid_cells_a_step = argc > 8 ? std::atof(argv[8]) : default_blend;
  const auto out = io::results_dir() / "settling_sphere";
  const std::string tag = std::string(method == coupling::Method::Aitken ? "_aitken" : "") +
                          (cfl == 0.2 ? "" : fmt::format("_cfl{:g}", cfl)) +
                          (hybrid_cells_a_step == default_blend ? "" : fmt::format("_ch{:g}", hybrid_cells_a_step));
  io::CsvWriter csv(out / fmt::format("settling_sphere_{}_{}{}.csv", cells, examples::name(interface), tag),
                    {"t", "z", "fall_speed"});
  const auto history = fall(cells, interface, method, width, height, end_time, cfl, hybrid_cells_a_step, csv);
  // terminal velocity: the speed at the end, with its change over the last 2 time units
  const Sample& last = history.back();
  std::size_t i = history.size() - 1;
  while (i > 0 && history[i].t > last.t - 2) --i;
  const double change = (last.w - history[i].w) / (last.t - history[i].t);
  const std::string blend = interface == examples::Interface::Sim ? fmt::format(", hybrid blend C_H {:g}", hybrid_cells_a_step) : "";
  fmt::print("settling sphere, d/dx = {}, {}, {} coupling, CFL {:g}{}: fall speed {:.4f} at t = {:.2f} ({:+.1f}% from 1, "
             "still changing by {:.2e} per unit time); CSV in {}\n",
             cells, examples::label(interface), method == coupling::Method::Aitken ? "Aitken" : "explicit", cfl, blend, last.w,
             last.t, 100 * (last.w - 1), change, out.string());
  return 0;
} catch (const dfsi::Error& e) {
  fmt::print(stderr, "error: {}\n", e.what());
  return 1;
}
