#!/usr/bin/python3
"""Draws the cavity centreline profiles against Ghia, Ghia & Shin (1982) as a PNG.
usage: plot_cavity.py <results folder> <Re>"""
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

folder, re = Path(sys.argv[1]), sys.argv[2]
u = np.genfromtxt(folder / f"cavity_Re{re}_u_centreline.csv", delimiter=",", names=True)
v = np.genfromtxt(folder / f"cavity_Re{re}_v_centreline.csv", delimiter=",", names=True)
line = np.genfromtxt(folder / f"cavity_Re{re}_profiles.csv", delimiter=",", names=True)
fig, ax = plt.subplots(1, 2, figsize=(10, 4.5))
ax[0].plot(line["u_at_x_half"], line["s"], "-", label="dfsi")
ax[0].plot(u["u_ghia"], u["y"], "o", mfc="none", label="Ghia et al. (1982)")
ax[0].set(xlabel="u / U on x = 0.5", ylabel="y", title=f"Re = {re}")
ax[1].plot(line["s"], line["v_at_y_half"], "-", label="dfsi")
ax[1].plot(v["x"], v["v_ghia"], "o", mfc="none", label="Ghia et al. (1982)")
ax[1].set(xlabel="x", ylabel="v / U on y = 0.5", title=f"Re = {re}")
for a in ax:
    a.grid(alpha=0.3)
    a.legend()
fig.tight_layout()
out = folder / f"cavity_Re{re}_centrelines.png"
fig.savefig(out, dpi=120)
dev = max(np.max(np.abs(u["u"] - u["u_ghia"])), np.max(np.abs(v["v"] - v["v_ghia"])))
print(f"wrote {out}; largest deviation from Ghia et al.: {dev:.4f} of the lid velocity")
