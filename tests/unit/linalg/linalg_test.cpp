#include "dfsi/linalg/eigen_iterative.hpp"
#include "dfsi/linalg/fft.hpp"
#include "unit/linalg/backend_suite.hpp"

TEST_CASE("FFT backend passes the backend suite", "[linalg][fft]") {
  dfsi::test::run_backend_suite<dfsi::linalg::Fft>(1e-11);
}
TEST_CASE("Eigen conjugate-gradient backend passes the backend suite", "[linalg][eigen]") {
  dfsi::test::run_backend_suite<dfsi::linalg::EigenIterative>(1e-7);
}
TEST_CASE("Eigen BiCGSTAB backend passes the backend suite", "[linalg][eigen]") {
  dfsi::test::run_backend_suite<dfsi::linalg::EigenBicgstab>(1e-7);
}
