#!/usr/bin/env bash
# Steady shear sweep at the paper's parameters (Figs. 2-3): one LAMMPS run per Weissenberg number,
# then the comparison with Howto_sdpd_ve §6.1 and the plots.
#   ./run.sh [extra lmp -var options, e.g. -var hfac 1.5]      (LMP=path/to/lmp, OUT=dir)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
mkdir -p "$out" && cd "$out"
rm -f sweep.dat
for wi in 0.005 0.01 0.02 0.05 0.1 0.2 0.5; do
  nice "$lmp" -in "$here/in.shear" -var Wi $wi -log none -screen none "$@"
  tail -1 sweep.dat
done
/usr/bin/python3 "$here/compare.py" sweep.dat --plot fig
