#!/usr/bin/env bash
# The paper's Kolmogorov figures at its resolution (60 particles across; h = 1.5 dr, see README):
#   Figs. 4-6: steady v_x(y), c_xx(y), c_xy(y) at We = 0.04 (tau = 200), run from the closed form
#   Figs. 7-9: start-up from rest at tau = 0.02, 2, 200 (We = 4e-6, 4e-4, 4e-2)
#   ./run.sh [extra lmp -var options]        (LMP=path/to/lmp, OUT=output directory, N=60)
# About 6 minutes on one core of the development machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
n=${N:-60}
mkdir -p "$out" && cd "$out"
k() { nice "$lmp" -in "$here/in.kolmogorov" -log none -screen none -var N "$n" "$@"; }
k -var tau 200 -var start steady -var tend 25 -var series steady_tau200.dat \
  -var profile profile_tau200.dat "${@}"
/usr/bin/python3 "$here/compare.py" steady_tau200.dat --profile profile_tau200.dat \
  --plot fig4-6_steady_tau200.png
for case in "0.02 5 0.25 7" "2 20 0.02 8" "200 30 0.02 9"; do
  set -- $case "${@:1}"
  tau=$1 tend=$2 dtau=$3 fig=$4
  shift 4
  k -var tau "$tau" -var tend "$tend" -var dtau "$dtau" -var series "startup_tau$tau.dat" \
    -var profile "profile_startup_tau$tau.dat" "$@"
  /usr/bin/python3 "$here/compare.py" "startup_tau$tau.dat" --plot "fig${fig}_startup_tau$tau.png"
done
