#!/bin/sh
# Thesis 6.5.1.1-6.5.1.2: the steel sphere bouncing in oil (Gondret et al. 2002, St = 152) with
# the wet simplified spring at collision courses σ = 0.05, 0.1 and 0.3 d, and with the soft
# sphere dry (e = 0.97) with the lubrication film below a cell, by SPM 2P (the case's method);
# then SSCM σ = 0.1 d and the lubricated soft sphere (the film below two cells, where SIM's fit
# gives out: docs/collision.md) by SIM; then docs/bouncing_sphere.png.
# About 10 minutes for SPM and 25 for SIM on two cores at 8 cells per d.
#   benchmarks/run_bouncing_sphere.sh [build] [cells per d]
set -e
build=${1:-build}
cells=${2:-8}
export DFSI_DATA_DIR=${DFSI_DATA_DIR:-$(pwd)/examples}
out="$build/results/bouncing_sphere"
run="$build/examples/bouncing_sphere --cells $cells"
$run --course 0.1 | tail -n 1 &
$run --course 0.05 | tail -n 1 &
wait
$run --course 0.3 | tail -n 1 &
$run --law lubricated-soft-sphere | tail -n 1 &
wait
$run --method sim --course 0.1 | tail -n 1 &
$run --method sim --law lubricated-soft-sphere --film-cells 2 | tail -n 1 &
wait
/usr/bin/python3 benchmarks/plot_bouncing_sphere.py docs/bouncing_sphere.png examples/15-bouncing-sphere/gondret2002_St152_gap_exp.csv \
  "$out/gap_${cells}cells_course0.05_spm-2p-cal.csv" "$out/gap_${cells}cells_course0.1_spm-2p-cal.csv" \
  "$out/gap_${cells}cells_course0.3_spm-2p-cal.csv" "$out/gap_${cells}cells_lubricated1e0.97_spm-2p-cal.csv" \
  "$out/gap_${cells}cells_course0.1_sim.csv" "$out/gap_${cells}cells_lubricated2e0.97_sim.csv"
