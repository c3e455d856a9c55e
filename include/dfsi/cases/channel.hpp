#pragma once
// Plane channel [0, L] × [0, 1] with no-slip walls, a Dirichlet inflow at x = 0 and the
// convective outflow (3-4) with its mass correction at x = L.
#include <vector>

#include "dfsi/dfsi.hpp"

namespace dfsi::cases::channel {

using namespace dfsi;
using Solver = flow::FractionalStep<2>;

// The steady fully developed profile of the discrete equations (mean velocity 1): the
// solution of ν D²u = dp/dx across the channel with the solver's wall ghosts (u_ghost = −u0).
// It differs from the parabola 6y(1 − y) by O(h²) (printed by the example).
inline std::vector<double> discrete_poiseuille(int ny) {
  const double h = 1.0 / ny;
  // tridiagonal: (u_{j−1} − 2u_j + u_{j+1})/h² = −1, with u_{−1} = −u_0, u_{ny} = −u_{ny−1}
  std::vector<double> a(ny, 1.0), b(ny, -2.0), c(ny, 1.0), r(ny, -h * h), u(ny);
  b[0] = b[ny - 1] = -3.0;
  for (int j = 1; j < ny; ++j) {  // Thomas algorithm
    const double m = a[j] / b[j - 1];
    b[j] -= m * c[j - 1];
    r[j] -= m * r[j - 1];
  }
  u[ny - 1] = r[ny - 1] / b[ny - 1];
  for (int j = ny - 2; j >= 0; --j) u[j] = (r[j] - c[j] * u[j + 1]) / b[j];
  double mean = 0;
  for (double v : u) mean += v / ny;
  for (double& v : u) v /= mean;
  return u;
}

// Channel of length `length` with `ny` cells across; inflow profile u_in(y) at x = 0.
inline Solver make_solver(double length, int ny, double nu, std::function<double(double)> inflow) {
  const int nx = int(length * ny + 0.5);
  grid::Grid<2> g({nx, ny}, Vec<2>(0, 0), Vec<2>(length, 1));
  grid::BoundaryConditions<2> bc;  // no-slip walls at y = 0 and y = 1
  bc.set(0, 0, grid::BoundaryCondition<2>::dirichlet([inflow](const Vec<2>& x, double) { return Vec<2>(inflow(x[1]), 0); }));
  bc.set(0, 1, grid::BoundaryCondition<2>::convective_outflow());
  return Solver(g, bc, nu);
}

// Inflow from a profile sampled at the cell centres across the channel.
inline std::function<double(double)> profile_function(const std::vector<double>& profile) {
  return [profile](double y) {
    const int j = std::min(int(profile.size()) - 1, std::max(0, int(y * profile.size())));
    return profile[j];
  };
}

}  // namespace dfsi::cases::channel
