#!/usr/bin/python3
"""The settling sphere of thesis 3.2.3.1 (examples/10) at CFL 0.4, 0.2 and 0.1: its fall speed at
the end of each run, the differences between the steps, the observed order in the step and the
spread of the three (issue 22's test: within 1% of each other, within 3% of 1).

  benchmarks/settling_sphere_step.py [--build build] --cells 8 --method spm-1p-cal
      [--forcing-cfl 0.4] [--width 10] [--height 30] [--end 22.5] [--coupling explicit]

Each run is build/examples/settling_sphere with those options; the three run one after the other
on one core."""
import argparse
import math
import re
import subprocess
import sys

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--build", default="build")
parser.add_argument("--cells", type=int, default=8)
parser.add_argument("--method", default="spm-1p-cal")
parser.add_argument("--forcing-cfl", type=float, default=0.4, help="SPM's forcing time as a CFL number (0: each step's own)")
parser.add_argument("--width", type=float, default=10)
parser.add_argument("--height", type=float, default=30)
parser.add_argument("--end", type=float, default=22.5)
parser.add_argument("--coupling", default="explicit")
parser.add_argument("--cfl", type=float, nargs=3, default=[0.4, 0.2, 0.1])
args = parser.parse_args()

speeds, walls = [], []
for cfl in args.cfl:
    command = [f"{args.build}/examples/settling_sphere", "--cells", str(args.cells), "--method", args.method,
               "--coupling", args.coupling, "--width", str(args.width), "--height", str(args.height),
               "--end", str(args.end), "--cfl", str(cfl), "--forcing-cfl", str(args.forcing_cfl)]
    out = subprocess.run(command, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{' '.join(command)} failed:\n{out.stderr}")
    speed = re.search(r"fall speed ([0-9.]+) at t = ([0-9.]+)", out.stdout)
    wall = re.search(r"sub-iterations a step, ([0-9.]+) s", out.stdout)
    speeds.append(float(speed.group(1)))
    walls.append(float(wall.group(1)))
    print(f"CFL {cfl:g}: fall speed {speeds[-1]:.4f} at t = {speed.group(2)} ({walls[-1]:.0f} s)", flush=True)

d1, d2 = speeds[0] - speeds[1], speeds[1] - speeds[2]
order = math.log2(d1 / d2) if d1 * d2 > 0 else float("nan")
spread = (max(speeds) - min(speeds)) / min(speeds)
print(f"settling sphere d/dx {args.cells}, {args.method}, forcing CFL {args.forcing_cfl:g}, {args.coupling}, box "
      f"{args.width:g} x {args.height:g}: differences {d1:.4f}, {d2:.4f}; order {order:.1f}; spread {100 * spread:.1f}%; "
      f"farthest from 1: {100 * max(abs(s - 1) for s in speeds):.1f}%")
