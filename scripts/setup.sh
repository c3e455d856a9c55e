#!/usr/bin/env bash
# Installs exactly the Debian packages dfsi needs, then configures and builds.
# Idempotent: apt skips what is installed, cmake reuses the build folder.
# Usage: scripts/setup.sh [build-dir] [target ...]   (no targets: all of them)
#   DFSI_WITH_PETSC=ON|OFF switches the PETSc backend (and its packages) on or off; unset, the
#   build folder keeps what it had (OFF on a new one). DFSI_WERROR=ON makes warnings errors in
#   dfsi's own targets (CI).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
packages=(build-essential cmake pkg-config
          libeigen3-dev libfmt-dev catch2 libfftw3-dev
          libsuitesparse-dev libopenblas-dev libtomlplusplus-dev libmuparser-dev libcli11-dev
          python3-matplotlib python3-numpy clang-format)
[ "${DFSI_WITH_PETSC:-OFF}" = ON ] && packages+=(petsc-dev libopenmpi-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd=sudo
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

options=(-DCMAKE_BUILD_TYPE=Release)
[ -n "${DFSI_WITH_PETSC:-}" ] && options+=(-DDFSI_WITH_PETSC="$DFSI_WITH_PETSC")
[ -n "${DFSI_WERROR:-}" ] && options+=(-DDFSI_WERROR="$DFSI_WERROR")
mkdir -p "$build"
cmake -S "$here" -B "$build" "${options[@]}" > "$build/configure.log" 2>&1 \
  || { cat "$build/configure.log"; exit 1; }
if ((${#targets[@]})); then
  cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
else
  cmake --build "$build" -j "$(nproc)"
fi
