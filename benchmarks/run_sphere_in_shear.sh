#!/bin/sh
# Thesis 6.5.1.4: the sphere on the floor of a Couette flow at Re_w 10 and 50, by SSCM (μ_s 0.8,
# μ_k 0.15) and by the soft sphere (μ 0.15), at 8 and 12 cells per diameter; then
# docs/sphere_in_shear.png from the 12-cell runs. About 10 minutes on two cores.
#   benchmarks/run_sphere_in_shear.sh [build]
set -e
build=${1:-build}
out="$build/results/sphere_in_shear"
run="$build/examples/sphere_in_shear"
for cells in 8 12; do
  for re in 10 50; do
    $run --re $re --cells $cells | tail -n 1 &
    $run --re $re --cells $cells --law soft-sphere | tail -n 1 &
    wait
  done
done
/usr/bin/python3 benchmarks/plot_sphere_in_shear.py docs/sphere_in_shear.png \
  "$out"/re10_sscm_d12.csv "$out"/re10_soft-sphere_d12.csv "$out"/re50_sscm_d12.csv "$out"/re50_soft-sphere_d12.csv
