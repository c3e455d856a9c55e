// Cost of the soft-sphere collision law against the number of bodies at a fixed volume
// fraction: the median wall time of one fluid step of its sub-steps (neighbour search, contact
// geometry, forces and the bodies' motion), per body and sub-step. It must stay flat as N grows
// (the cell list: each body meets only its neighbours); an all-pairs search would grow it like N.
//   usage: collision_scaling [largest count = 100000] [csv file]
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "dfsi/collision/soft_sphere.hpp"
#include "dfsi/io/csv.hpp"
#include "dfsi/io/files.hpp"
#include "timing.hpp"

namespace {

using namespace dfsi;

constexpr double volume_fraction = 0.3, diameter = 1, step = 0.01;

struct Timing {
  double seconds = 0;
  long contacts = 0, candidates = 0;
  int substeps = 0;
};

// N disks or spheres of diameter 1 on a jittered lattice in a closed box holding them at the
// volume fraction, moving at random velocities fast enough that many meet within the step.
template <int dim>
Timing measure(int count, int repetitions) {
  const geometry::Shape<dim> ball = geometry::Sphere<dim>{diameter / 2};
  const double side_length = std::pow(count * geometry::volume(ball) / volume_fraction, 1.0 / dim);
  const int side = int(std::ceil(std::pow(double(count), 1.0 / dim)));
  const double spacing = side_length / side;
  std::array<int, dim> cells;
  cells.fill(8);
  const grid::Grid<dim> g(cells, Vec<dim>::Zero(), Vec<dim>::Constant(side_length));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  using Moving = typename collision::SoftSphere<dim>::Moving;
  std::vector<Moving> start(static_cast<std::size_t>(count));
  for (int n = 0; n < count; ++n) {
    Moving& m = start[std::size_t(n)];
    int rest = n;
    for (int d = 0; d < dim; ++d, rest /= side)
      m.position[d] = (rest % side + 0.5) * spacing + 0.5 * (spacing - diameter) * unit(rng);
    for (int d = 0; d < dim; ++d) m.velocity[d] = 50 * unit(rng);  // about half the gap in the step
    m.angular_velocity.setZero();
    m.id = n;
    m.shape = &ball;
    const auto mass = rigid::MassProperties<dim>{geometry::volume(ball), geometry::principal_inertia(ball, 1.0)};
    m.inverse_mass = 1 / mass.mass;
    m.inverse_inertia = geometry::AngularMatrix<dim>::Identity() / mass.inertia[0];
  }
  collision::SoftSphereParameters p;
  p.contact_time = step;  // a contact lasts the step: 40 sub-steps
  p.friction = 0.3;
  collision::SoftSphere<dim> law(p);
  std::vector<double> times;
  Timing t;
  for (int r = 0; r < repetitions; ++r) {
    std::vector<Moving> bodies = start;
    const auto a = bench::Clock::now();
    law.advance(bodies, g, grid::BoundaryConditions<dim>{}, 0, step);
    times.push_back(bench::seconds(a, bench::Clock::now()));
    t.contacts = long(law.contacts());
    t.candidates = long(law.candidates());
  }
  t.seconds = bench::median(times);
  t.substeps = p.substeps;
  return t;
}

template <int dim>
void sweep(int largest, io::CsvWriter& csv) {
  for (int count = 100; count <= largest; count *= 10) {
    const Timing t = measure<dim>(count, 3);
    const double per_body = t.seconds / count / t.substeps;
    fmt::print(stderr,
               "{}D, {:6d} bodies: {:.4f} s a step (median of 3), {:.1f} candidate pairs a body, {} contacts at its end, "
               "{:.3f} µs per body and sub-step\n",
               dim, count, t.seconds, double(t.candidates) / count, t.contacts, 1e6 * per_body);
    csv.row({double(dim), double(count), double(t.candidates), double(t.contacts), t.seconds, 1e6 * per_body});
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int largest = argc > 1 ? std::atoi(argv[1]) : 100000;
  const std::string file = argc > 2 ? argv[2] : (dfsi::io::results_dir() / "collision_scaling.csv").string();
  dfsi::io::CsvWriter csv(file,
                          {"dim", "bodies", "candidate_pairs", "contacts", "seconds_per_step", "microseconds_per_body_substep"});
  sweep<2>(largest, csv);
  sweep<3>(largest, csv);
  fmt::print(stderr, "wrote {}\n", file);
}
