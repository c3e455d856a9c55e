#!/usr/bin/python3
"""Draws the block's runs on the floor (examples/16-body-on-wall, thesis 6.5.1.5): its speed and
its tilt against time, one line per CSV, the thesis's frictionless final speed and frictional
stop marked; and, given ellipse runs, their height and angle (6.5.1.3).
usage: plot_body_on_wall.py <png> <run.csv>..."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

runs = [(os.path.basename(p).removesuffix(".csv"), np.genfromtxt(p, delimiter=",", names=True)) for p in sys.argv[2:]]
blocks = [r for r in runs if r[0].startswith("block")]
ellipses = [r for r in runs if r[0].startswith("ellipse")]
columns = 1 + bool(ellipses)
fig, axes = plt.subplots(2, columns, figsize=(6.5 * columns, 6.5), sharex="col", squeeze=False)
for name, data in blocks:
    axes[0][0].plot(data["t"], data["u"], label=name.replace("_", " "))
    axes[1][0].plot(data["t"], np.degrees(data["angle"]), label=name.replace("_", " "))
axes[0][0].axhline(0.56, color="grey", ls="--", lw=1, label="thesis, frictionless: final 0.56")
axes[0][0].axvline(2.2, color="grey", ls=":", lw=1, label="thesis, friction: stops at 2.2")
axes[0][0].set(ylabel="u / U", title="copper block on a wall (thesis 6.5.1.5)")
axes[1][0].set(xlabel="t U / L", ylabel="tilt (degrees)")
for name, data in ellipses:
    axes[0][1].plot(data["t"], data["y"], label=name.replace("_", " "))
    axes[1][1].plot(data["t"], np.degrees(data["angle"]), label=name.replace("_", " "))
if ellipses:
    # from just before it reaches the floor: the fall before it is held at U
    axes[0][1].set(ylabel="centre height", title="ellipse falling on a frictionless wall (thesis 6.5.1.3)",
                   xlim=(6, None), ylim=(0.2, 0.8))
    axes[1][1].set(xlabel="t U / L", ylabel="angle (degrees)")
for ax in axes.flat:
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=120)
print(f"wrote {sys.argv[1]}")
