#!/usr/bin/env bash
# Sets up (Debian packages, the build of the test executables: target dfsi_tests) and runs the
# test suite, two tests at a time: unit tests, convergence studies, validation cases and the
# packaging test. Studies write CSV under build/results
# (or $DFSI_RESULTS_DIR). The PETSc backend is built and tested too (DFSI_WITH_PETSC=OFF
# leaves it out). Extra arguments go to ctest, e.g. scripts/test.sh -L unit
# DFSI_SANITIZE=ON (CI sets it) then runs scripts/sanitize.sh: the unit suite under
# AddressSanitizer and UndefinedBehaviorSanitizer, in a build of its own; DFSI_SANITIZE=all the
# scene tests and a short scene too.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
DFSI_WITH_PETSC=${DFSI_WITH_PETSC:-ON} "$here/scripts/setup.sh" "$here/build" dfsi_tests
cd "$here/build"
if (($#)); then
  ctest --output-on-failure -j "$(nproc)" "$@"
else
  ctest --output-on-failure -j "$(nproc)" -L 'unit|convergence|validation|packaging'
fi
case ${DFSI_SANITIZE:-OFF} in
  ON) "$here/scripts/sanitize.sh" ;;
  all) "$here/scripts/sanitize.sh" scenes ;;
esac
