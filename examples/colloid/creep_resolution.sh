#!/usr/bin/env bash
# Active microrheology against resolution: the creep of a sphere (aL = 0.21 of the box) under a
# step force in Oldroyd-B (eta_s 0.1, eta_p 0.3, tau 6; noise off), at N = 8, 12, 16 particles
# across (a = 1.7, 2.5, 3.4 dr), each against the closed form with its own measured drags (the
# solvent's, and the polymer's from a steady pull at tau = 0.1), as run_brownian.sh does at N = 8.
# Writes creep_resolution.txt: the ratio measured / closed form at t = 1, 3, 6, 12, that of the
# recoil (how far the sphere comes back in the 2 tau after the release: the recoverable
# compliance) and the polymer's drag per unit viscosity relative to the solvent's.
#   ./creep_resolution.sh          (LMP=path/to/lmp, OUT=dir; NS="8 12 16")
# About 5 minutes on one core.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools/rheology
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
mkdir -p "$out" && cd "$out"
etap=0.3 tau=6
mobility() { /usr/bin/python3 "$tools/brownian.py" "$1" --skip 4 --mobility-only; }
{
  echo "# N  a/dr  c_p/c_s  creep/closed-form at t = 1, 3, 6, 12  recoil/closed-form"
  for n in ${NS:-8 12 16}; do
    run() {    # run OUTFILE ARGS...: skip what is already there
      local file=$1
      shift
      [[ -s $file ]] || nice "$lmp" -in "$here/in.brownian" -var N "$n" -var aL 0.21 \
        -var dtfac 0.5 -log none -screen none -var out "$file" "$@"
    }
    run pull_solvent_$n.dat -var noise no -var F 0.002 -var trun 6
    run pull_polymer_$n.dat -var noise no -var F 0.002 -var trun 6 -var tequil 0 \
      -var model oldroydb -var G "$(awk "BEGIN {print $etap / 0.1}")" -var tau 0.1
    run creep_$n.dat -var noise no -var F 0.002 -var trun $((4 * tau)) -var trelease $((2 * tau)) \
      -var tequil 0 -var model oldroydb -var G "$(awk "BEGIN {print $etap / $tau}")" -var tau $tau
    /usr/bin/python3 "$tools/brownian.py" "creep_$n.dat" --mobility "$(mobility pull_solvent_$n.dat)" \
      --eta-mobility 0.1 --mobility0 "$(mobility pull_polymer_$n.dat)" |
      awk -v n="$n" '
        /c_p\/c_s/ {for (k = 1; k <= NF; k++) if ($k == "c_p/c_s") cp = $(k + 2); sub(":", "", cp)}
        /^ *[0-9.]+ [0-9.e+-]+ [0-9.e+-]+ [0-9.]+$/ {t[++m] = $1; r[m] = $4}
        /^recoil/ {recoil = $NF}
        END {
          printf "%3d  %.2f  %.3f ", n, 0.21 * n, cp
          split("1 3 6 12", want, " ")
          for (w = 1; w <= 4; w++) {best = 0; for (k = 1; k <= m; k++) if (best == 0 || (t[k] - want[w])^2 < (t[best] - want[w])^2) best = k; printf " %.4f", r[best]}
          printf "  %.4f\n", recoil
        }'
  done
} | tee creep_resolution.txt
