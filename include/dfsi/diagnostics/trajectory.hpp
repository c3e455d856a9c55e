#pragma once
// Particle trajectories as a CSV series: one row per particle and output time, with position,
// velocity, orientation (angle in 2D, Euler parameters in 3D) and angular velocity.
#include <string>
#include <vector>

#include "dfsi/io/csv.hpp"
#include "dfsi/particles/particle.hpp"

namespace dfsi::diagnostics {

template <int dim, class Real = double>
class TrajectoryWriter {
 public:
  // Every bit of the state: two runs can be compared to round-off. append: go on with an
  // existing series of the same columns (a restarted run).
  explicit TrajectoryWriter(const std::filesystem::path& path, bool append = false) : csv_(path, columns(), append) {
    csv_.set_digits(17);
  }

  void write(double t, const std::vector<particles::Particle<dim, Real>>& ps) {
    for (const auto& p : ps) {
      const auto& s = p.state();
      std::vector<double> row{t, double(p.id())};
      for (int d = 0; d < dim; ++d) row.push_back(double(s.position[d]));
      for (int d = 0; d < dim; ++d) row.push_back(double(s.velocity[d]));
      const auto q = s.orientation.coefficients();
      for (int i = 0; i < q.size(); ++i) row.push_back(double(q[i]));
      for (int i = 0; i < s.angular_velocity.size(); ++i) row.push_back(double(s.angular_velocity[i]));
      csv_.row(row);
    }
  }

 private:
  static std::vector<std::string> columns() {
    std::vector<std::string> c{"t", "id"};
    const char* axes = "xyz";
    for (int d = 0; d < dim; ++d) c.push_back(std::string(1, axes[d]));
    for (int d = 0; d < dim; ++d) c.push_back(std::string("v") + axes[d]);
    if (dim == 2) {
      c.insert(c.end(), {"angle", "omega_z"});
    } else {
      c.insert(c.end(), {"e1", "e2", "e3", "eta", "omega_body_x", "omega_body_y", "omega_body_z"});
    }
    return c;
  }
  io::CsvWriter csv_;
};

}  // namespace dfsi::diagnostics
