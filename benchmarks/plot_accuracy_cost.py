#!/usr/bin/python3
"""Error against wall time from accuracy_cost CSVs (medians over repetitions), one line per
SPM form, each point labelled with its cells per diameter; for the couplings study, a table.
usage: plot_accuracy_cost.py <accuracy_cost_disk.csv | accuracy_cost_sphere.csv | accuracy_cost_couplings.csv> [out.png]"""
import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

path = Path(sys.argv[1])
rows = list(csv.DictReader(open(path)))
groups = defaultdict(list)
for r in rows:
    groups[(r["study"], r["form"], r["coupling"], int(r["cells_per_diameter"]), r["status"])].append(r)


def median(rs, key):
    return statistics.median(float(r[key]) for r in rs)


print("| study | form | coupling | d/dx | runs | error (median) | wall s (median) | sub-iterations |")
print("|---|---|---|---|---|---|---|---|")
for (study, form, coupling, cells, status), rs in sorted(groups.items()):
    error = f"{median(rs, 'error'):.4g}" if status == "ok" else status
    print(f"| {study} | {form} | {coupling} | {cells} | {len(rs)} | {error} | {median(rs, 'wall_seconds'):.1f} | "
          f"{median(rs, 'mean_subiterations'):.1f} |")

study = rows[0]["study"]
if study == "couplings":
    sys.exit(0)
labels = {"disk": ("largest |y - y_Bergmann| [cm]", "Settling disk (Aitken): error against cost"),
          "sphere": ("|C_D / C_D(Johnson & Patel) - 1|", "Fixed sphere, Re 50: error against cost")}
fig, ax = plt.subplots(figsize=(6, 4.5))
for n, form in enumerate(sorted({k[1] for k in groups})):
    points = sorted((k[3], median(rs, "wall_seconds"), median(rs, "error"))
                    for k, rs in groups.items() if k[1] == form and k[4] == "ok")
    ax.plot([p[1] for p in points], [p[2] for p in points], "o-", color=f"C{n}", label=f"SPM {form}")
    for cells, t, e in points:
        ax.annotate(f"{cells}", (t, e), textcoords="offset points", xytext=(4, 4), fontsize=8, color=f"C{n}")
ax.set(xscale="log", yscale="log", xlabel="wall time [s] (one core, median)", ylabel=labels[study][0], title=labels[study][1])
ax.grid(alpha=0.3, which="both")
ax.legend(title="labels: cells per diameter", fontsize=8)
fig.tight_layout()
out = Path(sys.argv[2]) if len(sys.argv) > 2 else path.with_suffix(".png")
fig.savefig(out, dpi=120)
print(f"wrote {out}")
