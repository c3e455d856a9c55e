#!/usr/bin/python3
"""Draws the settling disk's height and fall speed against Bergmann et al. (2014) as a PNG.
usage: plot_settling_disk.py <results folder>"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

folder = Path(sys.argv[1])
here = Path(__file__).resolve().parent.parent
run = np.genfromtxt(folder / "settling_disk_trajectory.csv", delimiter=",", names=True)
ref = np.loadtxt(here / "examples/05-settling-disk/bergmann2014_fig19_falling_disk_2x6_y_vs_t.csv", comments="#", delimiter=",")
fig, ax = plt.subplots(1, 2, figsize=(10, 4.5))
ax[0].plot(run["t"], run["y"], "-", label="dfsi, SPM 1P (calibrated) + Aitken")
ax[0].plot(ref[:, 0], ref[:, 1], "o", mfc="none", ms=4, label="Bergmann et al. (2014)")
ax[0].set(xlabel="t [s]", ylabel="height of the centre [cm]")
ax[1].plot(run["t"], -run["vy"], "-", label="dfsi")
t_mid = 0.5 * (ref[1:, 0] + ref[:-1, 0])
ax[1].plot(t_mid, -np.diff(ref[:, 1]) / np.diff(ref[:, 0]), "o", mfc="none", ms=4, label="Bergmann et al. (differences)")
ax[1].set(xlabel="t [s]", ylabel="fall speed [cm/s]", ylim=(-8, 20))
for a in ax:
    a.grid(alpha=0.3)
    a.legend()
fig.suptitle("Disk d = 0.25 cm, density ratio 1.5, settling in a 2 x 6 cm box")
fig.tight_layout()
out = folder / "settling_disk.png"
fig.savefig(out, dpi=120)
print(f"wrote {out}")
