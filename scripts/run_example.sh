#!/usr/bin/env bash
# Sets up (Debian packages, build) and runs the main example: the settling disk of Glowinski
# et al. (2001) with SPM 1P (the library's default) and Aitken-coupled sub-iterations,
# against Bergmann et al. (2014).
# Writes VTI frames, the trajectory (CSV) and a PNG under build/results/settling_disk.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build" settling_disk  # only what the example needs
"$here/build/examples/settling_disk" --output "$here/build/results/settling_disk"
/usr/bin/python3 "$here/scripts/plot_settling_disk.py" "$here/build/results/settling_disk"
