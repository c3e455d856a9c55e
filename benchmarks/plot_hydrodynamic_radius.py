#!/usr/bin/python3
"""The calibration of SPM's interface thickness from hydrodynamic_radius.csv: for each dimension,
form, grid and viscous Courant number σ, the ξ/Δx at which the radius error crosses zero (linear
interpolation) as a Markdown table, and a chart of those ξ*/Δx against σ with the library's
calibrated rule ξ/Δx = c0 + c1 σ^p (spm/indicator.hpp).
  usage: plot_hydrodynamic_radius.py <csv> [-o chart.png]"""
import argparse
import csv
import math
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

RULES = {"spm-2p": (0.17, 1.5, 0.75), "spm-1p": (0.17, 2.24, 0.77)}  # spm::TwoProjection / OneProjection


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    p.add_argument("-o", "--output", default="hydrodynamic_radius.png")
    a = p.parse_args()
    errors = defaultdict(dict)
    with open(a.csv) as f:
        for r in csv.DictReader(f):
            if float(r["xi_over_dx"]) <= 0:
                continue  # a run of the calibrated rule itself
            key = (r["dim"], r["form"], int(r["cells_per_diameter"]), float(r["sigma"]))
            errors[key][float(r["xi_over_dx"])] = float(r["radius_error"])
    roots = {}
    print("| dim | form | d/Δx | σ | radius error at the thinnest ξ | ξ*/Δx (error 0) | rule |")
    print("|---|---|---|---|---|---|---|")
    for key in sorted(errors):
        xs = sorted(errors[key])
        root = None
        for lo, hi in zip(xs, xs[1:]):
            elo, ehi = errors[key][lo], errors[key][hi]
            if not (math.isnan(elo) or math.isnan(ehi)) and elo <= 0 <= ehi:
                root = lo + (hi - lo) * (-elo) / (ehi - elo)
                break
        c0, c1, power = RULES[key[1]]
        rule = f"{c0 + c1 * key[3] ** power:.2f}" if key[3] <= 0.5 else "refused"
        roots[key] = root
        print(f"| {key[0]}D | {key[1]} | {key[2]} | {key[3]:g} | {errors[key][xs[0]]:+.3f} (ξ/Δx {xs[0]:g}) | "
              f"{'—' if root is None else f'{root:.2f}'} | {rule} |")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, form in zip(axes, ("spm-2p", "spm-1p")):
        for (dim, f, cells) in sorted({k[:3] for k in roots if k[1] == form}):
            pts = sorted((k[3], v) for k, v in roots.items() if k[:3] == (dim, f, cells) and v is not None)
            if pts:
                ax.semilogx([s for s, _ in pts], [v for _, v in pts], "o-" if dim == "2" else "s--",
                            label=f"{dim}D, d/Δx {cells}")
        c0, c1, power = RULES[form]
        sig = [10 ** (e / 20) for e in range(-40, -5)] + [0.5]
        ax.semilogx(sig, [c0 + c1 * s ** power for s in sig], "k-", lw=2,
                    label=f"rule {c0} + {c1} σ^{power} (σ ≤ 0.5)")
        ax.set_title(f"SPM {form.upper()}: ξ with the geometric radius in Stokes flow")
        ax.set_xlabel("σ = ν Δt / Δx²")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("ξ*/Δx")
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print(f"\nchart: {a.output}")


if __name__ == "__main__":
    main()
