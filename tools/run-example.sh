#!/usr/bin/env bash
# Set up, build, and run the default example: start-up of Kolmogorov flow of an Oldroyd-B fluid
# (reduced resolution), printing measured against analytic amplitudes (Howto_sdpd_ve §6.4).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SDPD_VE_BUILD:-$top/build}
"$top/tools/build.sh"
out=${SDPD_VE_EXAMPLE_OUT:-$build/example-kolmogorov}
mkdir -p "$out"
cd "$out"
"$build/lmp" -in "$top/examples/kolmogorov/in.kolmogorov" -var N 30 -var hfac 1.5 -var tau 2.0 -var tend 10.0 \
  -log log.kolmogorov -screen none
/usr/bin/python3 "$top/examples/kolmogorov/compare.py" startup.dat --plot startup.png
echo "sdpd-ve example: output and plot in $out"
