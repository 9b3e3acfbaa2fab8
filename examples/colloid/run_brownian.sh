#!/usr/bin/env bash
# A Brownian sphere (examples/colloid/in.brownian, 3D, 8 particles across, a = 1.97 dr): its
# mobility in this box (steady pulls, noise off), equipartition, diffusion and the Einstein
# relation in the Newtonian solvent; its MSD in an Oldroyd-B fluid (passive microrheology) and
# its creep and recoil under a step force (active microrheology), against the closed forms of
# Howto_sdpd_ve sections 6.11 and 6.12. Writes brownian.txt, brownian_ob.txt, creep.txt, fdt.txt, the
# MSD tables and fig_brownian.png/.pdf; gser.txt (G', G'' by GSER) for examples/microrheology.
#   ./run_brownian.sh          (LMP=path/to/lmp, OUT=dir; TN, TOB = run lengths in time units;
#                               N = particles across, default 8)
# About 25 minutes on one core at the defaults (TN = 2000, TOB = 3000); N = 12 (a = 2.5 dr, the
# MSD within 6% of its closed form, see README.md) with TOB = 2000: about 75.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools/rheology
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
tn=${TN:-2000}
tob=${TOB:-3000}
mkdir -p "$out" && cd "$out"
common=(-var N "${N:-8}" -var aL 0.21 -var dtfac 0.5 -log none -screen none)
run() {    # run OUTFILE ARGS...: skip what is already there
  local file=$1
  shift
  [[ -s $file ]] || nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var out "$file" "$@"
}
# Oldroyd-B of the passive and active runs: eta_s = 0.1, eta_p = 0.3, tau = 6 (G = 0.05)
eta=0.1 etap=0.3 tau=6
# 1. steady pulls (noise off, F = 0.002: linear): the solvent alone, and the polymer with tau = 0.1
run pull_solvent.dat -var noise no -var F 0.002 -var trun 6
run pull_polymer.dat -var noise no -var F 0.002 -var trun 6 -var tequil 0 -var model oldroydb \
  -var G "$(awk "BEGIN {print $etap / 0.1}")" -var tau 0.1
mobility() { /usr/bin/python3 "$tools/brownian.py" "$1" --skip 4 --mobility-only; }
mu=$(mobility pull_solvent.dat)
mu0=$(mobility pull_polymer.dat)
echo "mobility: solvent $mu, Oldroyd-B (steady) $mu0" | tee mobility.txt
# 2. the Brownian sphere in the Newtonian solvent
run brownian_newtonian.dat -var trun "$tn" -var nout 2
/usr/bin/python3 "$tools/brownian.py" brownian_newtonian.dat --fit 1 3 --mobility "$mu" \
  --msd-out msd_newtonian.txt | tee brownian.txt
# 3. the Brownian sphere in Oldroyd-B (tensor conformation noise, Np = 10000: the thermal velocity
#    gradient over a particle times tau, tau sqrt(G/(rho Np))/h, is then 0.1; at Np = 100 it is 1)
run brownian_oldroydb.dat -var trun "$tob" -var nout 10 -var tequil 12 -var model oldroydb \
  -var G "$(awk "BEGIN {print $etap / $tau}")" -var tau $tau -var Np 10000
/usr/bin/python3 "$tools/brownian.py" brownian_oldroydb.dat --fit 15 30 --mobility "$mu" \
  --eta-mobility $eta --mobility0 "$mu0" --msd-out msd_oldroydb.txt --gser gser.txt | tee brownian_ob.txt
# 4. creep for 2 tau and recoil for 2 tau (noise off)
run creep.dat -var noise no -var F 0.002 -var trun $((4 * tau)) -var trelease $((2 * tau)) \
  -var tequil 0 -var model oldroydb -var G "$(awk "BEGIN {print $etap / $tau}")" -var tau $tau
/usr/bin/python3 "$tools/brownian.py" creep.dat --mobility "$mu" --eta-mobility $eta \
  --mobility0 "$mu0" | tee creep.txt
# 5. passive against active: the MSD of 3. against the creep of 4. (fluctuation-dissipation)
/usr/bin/python3 "$tools/brownian.py" brownian_oldroydb.dat --fdt creep.dat | sed -n '1,/^<M V/p' | sed '$d' | tee fdt.txt
/usr/bin/python3 "$here/plot_brownian.py" --out fig_brownian
