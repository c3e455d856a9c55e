#!/usr/bin/python3
"""Draws the stability map of the free disk in a channel (examples/09-disk-in-channel): for each
SPM form and coupling, the bracket [fails, runs] of the critical density ratio found by
bisection, one marker per resolution; the thesis's critical ratios as lines. A form that runs
the lightest ratio tried (1e-6) has no bracket: its marker sits at 1e-6; one that fails even at
the heaviest (10) is a cross at 10.
usage: plot_stability_map.py <results folder>/disk_in_channel [output.png]"""
import csv
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

folder = Path(sys.argv[1])
out = Path(sys.argv[2]) if len(sys.argv) > 2 else folder / "stability_map.png"
couplings = ["explicit", "constant", "aitken", "quasi-newton"]
forms = ["2P", "1P lagged", "1P", "SIM"]
fig, ax = plt.subplots(figsize=(12, 4.8))
def cells_of(f):  # stability_map_<cells>.csv, or stability_map_<cells>_sim.csv for SIM's map
    return int(f.stem.split("_")[2])


files = sorted(folder.glob("stability_map_*.csv"), key=cells_of)
resolutions = sorted({cells_of(f) for f in files})
labelled = set()
for f in files:
    cells = cells_of(f)
    n = resolutions.index(cells)
    with open(f) as table:
        rows = list(csv.DictReader(table))
    for m, r in enumerate(rows):
        x = 4 * forms.index(r["form"]) + couplings.index(r["coupling"]) + 0.15 * (n - (len(resolutions) - 1) / 2)
        runs, fails = float(r["lowest_stable_ratio"]), float(r["highest_unstable_ratio"])
        if runs > 0 and fails > 0:
            ax.plot([x, x], [fails, runs], "-", color=f"C{n}", lw=3)
        if runs == 0:  # fails even at the heaviest ratio tried
            ax.plot(x, 10, "x", color=f"C{n}")
            continue
        ax.plot(x, runs, "v", color=f"C{n}", label=None if cells in labelled else f"d/dx = {cells}, runs (bar: down to fails)")
        labelled.add(cells)
ax.axhline(0.009, color="k", ls="--", lw=1, label="thesis, SPM: 0.009")
ax.axhline(0.025, color="grey", ls=":", lw=1, label="thesis, SIM: 0.025")
ax.axhline(1e-6, color="C2", ls="-", lw=0.8, label="lightest ratio tried")
ticks = range(4 * len(forms))
ax.set_xticks(list(ticks))
ax.set_xticklabels([f"{forms[t // 4]}\n{couplings[t % 4]}" for t in ticks], fontsize=7)
ax.set(yscale="log", ylabel="critical density ratio rho_s / rho_f (lower is better)",
       title="Free disk in a channel, Re = 400: lowest density ratio above which every run runs")
ax.grid(alpha=0.3, which="both", axis="y")
ax.legend(fontsize=7, loc="lower left")
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}")
