#!/usr/bin/env bash
# Planted-bug check: puts each one-line bug below into a copy of the package, rebuilds, runs the
# tests that are meant to catch it, and reports whether they failed (they must). The list is the
# one of the reliability review: every physics term must be covered by a test that fails without
# it. Run after tools/build.sh (reuses its LAMMPS source and ccache); about 2 minutes per bug.
#   tools/mutation-check.sh [NUMBER...]      scratch: $SDPD_VE_MUTATION_DIR (default /tmp/sdpd-ve-mutation)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
scratch=${SDPD_VE_MUTATION_DIR:-${TMPDIR:-/tmp}/sdpd-ve-mutation}
lammps=$(sed -n 's/^LAMMPS_SOURCE_DIR:[A-Z]*=//p' "$top/build/CMakeCache.txt" 2>/dev/null || true)
[[ -n $lammps ]] || { echo "mutation-check: build the package first (tools/build.sh)" >&2; exit 1; }

# number | file | sed expression (the bug) | ctest regex of the tests that must fail
bugs=(
  "1|src/sdpd_ve_friction.h|s/(d + 2.0) \* (zeta + (d - 2.0) \* eta \/ d)/zeta + (d + 2.0) * (d - 2.0) * eta \/ d/|test_flow"
  "2|src/sdpd_ve_friction.h|s/return {(d + 2.0) \* eta \/ d - zeta,/return {1.02 * ((d + 2.0) * eta \/ d - zeta),/|test_stress"
  "3|src/pair_sdpd_ve.cpp|s/const double f = pp.peterlin(trace, dimension);/const double f = 1.0;/|test_stress"
  "4|src/pair_sdpd_ve.cpp|s/s\[k\] += g \* (f \* c\[k\] - 1.0);/s[k] += g * f * c[k];/|test_stress"
  "5|src/sdpd_ve_friction.h|s/return {std::sqrt(4.0 \* fr.a), std::sqrt(4.0 \* /return {std::sqrt(4.16 * fr.a), std::sqrt(4.16 * /|test_fluctuations"
  "6|src/pair_sdpd_ve.cpp|s/const double g = -pp.n_polymers \* t \/ d;/const double g = pp.n_polymers * t \/ d;/|test_stress"
  "7|src/sdpd_ve_wall.h|s/      x\[c\]\[l\] = xi ? xi\[l\]\[c\] : 0.0;/      x[c][l] = 0.0;/|test_noise|test_colloid"
  "8|src/sdpd_ve_wall.h|s/(q0 \* x\[0\]\[l\] + q1 \* x\[1\]\[l\] + q2 \* x\[2\]\[l\])/x[k][l]/|test_noise|test_determinism_np1"
  "9|src/sdpd_ve_box.h|s/  domain->pbc();/  \/\/ domain->pbc();/|test_thermal"
  "10|src/fix_rigid_small_le.cpp|s/  flip_body_images();/  \/\/ flip_body_images();/|test_colloid"
  "11|src/pair_sdpd_ve.cpp|s/g_rel\[c\] -= accel_state\[i\]\[3 + c\];/g_rel[c] += accel_state[i][3 + c];/|test_walls"
  "12|src/pair_sdpd_ve.cpp|s/ + wall_slip\[wall\]\[c\];/;/|test_walls"
  "13|src/sdpd_ve_conformation_noise_lanes.h|s/      gamma\[l\] = dd \* v;/      gamma[l] = 1.1 * dd * v;/|test_noise|test_fluctuations"
)
describe=(
  "" "friction b without the (D+2) factor on zeta" "friction a x 1.02 (the noise follows)"
  "FENE-P Peterlin factor 1 in the pair force" "the -1 of f c - 1 dropped (an extra pressure)"
  "pair noise variance x 1.04" "polymer stress sign flipped"
  "the wall mirror's noise left out" "mirror noise not projected (basis-dependent)"
  "box flip without wrapping the atoms first" "bodies' image flags not relabelled at a flip"
  "the wall's acceleration with the wrong sign"
  "wall_polymer mirror: kappa keeps the mirror velocity"
  "tensor noise lanes: the chi-squared variates x 1.1"
)
selected=("$@")

mkdir -p "$scratch"
copy=$scratch/src-copy build=$scratch/build
rm -rf "$copy" && mkdir -p "$copy"
git -C "$top" archive HEAD | tar -x -C "$copy"
export CCACHE_BASEDIR=$copy
if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S "$copy" -B "$build" -G Ninja -D LAMMPS_SOURCE_DIR="$lammps" >/dev/null
fi
cmake --build "$build" -j"$(nproc)" >/dev/null

status=0
printf '%-3s %-48s %-28s %s\n' "#" "bug" "tests" "result"
for entry in "${bugs[@]}"; do
  IFS='|' read -r num file expr tests more <<<"$entry"
  [[ -n $more ]] && tests="$tests|$more"
  if (( ${#selected[@]} )) && [[ ! " ${selected[*]} " == *" $num "* ]]; then continue; fi
  cp "$copy/$file" "$scratch/original"
  sed -i "$expr" "$copy/$file"
  if cmp -s "$copy/$file" "$scratch/original"; then
    printf '%-3s %-48s %-28s %s\n' "$num" "${describe[$num]}" "$tests" "PATTERN NOT FOUND (update this script)"
    status=1
    continue
  fi
  result="caught"
  if ! cmake --build "$build" -j"$(nproc)" >"$scratch/build-$num.log" 2>&1; then
    result="does not build"
    status=1
  elif ctest --test-dir "$build" -R "^($tests)" >"$scratch/ctest-$num.log" 2>&1; then
    result="NOT CAUGHT"
    status=1
  fi
  cp "$scratch/original" "$copy/$file"
  printf '%-3s %-48s %-28s %s\n' "$num" "${describe[$num]}" "$tests" "$result"
done
cmake --build "$build" -j"$(nproc)" >/dev/null
exit $status
