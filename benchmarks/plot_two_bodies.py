#!/usr/bin/python3
"""Draws the distance between the centres and the relative velocity against time of the
two-bodies runs (examples/14-two-bodies), one line per CSV, the thesis's contacts marked.
usage: plot_two_bodies.py <png> <run.csv>..."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
for path in sys.argv[2:]:
    data = np.genfromtxt(path, delimiter=",", names=True)
    label = os.path.basename(path).removesuffix(".csv").replace("_", " ")
    top.plot(data["t"], data["distance"], label=label)
    bottom.plot(data["t"], data["relative_velocity"], label=label)
# thesis 6.5.2.1, Re 20: contact at T = 12.71 (SIM), 14.83 (SPM); final distance 1.09-1.10
top.axhspan(1.09, 1.10, color="grey", alpha=0.3, label="thesis, Re 20: final 1.09-1.10")
top.axhline(1.0, color="k", lw=0.5)
bottom.axhline(0.0, color="k", lw=0.5)
top.set(ylabel="centre distance / d", ylim=(0.9, 2.05))
bottom.set(xlabel="t U / d", ylabel="relative velocity / U (> 0 closing)")
for ax in (top, bottom):
    ax.grid(alpha=0.3)
top.legend(fontsize=7)
top.set_title("Two bodies in a stream, the leader catching up (thesis 6.5.2)")
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=120)
print(f"wrote {sys.argv[1]}")
