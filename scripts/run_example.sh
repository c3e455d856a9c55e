#!/usr/bin/env bash
# Sets up (Debian packages, build) and runs the main example: the lid-driven cavity at
# Re = 1000 on 128² cells, compared with Ghia, Ghia & Shin (1982). Writes VTI frames, the
# centreline profiles (CSV) and a PNG of them under build/results/cavity.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
"$here/build/examples/lid_driven_cavity" 1000 128 "$here/build/results/cavity"
/usr/bin/python3 "$here/scripts/plot_cavity.py" "$here/build/results/cavity" 1000
