#!/bin/sh
# Thesis 6.5.2: two cylinders (2D) or two spheres (3D) at Re 20 and 150 with the pseudo pressure
# (PPCM) and the simplified spring (SSCM), then docs/two_cylinders.png or docs/two_spheres.png;
# in 2D also the repulsion (6-2) the thesis's SIM runs use, by SPM and by SIM, and SSCM under
# SIM at Re 20 and 150 on 12 and 24 cells per d, docs/two_cylinders_sim.png. 2D: 12 cells per
# d, about 5 minutes on two cores, and the SIM runs about 20 more (from the single runs' times
# in docs/collision.md); 3D: 6 cells per d in a 6 × 6 cross-section, about 35 minutes on two
# cores.
#   benchmarks/run_two_bodies.sh [build] [2|3]
set -e
build=${1:-build}
dim=${2:-2}
out="$build/results/two_bodies"
method=spm-2p-cal  # the case's (cases/two_bodies.hpp)
if [ "$dim" = 3 ]; then
  shape=spheres cells=6 size="--dim 3 --cells 6 --width 6" png=docs/two_spheres.png
else
  shape=cylinders cells=12 size="" png=docs/two_cylinders.png
fi
for re in 20 150; do
  stiffness=100
  [ "$re" = 150 ] && stiffness=400  # ε_P is case dependent (thesis 6.4): the faster impact needs it stiffer
  "$build/examples/two_bodies" $size --re $re --law ppcm --stiffness $stiffness | tail -n 1 &
  "$build/examples/two_bodies" $size --re $re --law sscm | tail -n 1 &
  wait
done
if [ "$dim" = 3 ]; then
  /usr/bin/python3 benchmarks/plot_two_bodies.py $png "$out"/${shape}_ppcm_re20_${cells}cells_$method.csv \
    "$out"/${shape}_sscm_re20_${cells}cells_$method.csv "$out"/${shape}_ppcm_re150_${cells}cells_$method.csv \
    "$out"/${shape}_sscm_re150_${cells}cells_$method.csv
  exit 0
fi
for re in 20 150; do
  "$build/examples/two_bodies" --re $re --law repulsion | tail -n 1 &
  "$build/examples/two_bodies" --re $re --law repulsion --method sim | tail -n 1 &
  wait
done
"$build/examples/two_bodies" --re 20 --law repulsion --method sim --cells 24 | tail -n 1 &  # beside the SIM runs below
/usr/bin/python3 benchmarks/plot_two_bodies.py $png "$out"/cylinders_ppcm_re20_12cells_$method.csv \
  "$out"/cylinders_sscm_re20_12cells_$method.csv "$out"/cylinders_repulsion_re20_12cells_$method.csv \
  "$out"/cylinders_ppcm_re150_12cells_$method.csv "$out"/cylinders_sscm_re150_12cells_$method.csv \
  "$out"/cylinders_repulsion_re150_12cells_$method.csv
for cells in 24 12; do
  for re in 20 150; do
    "$build/examples/two_bodies" --re $re --law sscm --method sim --cells $cells | tail -n 1 &
  done
  wait  # the 24-cell repulsion run too
done
/usr/bin/python3 benchmarks/plot_two_bodies.py docs/two_cylinders_sim.png "$out"/cylinders_sscm_re20_12cells_sim.csv \
  "$out"/cylinders_sscm_re20_24cells_sim.csv "$out"/cylinders_repulsion_re20_12cells_sim.csv \
  "$out"/cylinders_repulsion_re20_24cells_sim.csv \
  "$out"/cylinders_sscm_re150_12cells_sim.csv "$out"/cylinders_sscm_re150_24cells_sim.csv \
  "$out"/cylinders_repulsion_re150_12cells_sim.csv
