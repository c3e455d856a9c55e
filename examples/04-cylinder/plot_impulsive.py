#!/usr/bin/env python3
"""The impulsively started cylinder at Re 1000 (build/examples/cylinder impulsive ...) against
Koumoutsakos & Leonard (1995): C_D(T) per method and grid, and SIM's pressure and friction parts.
usage: plot_impulsive.py <results folder> [-o out.png]"""
import argparse
import csv
import glob
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

parser = argparse.ArgumentParser()
parser.add_argument("folder")
parser.add_argument("-o", "--output", default="impulsive_cylinder.png")
args = parser.parse_args()

runs = []
for path in sorted(glob.glob(os.path.join(args.folder, "impulsive_cylinder_*.csv"))):
    method, cells = os.path.basename(path)[len("impulsive_cylinder_"):-4].rsplit("_", 1)
    rows = list(csv.DictReader(open(path)))
    runs.append((method, int(cells), rows))
if not runs:
    raise SystemExit(f"no impulsive_cylinder_*.csv in {args.folder}")

labels = {"spm-2p": "SPM 2P", "spm-1p": "SPM 1P", "sim": "SIM", "sim-fresh": "SIM fresh only"}
fig, (total, parts) = plt.subplots(1, 2, figsize=(12, 4.5))
reference = runs[0][2]
T = [float(r["T"]) for r in reference]
total.plot(T, [float(r["cd_kl"]) for r in reference], "k-", lw=2.5, label="Koumoutsakos & Leonard")
parts.plot(T, [float(r["cd_pressure_kl"]) for r in reference], "k-", lw=2.5, label="K&L pressure")
parts.plot(T, [float(r["cd_friction_kl"]) for r in reference], "k--", lw=2.5, label="K&L friction")
for method, cells, rows in sorted(runs, key=lambda r: (r[0], r[1])):
    t = [float(r["T"]) for r in rows]
    style = "-" if cells >= 64 else ":"
    total.plot(t, [float(r["cd"]) for r in rows], style, label=f"{labels.get(method, method)}, D/dx {cells}")
    if method == "sim":
        parts.plot(t, [float(r["cd_pressure"]) for r in rows], style, label=f"SIM pressure, D/dx {cells}")
        parts.plot(t, [float(r["cd_friction"]) for r in rows], style, label=f"SIM friction, D/dx {cells}")
for ax, title in ((total, "C_D"), (parts, "SIM's parts of C_D")):
    ax.set_xlim(0, 5)
    ax.set_ylim(0, 2)
    ax.set_xlabel("T = U t / R")
    ax.set_title(f"Impulsively started cylinder, Re 1000: {title}")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(args.output, dpi=110)
print(f"wrote {args.output}")
