#!/usr/bin/env python3
"""A light disk settling in a closed box, by method and grid, through build/dfsi-run: a disk of
d = 1, density ratio 1.15, from rest at (5, 26) in a 10 x 30 box under g = 1, with a viscosity per
Reynolds number (the fall's Re is about 1, 15 and 80 for ν = 0.1, 0.02, 0.005). Methods: SPM 2P
with ξ from (3-29) ('3-29', Re given to it), SPM 2P with the calibrated thickness at that Re
('calibrated') and at Re 0, its Stokes-flow value ('calibrated-stokes'), and SIM ('sim'). Writes each scene and its output under <out>/<case>/, prints the fall speed at
time T (default 35), its deviation from SIM's Richardson limit over the two finest grids, the
wall time and the steps, as a Markdown table.
  usage: light_disk_study.py [--nu 0.02] [--reynolds 20] [--cells 8,16,32]
                             [--methods 3-29,calibrated,sim] [--offset 0] [--time 35] [--cfls 0.4]
                             [--out DIR]
With several CFL numbers it prints, for each method and grid, the observed order in the step and
the spread of the speeds instead of the deviation from SIM."""
import argparse
import csv
import math
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

SCENE = """[domain]
dimension = 2
cells = [{nx}, {ny}]
lower = [0.0, 0.0]
upper = [10.0, 30.0]
[fluid]
viscosity = {nu}
gravity = [0.0, -1.0]
[method]
interface = "{interface}"
{thickness}coupling = "aitken"
[time]
end = {end}
cfl = {cfl}
[output]
folder = "out"
[[particle]]
shape = "disk"
radius = 0.5
density = 1.15
position = [{x}, 26.0]
"""


def fall_speed(trajectory, at):
    with open(trajectory) as f:
        rows = [(float(r["t"]), -float(r["vy"])) for r in csv.DictReader(f) if r["id"] == "0"]
    for (t0, v0), (t1, v1) in zip(rows, rows[1:]):
        if t1 >= at:
            return v0 + (v1 - v0) * (at - t0) / (t1 - t0)
    sys.exit(f"{trajectory}: the run ends at t = {rows[-1][0]}, before {at}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--nu", type=float, default=0.02)
    p.add_argument("--reynolds", type=float, default=20, help="the Re (3-29) and the calibrated thickness are given")
    p.add_argument("--cells", default="8,16,32")
    p.add_argument("--methods", default="3-29,calibrated,sim")
    p.add_argument("--offset", type=float, default=0, help="start the disk this many cells to the side")
    p.add_argument("--time", type=float, default=35)
    p.add_argument("--cfls", default="0.4", help="CFL numbers: each grid is run at each")
    p.add_argument("--out", default=str(ROOT / "build/results/light_disk"))
    p.add_argument("--runner", default=str(ROOT / "build/dfsi-run"))
    a = p.parse_args()
    cells = [int(c) for c in a.cells.split(",")]
    cfls = [float(c) for c in a.cfls.split(",")]
    methods = a.methods.split(",")
    results = {}
    for method in methods:
        thickness = {"3-29": f'thickness = "3-29"\nreynolds = {a.reynolds:g}\n', "calibrated": f"reynolds = {a.reynolds:g}\n",
                     "calibrated-stokes": "", "sim": ""}
        if method not in thickness:
            sys.exit(f"unknown method '{method}': 3-29, calibrated, calibrated-stokes or sim")
        for n in cells:
            for cfl in cfls:
                case = (f"nu{a.nu:g}_{method}_{n}" + (f"_offset{a.offset:g}" if a.offset else "") +
                        (f"_cfl{cfl:g}" if cfl != 0.4 else ""))
                folder = Path(a.out) / case
                folder.mkdir(parents=True, exist_ok=True)
                scene = folder / "scene.toml"
                scene.write_text(SCENE.format(
                    nx=10 * n, ny=30 * n, nu=a.nu, interface="sim" if method == "sim" else "spm-2p",
                    thickness=thickness[method], end=a.time + 1, cfl=cfl, x=5 + a.offset / n))
                start = time.monotonic()
                log = subprocess.run([a.runner, str(scene)], capture_output=True, text=True)
                wall = time.monotonic() - start
                if log.returncode:
                    sys.exit(f"{case}: {log.stdout[-500:]}{log.stderr[-500:]}")
                steps = re.search(r"after (\d+) steps", log.stdout)
                results[(method, n, cfl)] = (fall_speed(folder / "out/trajectory.csv", a.time), wall,
                                             int(steps.group(1)) if steps else 0)
                print(f"{case}: {results[(method, n, cfl)][0]:.4f} ({wall:.1f} s)", file=sys.stderr)
    reference = None
    if "sim" in methods and len(cells) >= 3 and len(cfls) == 1:
        v1, v2, v3 = (results[("sim", n, cfls[0])][0] for n in cells[-3:])
        ratio = (v1 - v2) / (v2 - v3)
        if ratio > 1:
            reference = v3 - (v2 - v3) / (ratio - 1)
            print(f"SIM's Richardson limit over d/dx {cells[-3:]}: {reference:.4f} "
                  f"(differences {v1 - v2:.4f}, {v2 - v3:.4f}, ratio {ratio:.2f})")
    print(f"\nfall speed at t = {a.time:g}, ν = {a.nu:g}" + (f", offset {a.offset:g} cells" if a.offset else ""))
    print("| d/Δx | CFL | " + " | ".join(methods) + " |")
    print("|---|---|" + "---|" * len(methods))
    for n in cells:
        for cfl in cfls:
            cols = []
            for m in methods:
                v, wall, steps = results[(m, n, cfl)]
                dev = f" ({100 * (v / reference - 1):+.1f}%)" if reference else ""
                cols.append(f"{v:.4f}{dev}, {wall:.1f} s, {steps} steps")
            print(f"| {n} | {cfl:g} | " + " | ".join(cols) + " |")
    if len(cfls) >= 3:  # convergence in the step: the last three CFL numbers, each half the one before
        print("\nin the step (CFL " + ", ".join(f"{c:g}" for c in cfls[-3:]) + "): observed order, spread of the three")
        for m in methods:
            for n in cells:
                v1, v2, v3 = (results[(m, n, c)][0] for c in cfls[-3:])
                order = math.log2(abs((v1 - v2) / (v2 - v3))) if v2 != v3 and v1 != v2 else float("nan")
                spread = max(v1, v2, v3) / min(v1, v2, v3) - 1
                print(f"{m}, d/dx {n}: {v1:.4f}, {v2:.4f}, {v3:.4f}; order {order:.2f}, spread {100 * spread:.2f}%")

if __name__ == "__main__":
    main()
