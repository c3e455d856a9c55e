#!/usr/bin/python3
"""A body settling to its terminal velocity (examples/10) at CFL 0.4, 0.2 and 0.1: its fall speed
at the end of each run, the differences between the steps, the observed order in the step and
the spread of the three (issue 22's test: within 1% of each other, within 3% of 1).

  benchmarks/settling_step.py [--build build] --cells 8 --method spm-1p-cal
      [--forcing-cfl 0.4] [--width 10] [--height 30] [--end 22.5] [--coupling explicit] [--csv FILE]
  benchmarks/settling_step.py --dimension 2 --reynolds 10 --cells 8 16 --method sim spm-1p-cal spm-2p-cal
      [--density-ratio 2] [--reference-cells 64] [--reference-method sim] [--drag-coefficient C]

Several --cells and --method run each pair, one line each; --csv writes every run (cells, method,
CFL, fall speed, median wall seconds of --repeat runs, the distance off the axis at the end) for benchmarks/plot_settling_step.py, the
chart of error against cost.

In 3D the sphere of thesis 3.2.3.1, whose net weight balances (3-28) at U = 1. In 2D a disk in a
closed channel as wide as --width: its net weight balances, at U = 1, the C_D of the fixed disk
in the disk's frame (the cylinder example with the stream between walls moving with it, on
--reference-cells; or --drag-coefficient), so the fall speed is 1 when the moving disk feels
what the fixed one does. Each run is a build/examples executable; they run one after the other
on one core."""
import argparse
import math
import re
import statistics
import subprocess
import sys

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--build", default="build")
parser.add_argument("--dimension", type=int, choices=[2, 3], default=3)
parser.add_argument("--reynolds", type=float, default=None, help="Re at U = 1 (3D: 30, the thesis's)")
parser.add_argument("--density-ratio", type=float, default=None, help="rho_s / rho_f (3D: 10, 2D: 2)")
parser.add_argument("--drag-coefficient", type=float, default=0, help="2D: the C_D to balance (0: measure it)")
parser.add_argument("--reference-cells", type=int, default=64, help="2D: the fixed disk's cells per diameter")
parser.add_argument("--reference-method", default="sim", help="2D: the fixed disk's method")
parser.add_argument("--cells", type=int, nargs="+", default=[8])
parser.add_argument("--method", nargs="+", default=["spm-1p-cal"])
parser.add_argument("--csv", default="", help="write every run to this CSV")
parser.add_argument("--repeat", type=int, default=1, help="runs of each, for the median wall time")
parser.add_argument("--forcing-cfl", type=float, default=None,
                    help="SPM's forcing time as a CFL number at U = 1 (0: each step's own; default 0.4, or the longest "
                         "the calibrated thickness holds for, nu tau / dx^2 = 0.5, if shorter)")
parser.add_argument("--width", type=float, default=10)
parser.add_argument("--height", type=float, default=30)
parser.add_argument("--end", type=float, default=22.5)
parser.add_argument("--average", type=float, default=0, help="the terminal velocity as the mean over this last time")
parser.add_argument("--coupling", default="explicit")
parser.add_argument("--sim-loads", default="momentum", help="SIM's loads: tractions or momentum (the momentum balance)")
parser.add_argument("--cfl", type=float, nargs=3, default=[0.4, 0.2, 0.1])
args = parser.parse_args()
reynolds = args.reynolds or 30
density_ratio = args.density_ratio or (10 if args.dimension == 3 else 2)


def run(command, *patterns):
    out = subprocess.run(command, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{' '.join(command)} failed:\n{out.stderr}")
    found = [re.search(pattern, out.stdout) for pattern in patterns]
    if not all(found):
        sys.exit(f"{' '.join(command)}: not all of {patterns} in\n{out.stdout}")
    return found


cd = args.drag_coefficient
if args.dimension == 2 and cd == 0:
    # the fixed disk between walls moving with the stream, as wide as the box, until steady (or
    # for a shedding wake's mean over the last quarter of the run)
    command = [f"{args.build}/examples/cylinder", "--reynolds", f"{reynolds:g}", "--cells", str(args.reference_cells),
               "--half-height", f"{args.width / 2:g}", "--method", args.reference_method, "--end",
               "50" if reynolds > 40 else "15"]
    (found,) = run(command, r"mean C_D over the last quarter ([0-9.]+).*steps in ([0-9.]+) s")
    cd = float(found.group(1))
    print(f"the fixed disk ({args.reference_method}, d/dx {args.reference_cells}): C_D {cd:.4f} ({found.group(2)} s)",
          flush=True)

body = "sphere" if args.dimension == 3 else "disk"
csv_file = None
if args.csv:  # row by row, so that a study cut short keeps its runs
    csv_file = open(args.csv, "w")
    csv_file.write(f"# benchmarks/settling_step.py: settling {body}, Re {reynolds:g}, density ratio {density_ratio:g}, "
                   f"C_D {cd:.6g}, box {args.width:g} x {args.height:g}, {args.coupling} coupling\n")
    csv_file.write("cells,method,cfl,fall_speed,wall_seconds,runs,off_axis\n")
for cells in args.cells:
    forcing_cfl = args.forcing_cfl if args.forcing_cfl is not None else min(0.4, 0.5 * reynolds / cells)
    for method in args.method:
        speeds, walls = [], []
        for cfl in args.cfl:
            command = [f"{args.build}/examples/settling_sphere", "--dimension", str(args.dimension), "--reynolds",
                       f"{reynolds:g}", "--density-ratio", f"{density_ratio:g}", "--drag-coefficient", f"{cd:.10g}",
                       "--cells", str(cells), "--method", method, "--coupling", args.coupling, "--width", f"{args.width:g}",
                       "--height", f"{args.height:g}", "--end", f"{args.end:g}", "--cfl", f"{cfl:g}", "--forcing-cfl",
                       f"{forcing_cfl:g}", "--average", f"{args.average:g}", "--sim-loads", args.sim_loads]
            times = []
            for _ in range(args.repeat):  # the same answer each time; the wall time varies
                speed, wall, off_axis = run(command, r"fall speed ([0-9.]+) at t = ([0-9.]+)",
                                            r"sub-iterations a step, ([0-9.]+) s", r"([0-9.]+) d off the axis")
                times.append(float(wall.group(1)))
            speeds.append(float(speed.group(1)))
            walls.append(statistics.median(times))
            if csv_file:
                csv_file.write(f"{cells},{method},{cfl:g},{speeds[-1]},{walls[-1]},{args.repeat},{off_axis.group(1)}\n")
                csv_file.flush()
            print(f"d/dx {cells}, {method}, CFL {cfl:g}: fall speed {speeds[-1]:.4f} at t = {speed.group(2)}, "
                  f"{off_axis.group(1)} d off the axis ({walls[-1]:.1f} s)", flush=True)
        d1, d2 = speeds[0] - speeds[1], speeds[1] - speeds[2]
        order = math.log2(d1 / d2) if d1 * d2 > 0 else float("nan")
        spread = (max(speeds) - min(speeds)) / min(speeds)
        print(f"settling {body} Re {reynolds:g}, density ratio {density_ratio:g}, d/dx {cells}, {method}, forcing CFL "
              f"{forcing_cfl:g}, {args.coupling}, box {args.width:g} x {args.height:g}: differences {d1:.4f}, {d2:.4f}; "
              f"order {order:.1f}; spread {100 * spread:.1f}%; farthest from 1: {100 * max(abs(s - 1) for s in speeds):.1f}%",
              flush=True)
