#!/usr/bin/env python3
"""The fixed sphere's drag error against the Reynolds number, one line per method and grid, from
the CSVs of `build/benchmarks/sphere_studies reynolds` (benchmarks/results/sphere_reynolds.csv) and of
`build/benchmarks/hydrodynamic_radius drag 3` (array_drag.csv: the sphere in a periodic array
against the array's Stokes drag); prints the table it draws, as Markdown.
  usage: plot_sphere_reynolds.py <csv>... [-o chart.png]"""
import argparse
import csv
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

LABELS = {"spm-2p": "SPM 2P, (3-29)", "spm-1p": "SPM 1P, (3-29)", "spm-2p-cal": "SPM 2P calibrated at Re",
          "spm-1p-cal": "SPM 1P calibrated at Re", "spm-2p-cal-re0": "SPM 2P calibrated, Re 0",
          "spm-1p-cal-re0": "SPM 1P calibrated, Re 0", "sim": "SIM", "sim-fresh": "SIM fresh only"}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv", nargs="+")
    p.add_argument("-o", type=Path, help="the chart")
    a = p.parse_args()
    out = a.o
    lines = defaultdict(dict)  # (method, cells, box) -> Re -> row
    for path in a.csv:
        for r in csv.DictReader(open(path)):
            if "drag_error" in r:  # a periodic array: no C_D of its own, the drag against the array's
                if r["dim"] != "3" or (r["method"].startswith("spm-1p") and float(r["penalty"]) != 3):
                    continue  # 1P at another penalty than the default η = 3
                box = f"periodic array of side {float(r['box']):g}, σ {float(r['sigma']):g}"
                r.update(cd="nan", cd_reference="nan", error=r["drag_error"], xi_over_dx="nan")
            else:
                box = f"{float(r['upstream']):g}+{float(r['downstream']):g}, half width {float(r['half_width']):g}"
            lines[(r["method"], int(float(r["cells_per_diameter"])), box)][float(r["reynolds"])] = r
    print("| method | D/Δx | box (D) | Re | C_D | reference | error | ξ/Δx | wall |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (method, cells, box), by_re in sorted(lines.items()):
        for re_, r in sorted(by_re.items()):
            number = lambda key, digits: "—" if r[key] == "nan" else f"{float(r[key]):.{digits}f}"
            print(f"| {LABELS.get(method, method)} | {cells} | {box} | {re_:g} | {number('cd', 4)} | "
                  f"{number('cd_reference', 4)} | {100 * float(r['error']):+.1f}% | {number('xi_over_dx', 3)} | "
                  f"{float(r['wall_seconds']):.0f} s |")
    if out:
        fig, ax = plt.subplots(figsize=(10, 4.8))
        # the box with the most lines filled, and the periodic array; other boxes hollow
        boxes = [k[2] for k in lines if not k[2].startswith("periodic")]
        main_box = max(set(boxes), key=boxes.count)
        for (method, cells, box), by_re in sorted(lines.items()):
            res = sorted(by_re)
            colour = f"C{list(LABELS).index(method) % 10}" if method in LABELS else "k"
            ax.plot(res, [100 * float(by_re[x]["error"]) for x in res], ("s" if cells > 8 else "o") +
                    ("--" if method.endswith("re0") else "-"), color=colour,
                    mfc=colour if box == main_box or box.startswith("periodic") else "none", label=f"{LABELS.get(method, method)}, D/Δx {cells}, box {box}")
        ax.axhspan(-3, 3, color="0.9", zorder=0)
        ax.axhline(0, color="k", lw=0.6)
        ax.set(xscale="log", xlabel="Re", ylabel="C_D / C_D,ref − 1 [%]",
               title="Fixed sphere: the array's Stokes drag, (3-28) below Re 25, Johnson & Patel above")
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
        fig.tight_layout()
        fig.savefig(out, dpi=120)
        print(f"chart in {out}")


if __name__ == "__main__":
    main()
