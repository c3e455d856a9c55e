#!/usr/bin/env bash
# Installs the configured dfsi build into a scratch prefix, then builds and runs the consumer
# project and an example against it; and checks that asking for a component that was not built fails with
# the option that would build it.  usage: check_consumer.sh <dfsi build dir> <scratch dir>
set -euo pipefail
build=$1 scratch=$2 here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
components="cholmod"
grep -q "DFSI_WITH_PETSC:BOOL=ON" "$build/CMakeCache.txt" && components="$components;petsc"
grep -q "DFSI_WITH_SCENE:INTERNAL=ON" "$build/CMakeCache.txt" && components="$components;scene"
cmake -S "$here/consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DDFSI_COMPONENTS="$components" > "$scratch/configure.log"
cmake --build "$scratch/consumer" > "$scratch/build.log"
"$scratch/consumer/consumer"
# An example built against the install reads the reference data installed beside the cases.
cmake -S "$here/../../examples" -B "$scratch/examples" -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/examples.log"
cmake --build "$scratch/examples" --target lid_driven_cavity >> "$scratch/examples.log"
"$scratch/examples/lid_driven_cavity" --reynolds 100 --cells 32 --output "$scratch/cavity" | tee "$scratch/cavity.log"
grep -q "largest deviation from Ghia" "$scratch/cavity.log"
if grep -q "DFSI_WITH_PETSC:BOOL=OFF" "$build/CMakeCache.txt"; then
  if cmake -S "$here/consumer" -B "$scratch/missing" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
       -DDFSI_COMPONENTS="cholmod;petsc" > "$scratch/missing.log" 2>&1; then
    echo "asking for the petsc component that was not built should fail"; exit 1
  fi
  grep -q "DFSI_WITH_PETSC=ON" "$scratch/missing.log" || { cat "$scratch/missing.log"; exit 1; }
  echo "consumer: a missing component names -DDFSI_WITH_PETSC=ON"
fi
