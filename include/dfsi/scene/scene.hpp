#pragma once
// A scene file (TOML): domain, fluid (its initial velocity as expressions of x, y, z), boundaries
// (inflow velocities as expressions of x, y, z, t), particles (inline or from a CSV file), method
// (SPM with one or two projections, SIM hybridised or with fresh nodes alone), coupling,
// integrator, collision law, time, output and probes. Every key is checked: an unknown key, a missing one or a
// value out of range stops with the file, line, key and reason (DESIGN decision 6). The
// component dfsi::scene (built when toml++ and muParser are found): a program may read a
// scene, change it, and run it.
//
//   auto scene = dfsi::scene::read("cylinder.toml");
//   scene.end_time = 2;
//   dfsi::scene::run(scene);
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dfsi/collision/parameters.hpp"
#include "dfsi/scene/expression.hpp"

namespace dfsi::scene {

struct Face {
  std::string kind = "wall";             // wall, moving_wall, inflow, slip, periodic, zero_gradient, convective_outflow
  std::array<Expression, 3> velocity{};  // of x, y, z, t for an inflow; numbers for a moving wall
};

// A point where the run records the velocity or the pressure over time (probes.csv).
struct ProbeSpec {
  std::string name;
  std::array<double, 3> position{};
  std::string quantity = "velocity";  // or "pressure"
};

struct ParticleSpec {
  std::string shape;                           // disk/sphere, ellipse/ellipsoid, rectangle/block, gaussian_bump
  std::array<double, 3> size{};                // radius, or semi-axes, or half-extents
  std::array<double, 4> bump{10, 0.2, 10, 1};  // height, width, half_length, depth of (7-1)
  double density = 1;
  std::array<double, 3> position{}, velocity{};
  std::array<double, 3> euler{};  // angle in 2D (first entry), Euler angles (φ, θ, ψ) in 3D
  std::string motion = "free";
  double hold_rotation_until = -1e300;  // rotation held (no torque) up to this time
  double hold_until = -1e300;           // held (not accelerating, not turning) up to this time
  // its surface where it differs from the collision law's (collision::ContactMaterial)
  std::optional<double> restitution, tangential_restitution, friction;
};

// How bodies touch ([collision]): law "none" (they may not), "soft_sphere" (the key
// `collision_course` is max_overlap), "simplified_spring" (thesis 6.3), "pseudo_pressure" (6.4),
// or the repulsive potentials "repulsion" (6-2) and "lennard_jones" (6-1), each with its
// parameters.
struct CollisionSpec {
  std::string law = "none";
  collision::SoftSphereParameters soft_sphere;
  collision::SimplifiedSpringParameters simplified_spring;  // viscosity: the scene's fluid's, if wet
  collision::PseudoPressureParameters pseudo_pressure;
  collision::Repulsion repulsion;
  collision::LennardJones lennard_jones;
};

struct Scene {
  std::filesystem::path file;
  int dimension = 2;
  std::array<int, 3> cells{1, 1, 1};
  std::array<double, 3> lower{}, upper{};
  double viscosity = 0, fluid_density = 1;
  std::array<double, 3> gravity{};
  std::array<Expression, 3> initial_velocity{};  // of the fluid, of x, y, z
  std::array<Face, 6> faces;                     // x_low, x_high, y_low, y_high, z_low, z_high
  std::string interface = "spm-1p";              // spm-1p (the default, as DefaultPolicies), spm-2p, sim, sim-fresh
  // SPM's ξ; 0: by the rule `thickness` names, "calibrated" (at the particle Reynolds number
  // `reynolds`, 0: Stokes flow) or "3-29" (from Δx, d, Re and CFL; needs `reynolds`)
  double interface_thickness = 0, reynolds = 0;
  std::string thickness = "calibrated";
  // SPM: the time the forcing is measured over (spm::Parameters::forcing_time); 0: each step's own
  double forcing_time = 0;
  // SIM: its loads by the momentum balance of the fluid around each body ("momentum", the
  // default) or from the surface tractions ("tractions"): sim::LoadsFrom
  std::string sim_loads = "momentum";
  std::string coupling = "aitken", integrator = "bdf3";
  // the scales of the convergence test (4-27); 0: the smallest body's size, and the fastest of
  // the boundary, the initial flow and √(a d) for the acceleration a gravity gives a body
  double relaxation = 0.5, epsilon = 0.01, velocity_scale = 0, length_scale = 0;
  int max_subiterations = 100;
  bool converge_fluid = false;
  double end_time = 1, cfl = 0.5, dt_max = 1e30;
  std::filesystem::path output = "results";
  double vti_interval = 0;
  CollisionSpec collision;
  std::vector<ParticleSpec> particles;
  std::vector<ProbeSpec> probes;
};

// Reads and checks a scene; relative paths (particle CSV, output) are relative to the file.
Scene read(const std::filesystem::path& file);

// How dfsi-run runs a scene.
struct RunOptions {
  // A checkpoint of the whole run (flow, bodies, method, output counters) is written to
  // <output>/checkpoint this often (wall time) and removed when the run ends.
  double checkpoint_seconds = 300;
  // Go on from <output>/checkpoint, with the trajectory cut back to the checkpoint's time;
  // refused if there is none or it is of another scene.
  bool restart = false;
  // FFTW's plans (linalg::export_fft_wisdom): read from this file if it is there, written to it
  // as the run plans, so that runs given the same file plan alike and agree to the last bit.
  // Empty: linalg::shared_fft_wisdom(), the plans shared by the runs on this machine (if that
  // is off too, <output>/fftw_wisdom, read on a restart and removed when the run ends).
  std::filesystem::path fft_wisdom;
};

// The folder a scene's run writes into: `output` if given, else $DFSI_RESULTS_DIR/<the last
// part of the scene's folder> when that variable is set, else the scene's folder.
std::filesystem::path output_folder(const Scene& scene, const std::filesystem::path& output = {});

// Composes the solver the scene names and runs it, with the progress line; returns 0.
int run(const Scene& scene, const RunOptions& options = {});

}  // namespace dfsi::scene
