#!/usr/bin/env bash
# Walls of solid particles (pair_coeff ... solid): start-up of plane Poiseuille and plane Couette
# flow of an Oldroyd-B fluid against the closed forms of Howto_sdpd_ve §6.8-6.9 (closed_forms.py),
# then the Poiseuille centre-line error at N = 10, 20, 40 rows across the channel.
#   ./run.sh [extra lmp -var options, e.g. -var hfac 2.0]
#   LMP=path/to/lmp  OUT=output directory (default: here)  N=rows for the two main runs (20)
#   LOOP="10 20 40" (the resolution loop; LOOP= skips it)  DTAU=0.005 (its timestep limit, in tau)
#   CHECK=1 also runs closed_forms.py --check
# Writes centreline.dat, profile.dat, couette.dat, couette_profile.dat, poiseuille.png,
# couette.png, centreline_N*.dat, profile_N*.dat, resolution.png. Exit status 1 if a comparison
# exceeds compare.py's tolerance (the runs go on).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
n=${N:-20}
loop=${LOOP-10 20 40}
py=/usr/bin/python3
status=0
mkdir -p "$out" && cd "$out"
run() { local input=$1; shift; nice "$lmp" -in "$here/$input" -log none -screen none "$@"; }
if [ "${CHECK:-0}" = 1 ]; then
  $py "$here/closed_forms.py" --check || status=1
fi

run in.poiseuille -var N "$n" "$@"
$py "$here/compare.py" poiseuille centreline.dat --profile profile.dat --plot poiseuille.png || status=1
run in.couette -var N "$n" "$@"
$py "$here/compare.py" couette couette.dat --profile couette_profile.dat --plot couette.png || status=1

# the resolution loop at one timestep for every N (dt = 0.005 tau: the viscous limit at N = 40),
# so that the table measures the spatial error: at N <= 20 the default tau/50 adds a step error
files=()
for k in $loop; do
  run in.poiseuille -var N "$k" -var dtau "${DTAU:-0.005}" -var series "centreline_N$k.dat" \
    -var profile "profile_N$k.dat" "$@"
  files+=("centreline_N$k.dat")
done
if [ ${#files[@]} -gt 0 ]; then
  $py "$here/compare.py" resolution "${files[@]}" --plot resolution.png
fi
exit $status
