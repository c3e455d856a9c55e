#!/bin/sh
# Thesis 6.5.1.5 and 6.5.1.3: the copper block on a wall in a stream, frictionless and with
# friction, by the soft sphere and by SSCM; the ellipse falling on a frictionless wall at Re 20
# and 2000; then docs/body_on_wall.png. About 15 minutes on two cores.
#   benchmarks/run_body_on_wall.sh [build]
set -e
build=${1:-build}
out="$build/results/body_on_wall"
run="$build/examples/body_on_wall"
for law in soft-sphere sscm; do
  $run --law $law | tail -n 1 &
  $run --law $law --friction | tail -n 1 &
  wait
done
$run --case ellipse --re 20 | tail -n 1 &
$run --case ellipse --re 2000 | tail -n 1 &
wait
/usr/bin/python3 benchmarks/plot_body_on_wall.py docs/body_on_wall.png \
  "$out"/block_frictionless_soft-sphere_h0.05.csv "$out"/block_friction_soft-sphere_h0.05.csv \
  "$out"/block_frictionless_sscm_h0.05.csv "$out"/block_friction_sscm_h0.05.csv \
  "$out"/ellipse_re20_soft-sphere_h0.0375.csv "$out"/ellipse_re2000_soft-sphere_h0.0375.csv
