#!/usr/bin/env bash
# Passive microrheology to the precision that G' by GSER needs below omega tau = 0.5 (Howto_sdpd_ve
# section 15): independent realisations (seeds) of a Brownian sphere in Oldroyd-B (in.brownian:
# 8 across, a = 2 dr, eta_s = 0.05, eta_p = 0.3, tau = 6, tensor noise, Np = 10^4), each reduced to
# its MSD table (msd_seed<S>.txt, kept), then G', G'' from the mean MSD with errors from the spread
# between realisations (the jackknife over seeds):
#   ./run_gser_ensemble.sh                 (LMP=path/to/lmp, OUT=dir, TSEG = time units per
#                                           realisation, SEEDS = "s1 s2 ...", KEEP=yes keeps the
#                                           raw runs, NP = dumbbells per particle (10^4),
#                                           TDISORDER = time units of disordering
#                                           first, 0: start on the lattice)
# The solvent is thinner than run_brownian.sh's (eta_s = 0.05 against 0.1): G' at low frequency is
# the intercept of the MSD's long-time line, whose share of the MSD where the line is reached grows
# with eta_p/eta_s, and the time step doubles. Each run first leaves the lattice (TDISORDER = 20
# time units Newtonian at thermal Mach number 0.15): at the polymer fluid's small kB T the fluid
# disorders only over thousands of time units, and the drags depend on its structure (Howto
# section 15, where the measured G' and G'' are: at 8 across G' is not within 10% of Oldroyd-B
# below omega tau = 0.5 with the drags of either structure). First the steady pulls that give the
# drags (noise off, a minute); then each realisation of TSEG = 5000 time units, about 5 minutes
# on one core. A realisation whose table is already there is skipped, so the ensemble grows over
# several invocations (and machines: the tables are small and independent). gser_ensemble.txt and
# gser_ensemble_summary.txt are rewritten from all tables present at the end.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools/rheology
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
tseg=${TSEG:-5000}
seeds=${SEEDS:-$(seq 60000 2 60012) $(seq 70000 2 70012)}
n=8 eta=0.05 etap=0.3 tau=6 np=${NP:-10000}
g=$(awk "BEGIN {print $etap / $tau}")
tdisorder=${TDISORDER:-20}
common=(-var N $n -var aL 0.21 -var dtfac 0.5 -var eta $eta -var tdisorder "$tdisorder" -log none -screen none)
mkdir -p "$out" && cd "$out"
# the drags, from steady pulls (F = +-0.002, linear, noise off): the solvent alone, and the
# polymer. With TDISORDER=0 one pull each on the lattice, the polymer's with tau = 0.1. Otherwise
# from 4 states of the fluid as the realisations sample it (tdisorder, then 36 time units at the
# fluid's own kB T) with +-F (the fluid at rest still flows a little), the mean of the 8: the
# solvent at the same kB T (thermal Mach number sqrt(G/(rho Np))/cs), the polymer by the creep's
# steady velocity at tau = 6 itself (from t = 24): in a disordered fluid a pull at tau = 0.1,
# G = 3 (G above cs^2) gives another, 13% higher mobility
mobility() { /usr/bin/python3 "$tools/brownian.py" "$1" --skip "$2" --mobility-only; }
mean_mobility() {    # mean_mobility NAME SKIP ARGS...
  local name=$1 skip=$2 state f
  shift 2
  for state in 1 2 3 4; do
    for f in 0.002 -0.002; do
      [[ -s ${name}_${state}_$f.dat ]] || nice "$lmp" -in "$here/in.brownian" "${common[@]}" \
        -var out "${name}_${state}_$f.dat" -var quench yes -var tequil 36 -var F $f \
        -var seed $((100 + state)) "$@"
      mobility "${name}_${state}_$f.dat" "$skip"
    done
  done | awk '{s += $1; n++} END {printf "%.6g\n", s / n}'
}
if [[ $tdisorder == 0 ]]; then
  [[ -s pull_solvent.dat ]] || nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var out pull_solvent.dat \
    -var noise no -var F 0.002 -var trun 6
  [[ -s pull_polymer.dat ]] || nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var out pull_polymer.dat \
    -var noise no -var F 0.002 -var trun 6 -var tequil 0 -var model oldroydb \
    -var G "$(awk "BEGIN {print $etap / 0.1}")" -var tau 0.1
  mu=$(mobility pull_solvent.dat 4)
  mu0=$(mobility pull_polymer.dat 4)
else
  mu=$(mean_mobility pull_solvent 4 -var trun 6 \
    -var mach "$(awk "BEGIN {print sqrt($g / $np) / (2 * $eta * $n)}")")    # cs = 2 eta/(rho h), h = 1/n
  mu0=$(mean_mobility creep_polymer 24 -var trun 36 -var model oldroydb \
    -var G "$g" -var tau $tau -var Np $np)
fi
for seed in $seeds; do
  table=msd_seed$seed.txt
  [[ -s $table ]] && continue
  raw=brownian_ob_seed$seed.dat
  if [[ ! -s $raw ]]; then
    # (a part file of this process's own: two invocations in one OUT may run the same seed)
    nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var out "$raw.part$$" -var trun "$tseg" \
      -var nout 10 -var tequil 12 -var model oldroydb -var G "$g" -var tau $tau -var Np $np \
      -var seed "$seed"
    mv "$raw.part$$" "$raw"
  fi
  # the first 4 tau after the 2 tau of equilibration are left out (the conformation starts at 1);
  # lags to 20 = 16 tau eta_s/eta0', the slowest relaxation time of the closed form
  /usr/bin/python3 "$tools/brownian.py" "$raw" --skip 24 --fit 10 20 --msd-out "$table.part$$" > /dev/null
  mv "$table.part$$" "$table"
  [[ ${KEEP:-no} == yes ]] || rm -f "$raw"
done
# GSER from the lags up to 15 = 12 tau eta_s/eta0': the shortest window whose transform of the
# closed-form MSD is within 1% of Oldroyd-B for omega tau < 1 (shorter windows have less noise and
# more truncation error: at 12, 2%; at 10, 4.6%)
echo "mobility: solvent $mu, Oldroyd-B (steady) $mu0" | tee gser_ensemble_summary.txt
/usr/bin/python3 "$tools/brownian.py" --ensemble msd_seed*.txt --mobility "$mu" --eta-mobility $eta \
  --mobility0 "$mu0" --max-lag 15 --gser gser_ensemble.txt | tee -a gser_ensemble_summary.txt
