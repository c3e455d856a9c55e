#!/usr/bin/python3
"""Draws the sphere on the floor of a Couette flow (examples/17-sphere-in-shear, thesis 6.5.1.4,
the layout of its Figure 6-5): the translational speed u and the rolling speed -a w_z against
time, one panel per Re_w, a colour per CSV; the gap under the sphere below them.
usage: plot_sphere_in_shear.py <png> <run.csv>..."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

runs = [(os.path.basename(p).removesuffix(".csv"), np.genfromtxt(p, delimiter=",", names=True)) for p in sys.argv[2:]]
reynolds = sorted({name.split("_")[0] for name, _ in runs}, key=lambda r: float(r[2:]))
fig, axes = plt.subplots(2, len(reynolds), figsize=(6 * len(reynolds), 6.5), sharex=True, squeeze=False,
                         gridspec_kw={"height_ratios": [2, 1]})
for column, re in enumerate(reynolds):
    for n, (name, data) in enumerate(r for r in runs if r[0].startswith(re + "_")):
        colour = f"C{n}"
        label = name.removeprefix(re + "_").replace("_", " ")
        axes[0][column].plot(data["t"], data["u"], color=colour, label=f"{label}: u")
        axes[0][column].plot(data["t"], data["rolling"], color=colour, ls="--", label=f"{label}: -a w_z")
        axes[1][column].plot(data["t"], data["gap"] / 0.125, color=colour, label=label)
    axes[0][column].set(ylabel="speed / u_w", title=f"sphere on the floor of a Couette flow, Re_w {re[2:]}")
    axes[1][column].set(xlabel="t u_w / H", ylabel="gap / D")
for ax in axes.flat:
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=120)
print(f"wrote {sys.argv[1]}")
