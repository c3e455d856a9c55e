#!/usr/bin/env python3
"""The fixed sphere's drag over grids (build/benchmarks/sphere_studies grids --reynolds 3|150 --cells ..., --methods sphere_grids.csv), the
analogue of the thesis's Figures 3-8 and 3-9: C_D against dx per method with SIM's pressure and
viscous parts, and the error against the reference ((3-28) at Re 3, Johnson & Patel at Re 150).
Runs in a box smaller than the largest of their Re (the thesis's, in the committed CSV) are dotted
lines of their own.
usage: plot_grids.py <sphere_grids.csv> [-o out.png]"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.ticker import NullFormatter

parser = argparse.ArgumentParser()
parser.add_argument("csv")
parser.add_argument("-o", "--output", default="sphere_grids.png")
args = parser.parse_args()

labels = {0: "SPM 2P", 1: "SPM 1P", 2: "SIM", 3: "SIM fresh only", 4: "SIM, thesis's blend"}  # 4: C_H = 0, before 2026-12-15
colours = {method: f"C{method}" for method in labels}  # one colour per method, whatever the box
runs = {}  # (Re, method, box) -> {cells: row}; a later row of the same run replaces an earlier one
for row in csv.DictReader(open(args.csv)):
    box = tuple(float(row[k]) for k in ("upstream", "downstream", "half_width"))
    key = (float(row["reynolds"]), int(float(row["method"])), box)
    runs.setdefault(key, {})[int(float(row["cells_per_diameter"]))] = row
if not runs:
    raise SystemExit(f"no rows in {args.csv}")

reynolds = sorted({re for re, _, _ in runs})
def box_volume(box):  # upstream, downstream, half width in D
    return (box[0] + box[1]) * (2 * box[2]) ** 2
largest_box = {re: max((box for run_re, _, box in runs if run_re == re), key=box_volume) for re in reynolds}
fig, axes = plt.subplots(2, len(reynolds), figsize=(6 * len(reynolds), 8), squeeze=False)
for column, re in enumerate(reynolds):
    drag, error = axes[0][column], axes[1][column]
    reference = None
    for (run_re, method, box), by_cells in sorted(runs.items()):
        if run_re != re:
            continue
        other_box = box != largest_box[re]
        label = labels.get(method, method)
        if other_box:
            label = f"{label}, box {box[0]:g} + {box[1]:g} × {2 * box[2]:g}"
        cells = sorted(by_cells)
        dx = [1 / c for c in cells]
        rows = [by_cells[c] for c in cells]
        first = rows[0]
        reference = float(first["cd_johnson_patel"]) if first["cd_johnson_patel"] != "nan" else float(first["cd_correlation"])
        cd = [float(r["cd"]) for r in rows]
        style = "o--" if method == 4 else "x:" if other_box else "o-"
        colour = colours.get(method)
        drag.plot(dx, cd, style, color=colour, label=label)
        error.loglog(dx, [abs(c / reference - 1) for c in cd], style, color=colour, label=label)
        if method in (2, 3):
            drag.plot(dx, [float(r["cd_pressure"]) for r in rows], "x--" if other_box else "s--", color=colour, ms=4,
                      label=f"{label}: pressure part")
            drag.plot(dx, [float(r["cd_viscous"]) for r in rows], "x:" if other_box else "^:", color=colour, ms=4,
                      label=f"{label}: viscous part")
    name = "Johnson & Patel" if re == 150 else "(3-28)"
    drag.axhline(reference, color="k", lw=1.5, label=f"{name}: {reference:.3f}")
    drag.set_xlabel("dx / D")
    drag.set_ylabel("C_D")
    drag.set_title(f"Fixed sphere, Re {re:g}: C_D and SIM's parts")
    error.set_xlabel("dx / D")
    error.set_ylabel(f"|C_D / C_D,ref - 1|, ref {name}")
    error.set_title(f"Re {re:g}: error against {name}")
    grids = sorted({c for (run_re, _, _), by_cells in runs.items() if run_re == re for c in by_cells})
    error.xaxis.set_minor_formatter(NullFormatter())
    for ax in (drag, error):
        ax.set_xticks([1 / c for c in grids])
        ax.set_xticklabels([f"1/{c}" for c in grids])
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=6, ncol=2)
fig.tight_layout()
fig.savefig(args.output, dpi=110)
print(f"wrote {args.output}")
