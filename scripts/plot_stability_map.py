#!/usr/bin/python3
"""Draws the stability map of the free disk in a channel (examples/09-disk-in-channel): for each
SPM form and coupling, the bracket [fails, runs] of the critical density ratio found by
bisection, one marker per resolution; the thesis's critical ratios as lines.
usage: plot_stability_map.py <results folder>/disk_in_channel [output.png]"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

folder = Path(sys.argv[1])
out = Path(sys.argv[2]) if len(sys.argv) > 2 else folder / "stability_map.png"
couplings = {0: "explicit", 1: "constant (0.5)", 2: "Aitken", 3: "quasi-Newton"}
fig, ax = plt.subplots(figsize=(8.5, 4.5))
files = sorted(folder.glob("stability_map_*.csv"), key=lambda f: int(f.stem.split("_")[-1]))
for n, f in enumerate(files):
    cells = int(f.stem.split("_")[-1])
    rows = np.atleast_1d(np.genfromtxt(f, delimiter=",", names=True))
    for m, r in enumerate(rows):
        x = 4 * (2 - int(r["form"])) + int(r["coupling"]) + 0.15 * (n - (len(files) - 1) / 2)
        runs, fails = r["lowest_stable_ratio"], r["highest_unstable_ratio"]
        if runs > 0 and fails > 0:
            ax.plot([x, x], [fails, runs], "-", color=f"C{n}", lw=3)
        ax.plot(x, runs, "v", color=f"C{n}", label=f"d/dx = {cells}, runs (bar: down to fails)" if m == 0 else None)
ax.axhline(0.009, color="k", ls="--", lw=1, label="thesis, SPM: 0.009")
ax.axhline(0.025, color="grey", ls=":", lw=1, label="thesis, SIM: 0.025")
ticks = [4 * form + c for form in (0, 1) for c in couplings]
ax.set_xticks(ticks)
ax.set_xticklabels([f"{'2P' if t < 4 else '1P'}\n{couplings[t % 4]}" for t in ticks], fontsize=8)
ax.set(yscale="log", ylabel="critical density ratio rho_s / rho_f (lower is better)",
       title="Free disk in a channel, Re = 400: lowest density ratio that runs")
ax.grid(alpha=0.3, which="both", axis="y")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}")
