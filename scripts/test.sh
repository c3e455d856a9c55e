#!/usr/bin/env bash
# Sets up (Debian packages, build) and runs the test suite: unit tests, convergence studies,
# validation cases and the packaging test. Studies write CSV under build/results
# (or $DFSI_RESULTS_DIR). The PETSc backend is built and tested too (DFSI_WITH_PETSC=OFF
# leaves it out). Extra arguments go to ctest, e.g. scripts/test.sh -L unit
# DFSI_SANITIZE=ON (CI sets it) then runs scripts/sanitize.sh: the unit suite and a short scene
# under AddressSanitizer and UndefinedBehaviorSanitizer, in a build of their own.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
DFSI_WITH_PETSC=${DFSI_WITH_PETSC:-ON} "$here/scripts/setup.sh" "$here/build"
cd "$here/build"
if (($#)); then
  ctest --output-on-failure "$@"
else
  ctest --output-on-failure -L 'unit|convergence|validation|packaging'
fi
if [[ ${DFSI_SANITIZE:-OFF} == ON ]]; then "$here/scripts/sanitize.sh"; fi
