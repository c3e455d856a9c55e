#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "dfsi/io/csv.hpp"
#include "dfsi/io/vti.hpp"
#include "support/scratch.hpp"

using namespace dfsi;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) { return test_support::scratch("dfsi_io_test", name); }
}  // namespace

TEMPLATE_TEST_CASE_SIG("VTI writer: a written file reads back with its values", "[io][vti]", ((int D), D), 2, 3) {
  std::array<int, D> cells;
  for (int d = 0; d < D; ++d) cells[d] = 3 + d;
  grid::Grid<D> g(cells, Vec<D>::Zero(), Vec<D>::Ones());
  grid::Field<D> p(g.box(), 2);
  grid::VectorField<D> u;
  for (int c = 0; c < D; ++c) u[c] = grid::Field<D>(g.box(), 2);
  int m = 0;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    p(i, j, k) = 0.5 * m++;
    for (int c = 0; c < D; ++c) u[c](i, j, k) = i + 10 * j + 100 * k + 1000 * c;
  });
  const fs::path path = scratch(fmt::format("field{}d.vti", D));
  io::VtiWriter<D>(g).add("pressure", p).add("velocity", u).write(path, 1.25);
  REQUIRE_FALSE(fs::exists(path.string() + ".tmp"));

  const io::VtiData data = io::read_vti(path);
  CHECK(data.time == 1.25);
  for (int d = 0; d < D; ++d) CHECK(data.cells[d] == cells[d]);
  REQUIRE(data.components.at("velocity") == 3);
  const auto& pr = data.arrays.at("pressure");
  const auto& ve = data.arrays.at("velocity");
  m = 0;
  for_each_cell(g.box(), [&](int i, int j, int k) {
    CHECK(pr[m] == p(i, j, k));
    for (int c = 0; c < 3; ++c) CHECK(ve[3 * m + c] == (c < D ? u[c](i, j, k) : 0.0));
    ++m;
  });
}

TEST_CASE("VTI reader refuses a truncated file", "[io][vti]") {
  grid::Grid<2> g({4, 4}, Vec<2>(0, 0), Vec<2>(1, 1));
  grid::Field<2> p(g.box(), 1);
  const fs::path path = scratch("truncated.vti");
  io::VtiWriter<2>(g).add("p", p).write(path);
  fs::resize_file(path, fs::file_size(path) - 100);
  CHECK_THROWS_AS(io::read_vti(path), dfsi::Error);
}

TEST_CASE("CSV writer writes a header and one row per call, and appends to its own header", "[io][csv]") {
  const fs::path path = scratch("table.csv");
  fs::remove(path);
  {
    io::CsvWriter csv(path, {"h", "error"});
    csv.row({0.5, 1e-3});
    CHECK_THROWS_WITH(csv.row({1.0}), Catch::Contains("expects 2 columns"));
    CHECK_THROWS_WITH(csv.row(std::vector<std::string>{"SIM, solved", "1"}), Catch::Contains("holds a comma"));
  }
  { io::CsvWriter(path, {"h", "error"}, true).row({0.25, 2.5e-4}); }
  std::ifstream in(path);
  std::string a, b, c;
  std::getline(in, a);
  std::getline(in, b);
  std::getline(in, c);
  CHECK(a == "h,error");
  CHECK(b == "0.5,0.001");
  CHECK(c == "0.25,0.00025");
  CHECK_THROWS_WITH(io::CsvWriter(path, {"x"}, true), Catch::Contains("has the header"));
}
