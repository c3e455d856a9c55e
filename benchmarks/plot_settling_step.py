#!/usr/bin/python3
"""Error against wall time from benchmarks/settling_step.py CSVs: one panel per CSV header (a
Reynolds number), one marker per interface method, one colour per grid, the three steps of a
grid joined; |fall speed - 1| on a log scale against the median wall seconds.
usage: plot_settling_step.py <csv> [more CSVs ...] -o out.png"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

args = sys.argv[1:]
if "-o" not in args:
    sys.exit(__doc__)
i = args.index("-o")
out = Path(args[i + 1])
del args[i:i + 2]

panels = defaultdict(lambda: defaultdict(list))  # title -> (method, cells) -> [(cfl, speed, seconds)]
for path in args:
    with open(path) as f:
        header = f.readline().lstrip("# ").strip()
        title = header.split(": ", 1)[1].split(", box")[0] if ": " in header else Path(path).stem
        for r in csv.DictReader(f):
            panels[title][(r["method"], int(r["cells"]))].append(
                (float(r["cfl"]), float(r["fall_speed"]), float(r["wall_seconds"])))

markers = {"sim": "o", "spm-1p-cal": "s", "spm-2p-cal": "^"}
colours = {8: "tab:blue", 16: "tab:orange", 6: "tab:green", 12: "tab:red"}
fig, axes = plt.subplots(1, len(panels), figsize=(5 * len(panels), 4.2), squeeze=False)
for ax, (title, groups) in zip(axes[0], sorted(panels.items())):
    for (method, cells), points in sorted(groups.items()):
        points.sort()
        ax.plot([p[2] for p in points], [max(abs(p[1] - 1), 1e-4) for p in points], marker=markers.get(method, "x"),
                color=colours.get(cells, "k"), label=f"{method}, d/dx {cells}")
    ax.axhline(0.03, color="grey", lw=0.8, ls="--", label="3%")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall seconds (one core)")
    ax.set_ylabel("|fall speed - 1|")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
fig.suptitle("Settling disk: error against cost, a line a grid (its three steps)", fontsize=10)
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}")
