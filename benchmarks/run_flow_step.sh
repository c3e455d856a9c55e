#!/usr/bin/env bash
# Runs the flow_step benchmark over 2D 256², 512², 1024² and 3D 32³, 64³, 96³ for each backend
# that fits in memory (CHOLMOD's 3D factors: 1.4 GB each at 64³, 7.6 GB at 96³, and the solver
# holds four), on one core, `reps` times each; then draws the chart and the table.
#   usage: benchmarks/run_flow_step.sh [build dir] [reps]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"} reps=${2:-3}
out=${DFSI_RESULTS_DIR:-"$build/results"}
mkdir -p "$out"
csv="$out/flow_step.csv"
rm -f "$csv"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
# Eigen's CG with incomplete Cholesky needs O(n) iterations (about 750 at 256², 16 s a step at
# 512²): it is measured on the small grids only.
configs=("2 256 fft" "2 512 fft" "2 1024 fft" "3 32 fft" "3 64 fft" "3 96 fft"
         "2 256 cholmod" "2 512 cholmod" "2 1024 cholmod" "3 32 cholmod" "3 64 cholmod"
         "2 256 eigen-cg" "3 32 eigen-cg")
if grep -q "DFSI_WITH_PETSC:BOOL=ON" "$build/CMakeCache.txt"; then
  configs+=("2 256 petsc" "2 512 petsc" "2 1024 petsc" "3 32 petsc" "3 64 petsc" "3 96 petsc")
fi
for ((r = 1; r <= reps; ++r)); do
  for c in "${configs[@]}"; do
    # shellcheck disable=SC2086
    taskset -c 0 "$build/benchmarks/flow_step" $c "$csv"
  done
done
/usr/bin/python3 "$here/benchmarks/plot_flow_step.py" "$csv"
