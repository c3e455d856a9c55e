#!/usr/bin/env python3
"""The oscillating cylinder's drag over the last cycle against Dütsch et al. (1998), one panel a
run, laid out as thesis Figures 3-18 (grids down, one CFL number) and 3-19 (CFL numbers down, one
grid), with a column for each method: SPM 2P, SIM with fresh nodes only, hybridised SIM.
It reads the histories `build/benchmarks/oscillating_study` writes (oscillating_cylinder_<method>
_dx<D/dx>_cfl<CFL>.csv) and, from its oscillating_study.csv, each run's largest deviation / spurious RMS
for the panel's title; a run that blew up writes no history, and its panel says so.
usage: plot_histories.py <results folder> grids <CFL> [-o out.png]     (Figure 3-18)
       plot_histories.py <results folder> cfls <D/dx> [-o out.png]     (Figure 3-19)"""
import argparse
import csv
import glob
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

parser = argparse.ArgumentParser()
parser.add_argument("folder")
parser.add_argument("layout", choices=["grids", "cfls"])
parser.add_argument("fixed", type=float, help="the CFL number (grids) or D/dx (cfls) all panels share")
parser.add_argument("-o", "--output")
args = parser.parse_args()

methods = [("spm-2p", "SPM 2P"), ("sim-fresh", "SIM, fresh nodes only"), ("sim", "SIM, hybridised")]
runs = {}  # (method, D/dx, CFL) -> (phase, C_D) of the last cycle
pattern = re.compile(r"oscillating_cylinder_(.+)_dx(\d+)_cfl([\d.]+)\.csv")
for path in glob.glob(os.path.join(args.folder, "oscillating_cylinder_*.csv")):
    match = pattern.fullmatch(os.path.basename(path))
    if not match:
        continue
    samples = [(float(r["phase"]), float(r["cd"])) for r in csv.DictReader(open(path))]
    last = [(p, c) for p, c in samples if 0 <= p < 1]
    runs[(match[1], int(match[2]), float(match[3]))] = ([p for p, _ in last], [c for _, c in last])
# The study's own numbers (its latest row for each run), so that they are not computed a second way
# here; a run that blew up has a row but no history, and still gets its panel.
numbers = {}  # (method, D/dx, CFL) -> "max deviation / RMS", or "blew up"
study = os.path.join(args.folder, "oscillating_study.csv")
for r in csv.DictReader(open(study)) if os.path.exists(study) else []:
    run = (r["method"], int(float(r["cells_per_diameter"])), float(r["cfl"]))
    deviation, rms = float(r["max_deviation"]), float(r["spurious_rms"])
    numbers[run] = "blew up" if deviation != deviation else f"{deviation:.3f} / {rms:.3f}"
if not runs:
    raise SystemExit(f"no oscillating_cylinder_*.csv in {args.folder}")

here = os.path.dirname(os.path.abspath(__file__))
reference = [line.split() for line in open(os.path.join(here, "dutsch1998_fig10_Re100_KC5_inline_force.csv"))
             if line.strip() and not line.startswith("#")]
reference_phase = [float(p) for p, _ in reference]
reference_cd = [2 * float(f) for _, f in reference]  # their column is F / (rho U^2 D)

if args.layout == "grids":
    rows = sorted({g for (_, g, c) in list(runs) + list(numbers) if c == args.fixed})
    key = lambda method, g: (method, g, args.fixed)
    label = lambda g: f"D/dx {g}, CFL {args.fixed:g}"
else:
    rows = sorted({c for (_, g, c) in list(runs) + list(numbers) if g == int(args.fixed)})
    key = lambda method, c: (method, int(args.fixed), c)
    label = lambda c: f"D/dx {int(args.fixed)}, CFL {c:g}"
if not rows:
    raise SystemExit(f"no run at {'CFL' if args.layout == 'grids' else 'D/dx'} {args.fixed:g} in {args.folder}")

fig, axes = plt.subplots(len(rows), len(methods), figsize=(13, 2.6 * len(rows)), sharex=True, sharey=True, squeeze=False)
for i, row in enumerate(rows):
    for j, (method, name) in enumerate(methods):
        ax = axes[i][j]
        ax.plot(reference_phase, reference_cd, "k-", lw=2, label="Dütsch et al. (1998)")
        run = key(method, row)
        if run in runs:
            phase, cd = runs[run]
            ax.plot(phase, cd, "-", color="C%d" % j, lw=1, label=name)
        else:
            said = numbers.get(run, "not run")
            said = said if said in ("blew up", "not run") else f"no history here (the study's row: {said})"
            ax.text(0.5, 0.85, said, transform=ax.transAxes, ha="center", color="C3",
                    bbox=dict(facecolor="white", edgecolor="none"))
        shown = f": {numbers[run]}" if run in runs and run in numbers else ""
        ax.set_title(f"{name}, {label(row)}{shown}", fontsize=9)
        ax.set_ylim(-5, 5)
        ax.grid(alpha=0.3)
        if i == len(rows) - 1:
            ax.set_xlabel("t / T (last cycle)")
        if j == 0:
            ax.set_ylabel("C_D")
axes[0][0].legend(fontsize=7, loc="lower left")
fig.suptitle("In-line oscillating cylinder, Re 100, KC 5 (titles: largest deviation from Dütsch / spurious RMS)", fontsize=11)
fig.tight_layout()
output = args.output or (f"oscillating_grids_cfl{args.fixed:g}.png" if args.layout == "grids"
                         else f"oscillating_cfls_dx{int(args.fixed)}.png")
fig.savefig(output, dpi=100)
print(f"wrote {output}")
