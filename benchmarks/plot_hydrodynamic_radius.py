#!/usr/bin/python3
"""The calibration of SPM's interface thickness from hydrodynamic_radius.csv: for each dimension,
form (1P at each penalty η), grid and viscous Courant number σ, the ξ/Δx at which the radius error crosses zero (linear
interpolation) as a Markdown table, and a chart of those ξ*/Δx against σ with the library's
calibrated rule ξ/Δx = c0 + c1 σ^p (spm/indicator.hpp; 1P's fitted at its default η = 3).
  usage: plot_hydrodynamic_radius.py <csv> [-o chart.png]"""
import argparse
import csv
import math
from collections import defaultdict

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

RULES = {"spm-2p": (0.17, 1.5, 0.75), "spm-1p": (0.14, 1.16, 0.73)}  # spm::TwoProjection / OneProjection
DEFAULT_PENALTY = 3.0  # spm::Parameters::penalty, at which OneProjection's rule is fitted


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
            penalty = float(r["penalty"]) if r["form"] == "spm-1p" else DEFAULT_PENALTY  # 2P has none
            key = (r["dim"], r["form"], penalty, int(r["cells_per_diameter"]), float(r["sigma"]))
            errors[key][float(r["xi_over_dx"])] = float(r["radius_error"])
    roots = {}
    print("| dim | form | η | d/Δx | σ | radius error at the thinnest ξ | ξ*/Δx (error 0) | rule |")
    print("|---|---|---|---|---|---|---|---|")
    for key in sorted(errors):
        xs = sorted(errors[key])
        root = None
        for lo, hi in zip(xs, xs[1:]):
            elo, ehi = errors[key][lo], errors[key][hi]
            if not (math.isnan(elo) or math.isnan(ehi)) and elo <= 0 <= ehi:
                root = lo + (hi - lo) * (-elo) / (ehi - elo)
                break
        dim, form, penalty, cells, sigma = key
        c0, c1, power = RULES[form]
        rule = "—" if penalty != DEFAULT_PENALTY else f"{c0 + c1 * sigma ** power:.2f}" if sigma <= 0.5 else "refused"
        roots[key] = root
        print(f"| {dim}D | {form} | {penalty:g} | {cells} | {sigma:g} | {errors[key][xs[0]]:+.3f} (ξ/Δx {xs[0]:g}) | "
              f"{'—' if root is None else f'{root:.2f}'} | {rule} |")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for ax, form in zip(axes, ("spm-2p", "spm-1p")):
        for (dim, f, penalty, cells) in sorted({k[:4] for k in roots if k[1] == form}):
            pts = sorted((k[4], v) for k, v in roots.items() if k[:4] == (dim, f, penalty, cells) and v is not None)
            if pts:
                default = penalty == DEFAULT_PENALTY
                ax.semilogx([s for s, _ in pts], [v for _, v in pts], ("o-" if dim == "2" else "s--") if default else ":",
                            alpha=1 if default else 0.45,
                            label=f"{dim}D, d/Δx {cells}" + ("" if form == "spm-2p" else f", η {penalty:g}"))
        c0, c1, power = RULES[form]
        sig = [10 ** (e / 20) for e in range(-40, -5)] + [0.5]
        ax.semilogx(sig, [c0 + c1 * s ** power for s in sig], "k-", lw=2,
                    label=f"rule {c0} + {c1} σ^{power} (σ ≤ 0.5)")
        ax.set_title(f"SPM {form[4:].upper()}: ξ with the geometric radius in Stokes flow")
        ax.set_xlabel("σ = ν Δt / Δx²")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("ξ*/Δx")
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print(f"\nchart: {a.output}")


if __name__ == "__main__":
    main()
