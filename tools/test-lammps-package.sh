#!/usr/bin/env bash
# Check the second way of building sdpd-ve: as the package SDPD-VE inside a LAMMPS tree, built by
# LAMMPS' own CMake. Copies the pinned LAMMPS source (tools/fetch-lammps.sh's cache) into a
# scratch folder, installs the package with tools/install-into-lammps.sh (twice: the second run
# must change nothing), configures LAMMPS' cmake/ with -D PKG_SDPD-VE=on -D BUILD_MPI=on (no other
# package: the styles need none), builds lmp, checks that lmp -h lists SDPD-VE among the installed
# packages and sdpd/ve among the atom styles, and runs a 10-step input.
#   tools/test-lammps-package.sh [extra cmake -D options]
#   $SDPD_VE_PKG_BUILD  scratch folder (default ${TMPDIR:-/tmp}/sdpd-ve-pkg): lammps/ (the copy),
#                       build/, run/, run-yaml/; emptied first
#   $SDPD_VE_PKG_JOBS   parallel build jobs (default: nproc)
#   $SDPD_VE_PKG_MAKE=1 then also the traditional make build in the same copy: make yes-sdpd-ve,
#                       make mpi, the same checks of lmp_mpi, then make no-sdpd-ve must leave
#                       src/ and src/Makefile.package* as before
#   $SDPD_VE_PKG_YAML   which checks run: 0 (default) the ones above; 1 LAMMPS' own force-style
#                       tests alone; both: the ones above, then those tests in the same build.
#                       The tests: unittest/lammps-yaml/*.yaml (README.md there) copied into the
#                       copy's unittest/force-styles/tests/, LAMMPS configured with
#                       -D ENABLE_TESTING=on and googletest from a tarball of Debian's
#                       /usr/src/googletest made in the scratch folder (GTEST_URL=file://...,
#                       nothing is downloaded: the configure log is checked), the targets
#                       test_pair_style and test_fix_timestep built, and each YAML run through
#                       its harness in run-yaml/; every test must pass, and PairStyle.plain and
#                       PairStyle.extract (FixTimestep.plain) must have run, not been skipped.
#                       test_fix_timestep is patched first (unittest/lammps-yaml/README.md)
#   SDPD_VE_PKG_YAML=1 tools/test-lammps-package.sh     # the YAML tests alone
# Uses ccache where present (paths hashed relative to the scratch folder).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
scratch=${SDPD_VE_PKG_BUILD:-${TMPDIR:-/tmp}/sdpd-ve-pkg}
jobs=${SDPD_VE_PKG_JOBS:-$(nproc)}
say() { echo "test-lammps-package: $*"; }
fail() { echo "test-lammps-package: FAILED: $*" >&2; exit 1; }
yaml=${SDPD_VE_PKG_YAML:-0}
[[ $yaml == 0 || $yaml == 1 || $yaml == both ]] || fail "SDPD_VE_PKG_YAML must be 0, 1 or both (got $yaml)"
yaml_dir=$top/unittest/lammps-yaml

"$top/tools/setup.sh"
pinned=$("$top/tools/fetch-lammps.sh" "${SDPD_VE_CACHE_DIR:-$HOME/.cache/sdpd-ve}")
mkdir -p "$scratch"
scratch=$(cd "$scratch" && pwd -P)
[[ $scratch != "$(cd "$pinned" && pwd -P)"* ]] || fail "the scratch folder may not be inside $pinned"
lmp=$scratch/lammps build=$scratch/build run=$scratch/run run_yaml=$scratch/run-yaml
rm -rf "$lmp" "$build" "$run" "$run_yaml"

say "copying $pinned to $lmp"
cp -a "$pinned" "$lmp"
rm -f "$lmp/.sdpd-ve-verified"   # the copy is not the pinned source
"$top/tools/install-into-lammps.sh" "$lmp"
second=$("$top/tools/install-into-lammps.sh" "$lmp")
echo "$second"
[[ $second == *"nothing to change"* ]] || fail "a second install-into-lammps.sh changed the tree"

cmake_args=(-D CMAKE_BUILD_TYPE=Release -D BUILD_MPI=on -D PKG_SDPD-VE=on
            -D WITH_JPEG=off -D WITH_PNG=off -D WITH_FFMPEG=off)
targets=()
[[ $yaml == 1 ]] || targets+=(lmp)
if [[ $yaml != 0 ]]; then
  # LAMMPS' force-style test harness: our YAML files, input template and data files go where
  # its CMake looks for them (and where TEST_INPUT_FOLDER points the harness)
  tests=$lmp/unittest/force-styles/tests
  for f in "$yaml_dir"/*.yaml "$yaml_dir"/in.* "$yaml_dir"/data.*; do   # not the patch
    [[ ! -e $tests/$(basename "$f") ]] || fail "$tests already has a file $(basename "$f")"
    cp "$f" "$tests/"
  done
  # the one change to the harness (README.md there): test_fix_timestep of LAMMPS 4Feb2025 sets up
  # a fixed molecular force field (MOLECULE, bonds and angles), which atom style sdpd/ve cannot
  # hold; the patch lets a YAML file name its own pair style instead, skip the r-RESPA variant
  # of the run by skip_tests respa, and writes round-off global values of a fix as 0
  patch -s -d "$lmp" -p1 < "$yaml_dir/test_fix_timestep.patch" \
    || fail "unittest/lammps-yaml/test_fix_timestep.patch does not apply to $lmp"
  # googletest: Debian's sources as the tarball that LAMMPS' unittest CMake unpacks
  [[ -f /usr/src/googletest/CMakeLists.txt ]] \
    || fail "no /usr/src/googletest (Debian package googletest, tools/debian-packages.txt)"
  gtest_tar=$scratch/googletest-debian.tar.gz
  tar -C /usr/src --sort=name --mtime=@0 --owner=0 --group=0 --numeric-owner -cf - googletest \
    | gzip -n > "$gtest_tar"
  cmake_args+=(-D ENABLE_TESTING=on -D "GTEST_URL=file://$gtest_tar"
               -D "GTEST_MD5=$(md5sum < "$gtest_tar" | cut -d' ' -f1)")
  targets+=(test_pair_style test_fix_timestep)
fi
command -v ninja > /dev/null && cmake_args+=(-G Ninja)
if command -v ccache > /dev/null; then
  cmake_args+=(-D CMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$scratch
fi
say "configuring: cmake -S $lmp/cmake -B $build ${cmake_args[*]} $*"
cmake -S "$lmp/cmake" -B "$build" "${cmake_args[@]}" "$@" > "$scratch/configure.log" 2>&1 \
  || { tail -40 "$scratch/configure.log"; fail "cmake configure (log: $scratch/configure.log)"; }
grep -E "SDPD-VE|Enabled packages" "$scratch/configure.log" || true
if [[ $yaml != 0 ]]; then
  ! grep -E "Downloading [a-z]+://|Trying fallback" "$scratch/configure.log" | grep -v "Downloading file://" \
    || fail "the configure step downloaded something (log: $scratch/configure.log)"
  grep -q "Found YAML" "$scratch/configure.log" \
    || fail "libyaml not found (Debian: libyaml-dev); LAMMPS would download it (log: $scratch/configure.log)"
fi
start=$(date +%s)
cmake --build "$build" -j"$jobs" --target "${targets[@]}" > "$scratch/build.log" 2>&1 \
  || { tail -40 "$scratch/build.log"; fail "build (log: $scratch/build.log)"; }
say "built ${targets[*]} in $build in $(( $(date +%s) - start )) s"

# check_lmp LMP: lmp -h lists SDPD-VE among the installed packages and sdpd/ve among the atom
# styles; and 10 steps of a 2D 10x10 lattice of the shear fluid finish, its coefficients read by
# name from sdpd_ve.fluids (found in LAMMPS' potentials/, the folder the package looks in last)
check_lmp() {
  local exe=$1 help pkgs atoms launch
  help=$("$exe" -h)
  pkgs=$(awk '/^Installed packages:/ { on = 1; next } on && /^List of individual style/ { exit } on' <<< "$help")
  atoms=$(awk '/^\* Atom styles:/ { on = 1; next } on && /^\* / { exit } on' <<< "$help")
  echo "$(basename "$exe") -h, Installed packages:$(tr -s ' \n' ' ' <<< "$pkgs")"
  echo "$(basename "$exe") -h, Atom styles:$(tr -s ' \n' ' ' <<< "$atoms")"
  grep -qw -- SDPD-VE <<< "$pkgs" || fail "$exe -h does not list SDPD-VE among the installed packages"
  grep -qw -- sdpd/ve <<< "$atoms" || fail "$exe -h does not list sdpd/ve among the atom styles"
  rm -rf "$run"; mkdir -p "$run"
  cat > "$run/in.package" <<'IN'
units       lj
dimension   2
atom_style  sdpd/ve
atom_modify map array
comm_modify vel yes
lattice     sq 100.0
region      box block 0 1 0 1 -0.05 0.05 units box
create_box  1 box
create_atoms 1 box
mass        1 0.01
pair_style  sdpd/ve temperature 1.0e-5
pair_coeff  * * 0.1 file sdpd_ve.fluids shear
neighbor    0.03 bin
velocity    all ramp vx 0.0 0.1 y 0.0 1.0 units box
fix         integrate all sdpd/ve
fix         plane all enforce2d
timestep    0.001
thermo      5
run         10
IN
  launch=(mpirun -np 2)
  if mpirun --version 2>/dev/null | grep -q "Open MPI"; then
    launch+=(--oversubscribe)
    (( $(id -u) != 0 )) || launch+=(--allow-run-as-root)
  fi
  (cd "$run" && env -u LAMMPS_POTENTIALS "${launch[@]}" "$exe" -in in.package -log log.package \
     -screen none) || { tail -20 "$run/log.package" 2>/dev/null; fail "the 10-step run of $exe"; }
  grep -q "^Loop time of .* for 10 steps with 100 atoms" "$run/log.package" \
    || { tail -20 "$run/log.package"; fail "the 10-step run of $exe did not finish"; }
  grep -A3 "^ *Step" "$run/log.package"
}

# run_yaml_tests: each YAML of unittest/lammps-yaml through LAMMPS' harness (test_pair_style for
# *-pair-*.yaml, test_fix_timestep for fix-timestep-*.yaml), one process, in run-yaml/ (where the
# harness writes its restart and data files); its log in run-yaml/NAME.log. Fails unless every
# test passes and the harness's main tests ran (a missing prerequisite style makes GoogleTest
# skip them, which would count as passed)
run_yaml_tests() {
  local f name exe log passed skipped t start=$(date +%s) count=0
  local -a must
  mkdir -p "$run_yaml"
  for f in "$yaml_dir"/*.yaml; do
    name=$(basename "$f")
    case $name in
      *-pair-*.yaml) exe=$build/test_pair_style must=(PairStyle.plain PairStyle.extract) ;;
      fix-timestep-*.yaml) exe=$build/test_fix_timestep must=(FixTimestep.plain) ;;
      *) fail "$name: neither a *-pair-*.yaml nor a fix-timestep-*.yaml test" ;;
    esac
    log=$run_yaml/${name%.yaml}.log
    (cd "$run_yaml" && env -u LAMMPS_POTENTIALS "$exe" "$tests/$name") > "$log" 2>&1 \
      || { tail -60 "$log"; fail "$(basename "$exe") $name (log: $log)"; }
    for t in "${must[@]}"; do
      grep -q "^\[       OK \] $t " "$log" || { tail -40 "$log"; fail "$name: $t did not run (log: $log)"; }
    done
    passed=$(sed -n 's/^\[       OK \] \([^ ]*\) .*/\1/p' "$log" | paste -sd ' ' -)
    skipped=$(sed -n 's/^\[  SKIPPED \] [^.]*\.\([^ ]*\) (.*/\1/p' "$log" | paste -sd ' ' -)
    say "$(basename "$exe") $name: passed $passed; skipped ${skipped:-none}"
    count=$((count + 1))
  done
  (( count > 0 )) || fail "no YAML files in $yaml_dir"
  say "OK: $count YAML files passed LAMMPS' force-style harness in $(( $(date +%s) - start )) s" \
      "(logs: $run_yaml; in $build, ctest -R sdpd_ve runs them too)"
}

if [[ $yaml != 1 ]]; then
  check_lmp "$build/lmp"
  say "OK: SDPD-VE built as a LAMMPS package by LAMMPS' CMake ($build/lmp); the 10-step run finished (2 MPI ranks)"
fi
[[ $yaml == 0 ]] || run_yaml_tests

[[ ${SDPD_VE_PKG_MAKE:-0} == 1 ]] || exit 0
src=$lmp/src
for f in Makefile.package Makefile.package.settings; do   # as make yes-... creates them
  [[ -e $src/$f ]] || cp "$src/$f.empty" "$src/$f"
done
snapshot() { (cd "$src" && ls -1 *.cpp *.h && cat Makefile.package Makefile.package.settings) | md5sum; }
before=$(snapshot)
make -C "$src" yes-sdpd-ve
start=$(date +%s)
make -C "$src" -j"$jobs" mpi > "$scratch/make.log" 2>&1 \
  || { tail -40 "$scratch/make.log"; fail "make mpi (log: $scratch/make.log)"; }
say "built $src/lmp_mpi with make in $(( $(date +%s) - start )) s"
grep -m1 -E "^mpicxx .*pair_sdpd_ve.cpp" "$scratch/make.log" || true
grep -qE "^mpicxx .*-fopenmp-simd.*-DSDPD_VE_POTENTIALS_DIR.*-I[^ ]*eigen3.*pair_sdpd_ve.cpp" "$scratch/make.log" \
  || fail "make mpi did not compile pair_sdpd_ve.cpp with the package's settings"
check_lmp "$src/lmp_mpi"
make -C "$src" no-sdpd-ve
make -C "$src" clean-all > /dev/null
rm -f "$src/lmp_mpi" "$src"/liblammps*
[[ $(snapshot) == "$before" ]] || fail "make no-sdpd-ve did not restore src/ and src/Makefile.package*"
say "OK: SDPD-VE built with make yes-sdpd-ve / make mpi ($src/lmp_mpi); make no-sdpd-ve restored src/"
