#!/usr/bin/python3
"""Draws the gap against time of the bouncing-sphere runs (examples/15-bouncing-sphere), one line
per CSV, with Gondret et al.'s (2002) measured trajectory.
usage: plot_bouncing_sphere.py <png> <experiment.csv> <run.csv>..."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

d = 0.003
fig, ax = plt.subplots(figsize=(7, 4.5))
exp = np.genfromtxt(sys.argv[2], delimiter=",", comments="#")
ax.plot(1e3 * exp[:, 0], exp[:, 1] / d, "ko", ms=3, label="Gondret et al. 2002, St = 152")
for path in sys.argv[3:]:
    data = np.genfromtxt(path, delimiter=",", names=True)
    label = os.path.basename(path).removesuffix(".csv").replace("gap_", "").replace("_", ", ")
    ax.plot(1e3 * data["t_s"], data["gap_over_d"], label=label)
ax.set(xlabel="t (ms)", ylabel="gap / d", xlim=(-20, 180), ylim=(0, 3.5),
       title="Steel sphere bouncing on a wall in RV10 oil (thesis 6.5.1.1)")
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=120)
print(f"wrote {sys.argv[1]}")
