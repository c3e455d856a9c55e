#!/usr/bin/python3
"""Draws the soft-sphere law's cost per body and sub-step against the number of bodies.
usage: plot_collision_scaling.py <collision_scaling.csv> <png>"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

data = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
fig, ax = plt.subplots(figsize=(6, 4.5))
for dim, marker in ((2, "o-"), (3, "s-")):
    rows = data[data["dim"] == dim]
    ax.loglog(rows["bodies"], rows["microseconds_per_body_substep"], marker, label=f"{dim}D")
ax.set(xlabel="bodies (volume fraction 0.3)", ylabel="µs per body and sub-step (median of 3)",
       title="Soft-sphere contacts: neighbour search, geometry, forces")
ax.set_ylim(0.01, 100)
ax.grid(alpha=0.3, which="both")
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print(f"wrote {sys.argv[2]}")
