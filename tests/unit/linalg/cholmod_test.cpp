#include "dfsi/linalg/cholmod/cholmod.hpp"
#include "unit/linalg/backend_suite.hpp"

TEST_CASE("CHOLMOD backend passes the backend suite", "[linalg][cholmod]") {
  dfsi::test::run_backend_suite<dfsi::linalg::Cholmod>(1e-11);
}

TEST_CASE("CHOLMOD reports a matrix that is not positive definite", "[linalg][cholmod]") {
  dfsi::linalg::SparseMatrix<double> a(2, 2);
  a.insert(0, 0) = 1;
  a.insert(1, 1) = -1;
  dfsi::linalg::CholmodFactor<double> f;
  f.analyze(a);
  REQUIRE_THROWS_WITH(f.factorize(a), Catch::Contains("not positive definite"));
}
