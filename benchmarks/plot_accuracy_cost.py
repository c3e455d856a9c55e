#!/usr/bin/python3
"""Error against wall time from accuracy_cost CSVs (medians over repetitions): one panel per
study, one line per interface method, each point labelled with its cells per diameter; a
markdown table of every CSV. CSVs of one case are merged into its panel (the efficiency
study's sphere with the sphere study's); the couplings study is a table only.
usage: plot_accuracy_cost.py <accuracy_cost_<study>.csv> [more CSVs ...] [-o out.png]"""
import csv
import statistics
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

args = sys.argv[1:]
out = None
if "-o" in args:
    i = args.index("-o")
    out = Path(args[i + 1])
    del args[i:i + 2]
labels = {"disk": ("largest |y - y_Bergmann| [cm]", "Settling disk (Aitken, CFL 0.5)"),
          "sphere": ("|C_D / C_D(Johnson & Patel) - 1|", "Fixed sphere, Re 50"),
          "heavy disk": ("|V - V(SPM 2P, d/dx 32)| at T = 3", "Heavy disk, rho_s/rho_f = 20 (Aitken)"),
          "oscillating": ("largest |C_D - C_D(Dütsch)|, last cycle", "Oscillating cylinder, CFL 0.2")}
# The efficiency study's fixed sphere is the sphere study's case; its settling disk is drawn only by
# the disk study, whose CSV is rerun whenever the disk's method changes (the two would not agree).
same_case = {"fixed sphere": "sphere"}
methods = ["SPM 2P", "SPM 1P", "SIM", "SIM fresh only", "SIM thesis's blend",  # the last: C_H = 0, before 2026-12-15
           "SPM 2P calibrated", "SPM 1P calibrated"]


def median(rs, key):
    return statistics.median(float(r[key]) for r in rs)


panels = defaultdict(lambda: defaultdict(list))  # study -> groups, merged over the CSVs
for path in map(Path, args):
    rows = list(csv.DictReader(open(path)))
    groups = defaultdict(list)
    for r in rows:
        if r["form"] in ("1P", "2P"):  # CSVs from before SIM joined
            r["form"] = "SPM " + r["form"]
        groups[(r["study"], r["form"], r["coupling"], int(r["cells_per_diameter"]), r["status"])].append(r)
    print(f"\n{path.name}\n")
    print("| study | method | coupling | d/dx | runs | error (median) | wall s (median, range) | sub-iterations |")
    print("|---|---|---|---|---|---|---|---|")
    for (study, form, coupling, cells, status), rs in sorted(groups.items()):
        error = f"{median(rs, 'error'):.4g}" if status == "ok" else status
        times = [float(r["wall_seconds"]) for r in rs]
        print(f"| {study} | {form} | {coupling} | {cells} | {len(rs)} | {error} | {statistics.median(times):.1f} "
              f"({min(times):.1f}–{max(times):.1f}) | {median(rs, 'mean_subiterations'):.1f} |")
        case = same_case.get(study, study)
        if case in labels:
            panels[case][(case, form, "", cells, status)] += rs  # one point a grid, whatever the coupling is called

if panels:
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4.5), squeeze=False)
    for ax, (study, groups) in zip(axes[0], panels.items()):
        for form in sorted({k[1] for k in groups}, key=lambda f: methods.index(f) if f in methods else 9):
            n = methods.index(form) if form in methods else 4
            points = sorted((k[3], median(rs, "wall_seconds"), median(rs, "error"))
                            for k, rs in groups.items() if k[1] == form and k[4] == "ok")
            style = "o--" if "thesis" in form else "o-"
            ax.plot([p[1] for p in points], [p[2] for p in points], style, color=f"C{n}", label=form)
            for cells, t, e in points:
                ax.annotate(f"{cells}", (t, e), textcoords="offset points", xytext=(4, 4), fontsize=8, color=f"C{n}")
        ax.set(xscale="log", yscale="log", xlabel="wall time [s] (one core, median)", ylabel=labels[study][0],
               title=labels[study][1])
        ax.grid(alpha=0.3, which="both")
        ax.legend(title="labels: cells per diameter", fontsize=8)
    fig.tight_layout()
    out = out or Path(args[0]).with_suffix(".png")
    fig.savefig(out, dpi=120)
    print(f"\nwrote {out}")
