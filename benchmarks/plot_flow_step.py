#!/usr/bin/python3
"""Chart and Markdown table of flow_step.csv: ns per cell against cells, one line per backend
and dimension (median over the repetitions in the file).  usage: plot_flow_step.py <csv>"""
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

path = Path(sys.argv[1])
rows = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
groups = defaultdict(list)
for r in rows:
    groups[(int(r["dim"]), int(r["n"]), str(r["backend"]))].append(r)

def med(rs, key):
    return float(np.median([float(r[key]) for r in rs]))

fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
for i, dim in enumerate((2, 3)):
    for backend in sorted({k[2] for k in groups}):
        keys = sorted(k for k in groups if k[0] == dim and k[2] == backend)
        if not keys:
            continue
        cells = [med(groups[k], "cells") for k in keys]
        ns = [med(groups[k], "ns_per_cell") for k in keys]
        ax[i].loglog(cells, ns, "o-", label=backend)
    target = 100 if dim == 2 else 200
    ax[i].axhline(target, color="grey", ls="--", lw=1, label=f"target {target} ns/cell")
    ax[i].set(xlabel="cells", ylabel="wall time per step and cell [ns]", title=f"{dim}D lid-driven cavity, one core")
    ax[i].grid(alpha=0.3, which="both")
    ax[i].legend()
fig.tight_layout()
png = path.with_suffix(".png")
fig.savefig(png, dpi=120)

print("| dim | cells | backend | reps | step [ms] | ns/cell | pressure share | pressure / FFTW pair | Helmholtz share | setup [s] | peak RSS [MB] |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for k in sorted(groups, key=lambda k: (k[0], k[2], k[1])):
    g = groups[k]
    print(f"| {k[0]}D | {k[1]}^{k[0]} | {k[2]} | {len(g)} | {1e3 * med(g, 'median_step_s'):.2f} | {med(g, 'ns_per_cell'):.1f} | "
          f"{100 * med(g, 'pressure_share'):.0f}% | {med(g, 'pressure_over_fftw_pair'):.2f} | {100 * med(g, 'helmholtz_share'):.0f}% | "
          f"{med(g, 'setup_s'):.2f} | {med(g, 'peak_rss_mb'):.0f} |")
print(f"\nchart: {png}")
