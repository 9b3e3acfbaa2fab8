#!/usr/bin/env bash
# Set up (Debian packages, pinned LAMMPS source) and build LAMMPS with sdpd-ve compiled in.
#   tools/build.sh [extra cmake -D options]     build directory: $SDPD_VE_BUILD (default build/)
# Reuses the build directory and ccache, so a second call only rebuilds what changed.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SDPD_VE_BUILD:-$top/build}
"$top/tools/setup.sh"
# ccache: paths below the checkout are hashed relative to it, so another clone (CI) reuses them
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$top}
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S "$top" -B "$build" -G Ninja "$@"
elif (( $# )); then
  cmake -S "$top" -B "$build" "$@"
fi
cmake --build "$build" -j"$(nproc)"
echo "sdpd-ve: built $build/lmp"
