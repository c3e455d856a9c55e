// Lid-driven cavity on 128²: centreline velocities within 2 % of the lid velocity of Ghia,
// Ghia & Shin (1982) at Re = 100 and Re = 1000.
#include <catch2/catch.hpp>

#include "dfsi/cases/cavity.hpp"

using namespace dfsi::cases;  // the case definitions (include/dfsi/cases)

TEST_CASE("Lid-driven cavity matches Ghia et al. (1982) within 2 percent", "[validation][cavity]") {
  dfsi::io::CsvWriter csv(dfsi::io::results_dir() / "cavity_ghia.csv",
                          {"reynolds", "n", "t", "max_u_deviation", "max_v_deviation"});
  for (double reynolds : {100.0, 1000.0}) {
    auto s = cavity::make_solver(128, reynolds);
    cavity::run_to_steady(s, 0.5, 150, 1e-5);
    const auto c = cavity::compare(s, reynolds);
    csv.row({reynolds, 128, s.time(), c.max_u_deviation, c.max_v_deviation});
    fmt::print("cavity Re {:g}: largest deviation from Ghia u {:.4f}, v {:.4f}\n", reynolds, c.max_u_deviation,
               c.max_v_deviation);
    CHECK(c.max_u_deviation < 0.02);
    CHECK(c.max_v_deviation < 0.02);
  }
}
