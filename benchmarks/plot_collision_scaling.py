#!/usr/bin/python3
"""Draws the soft-sphere law's cost per body and sub-step, and per candidate pair and sub-step,
against the number of bodies.
usage: plot_collision_scaling.py <collision_scaling.csv> <png>"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

data = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
fig, ax = plt.subplots(figsize=(6, 4.5))
for dim, colour in ((2, "C0"), (3, "C1")):
    rows = data[data["dim"] == dim]
    per_body = rows["microseconds_per_body_substep"]
    ax.loglog(rows["bodies"], per_body, "o-", color=colour, label=f"{dim}D, per body")
    ax.loglog(rows["bodies"], per_body * rows["bodies"] / rows["candidate_pairs"], "s--", color=colour,
              label=f"{dim}D, per candidate pair")
ax.set(xlabel="bodies (volume fraction 0.3)", ylabel="µs per sub-step (median of 3)",
       title="Soft-sphere contacts: neighbour search, geometry, forces")
ax.set_ylim(0.01, 100)
ax.grid(alpha=0.3, which="both")
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
print(f"wrote {sys.argv[2]}")
