#!/bin/sh
# Thesis 6.5.2 in 2D: two cylinders at Re 20 and 150 with the pseudo pressure (PPCM) and the
# simplified spring (SSCM), then docs/two_cylinders.png. About 6 minutes on two cores.
#   benchmarks/run_two_bodies.sh [build]
set -e
build=${1:-build}
out="$build/results/two_bodies"
for re in 20 150; do
  stiffness=100
  [ "$re" = 150 ] && stiffness=400  # ε_P is case dependent (thesis 6.4): the faster impact needs it stiffer
  "$build/examples/two_bodies" --re $re --law ppcm --stiffness $stiffness | tail -n 1 &
  "$build/examples/two_bodies" --re $re --law sscm | tail -n 1 &
  wait
done
/usr/bin/python3 benchmarks/plot_two_bodies.py docs/two_cylinders.png "$out"/cylinders_ppcm_re20_12cells.csv \
  "$out"/cylinders_sscm_re20_12cells.csv "$out"/cylinders_ppcm_re150_12cells.csv "$out"/cylinders_sscm_re150_12cells.csv
