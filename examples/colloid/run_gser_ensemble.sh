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
#                                           first, 0: start on the lattice; TAGE = time units
#                                           of ageing before sampling, TDUMP = interval of the
#                                           sampled states)
# The solvent is thinner than run_brownian.sh's (eta_s = 0.05 against 0.1): G' at low frequency is
# the intercept of the MSD's long-time line, whose share of the MSD where the line is reached grows
# with eta_p/eta_s, and the time step doubles. Each run first leaves the lattice (TDISORDER = 20
# time units Newtonian at thermal Mach number 0.15: at the polymer fluid's small kB T the fluid
# disorders only over thousands of time units), then ages for TAGE = 1000 time units: the disordered
# structure anneals at the polymer fluid's kB T, and the sphere's response falls by 3.5% over the
# first ~700 (Howto_sdpd_ve section 15). Each realisation of TSEG = 5000 time units (about 8 minutes
# on one core, ageing and pulls included) writes its state every TDUMP = 1000; from each state a +-F
# pair of creep pulls (tau = 6, 36 time units) and of solvent pulls (the same kB T) give the
# response of the fluid that the passive sphere samples (response_seed<S>_<step>.txt, kept) and the
# drags (drags_seed<S>.txt: step, solvent mobility, polymer steady mobility). A realisation whose
# table is already there is skipped, so the ensemble grows over several invocations (and machines:
# the tables are small and independent). gser_ensemble.txt, gser_active.txt and
# gser_ensemble_summary.txt are rewritten from all tables present at the end: GSER from the mean MSD
# (passive), passive against active by fluctuation-dissipation (the mean MSD over the mean
# response), and GSER from the mean response (active: what the passive ensemble converges to). With
# TDISORDER=0 (on the lattice, ageing 12, no states) the drags come from one pull each on the
# lattice.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools/rheology
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
tseg=${TSEG:-5000}
seeds=${SEEDS:-$(seq 62000 2 62014) $(seq 62020 2 62036)}
n=8 eta=0.05 etap=0.3 tau=6 np=${NP:-10000}
g=$(awk "BEGIN {print $etap / $tau}")
tdisorder=${TDISORDER:-20}
# the disordered fluid ages (its structure anneals at the polymer fluid's kB T): sample after TAGE
[[ $tdisorder == 0 ]] && age0=12 dump0=0 || age0=1000 dump0=1000
tage=${TAGE:-$age0}
tdump=${TDUMP:-$dump0}
# (LAMMPS keeps the first -var of a name: tdisorder is given per run)
common=(-var N $n -var aL 0.21 -var dtfac 0.5 -var eta $eta -log none -screen none)
mkdir -p "$out" && cd "$out"
# the drags (F = +-0.002, linear, noise off). With TDISORDER=0 one pull each on the lattice, the
# polymer's with tau = 0.1. Otherwise from the states that the realisations sample (below).
if [[ $tdisorder == 0 ]]; then
  mobility() { /usr/bin/python3 "$tools/brownian.py" "$1" --skip "$2" --mobility-only; }
  [[ -s pull_solvent.dat ]] || nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var tdisorder 0 \
    -var out pull_solvent.dat -var noise no -var F 0.002 -var trun 6
  [[ -s pull_polymer.dat ]] || nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var tdisorder 0 \
    -var out pull_polymer.dat -var noise no -var F 0.002 -var trun 6 -var tequil 0 -var model oldroydb \
    -var G "$(awk "BEGIN {print $etap / 0.1}")" -var tau 0.1
  mu=$(mobility pull_solvent.dat 4)
  mu0=$(mobility pull_polymer.dat 4)
fi
polymer=(-var model oldroydb -var G "$g" -var tau $tau -var Np $np)
# the solvent alone at the same kB T (thermal Mach number sqrt(G/(rho Np))/cs, cs = 2 eta/(rho h))
solvent=(-var mach "$(awk "BEGIN {print sqrt($g / $np) / (2 * $eta * $n)}")")
# pulls PAIRNAME STATES STEP TRUN ARGS...: the +-F pair from one state (noise off, at rest)
pulls() {
  local name=$1 states=$2 step=$3 trun=$4 f
  shift 4
  for f in 0.002 -0.002; do
    [[ -s ${name}_$f.dat ]] || nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var tdisorder 0 \
      -var out "${name}_$f.dat" -var quench yes -var tequil 0.02 -var F $f -var trun "$trun" \
      -var nout 10 -var state "$states" -var statestep "$step" "$@"
  done
}
for seed in $seeds; do
  table=msd_seed$seed.txt
  [[ -s $table ]] && continue
  raw=brownian_ob_seed$seed.dat
  if [[ ! -s $raw ]]; then
    # (a part file of this process's own: two invocations in one OUT may run the same seed)
    nice "$lmp" -in "$here/in.brownian" "${common[@]}" -var tdisorder "$tdisorder" -var out "$raw.part$$" \
      -var trun "$tseg" -var nout 10 -var tequil "$tage" -var tdump "$tdump" "${polymer[@]}" \
      -var seed "$seed"
    [[ $tdump == 0 ]] || mv "$raw.part$$.states" "$raw.states"
    mv "$raw.part$$" "$raw"
  fi
  if [[ $tdisorder != 0 && $tdump != 0 ]]; then
    # the response of the states that this realisation sampled, and from it the drags: the
    # polymer's by the creep at tau itself (its steady velocity from t = 24; in a disordered
    # fluid the pull at tau = 0.1 used on the lattice, with G = 3 above cs^2, gives another,
    # 13% higher mobility), the solvent's by a Newtonian pull at the same kB T
    : > "drags_seed$seed.txt.part$$"
    for step in $(awk '/ITEM: TIMESTEP/ {getline; print}' "$raw.states"); do
      pulls "creep_seed${seed}_$step" "$raw.states" "$step" 36 "${polymer[@]}"
      pulls "solvent_seed${seed}_$step" "$raw.states" "$step" 6 "${solvent[@]}"
      mu0_state=$(/usr/bin/python3 "$tools/brownian.py" --response "creep_seed${seed}_${step}_0.002.dat" \
        "creep_seed${seed}_${step}_-0.002.dat" --skip 24 --msd-out "response_seed${seed}_$step.txt")
      mu_state=$(/usr/bin/python3 "$tools/brownian.py" --response "solvent_seed${seed}_${step}_0.002.dat" \
        "solvent_seed${seed}_${step}_-0.002.dat" --skip 4)
      echo "$step $mu_state $mu0_state" >> "drags_seed$seed.txt.part$$"
      [[ ${KEEP:-no} == yes ]] || rm -f {creep,solvent}_seed${seed}_${step}_{0.002,-0.002}.dat
    done
    mv "drags_seed$seed.txt.part$$" "drags_seed$seed.txt"
  fi
  # (the table last: a realisation with its table is complete)
  # lags to 20 = 16 tau eta_s/eta0', the slowest relaxation time of the closed form
  /usr/bin/python3 "$tools/brownian.py" "$raw" --skip 24 --fit 10 20 --msd-out "$table.part$$" > /dev/null
  mv "$table.part$$" "$table"
  [[ ${KEEP:-no} == yes ]] || rm -f "$raw" "$raw.states"
done
fdt=()
if [[ $tdisorder != 0 ]]; then
  compgen -G "drags_seed*.txt" > /dev/null ||
    { echo "run_gser_ensemble.sh: no drags_seed*.txt in $out (TDUMP=0 writes no states to pull from)" >&2; exit 1; }
  read -r mu mu0 < <(cat drags_seed*.txt | awk '{s += $2; s0 += $3; n++} END {printf "%.6g %.6g\n", s / n, s0 / n}')
  fdt=(--response-tables response_seed*.txt --fdt-lags 0.56 1.5 3 6 12 15)
fi
# GSER from the lags up to 15 = 12 tau eta_s/eta0': the shortest window whose transform of the
# closed-form MSD is within 1% of Oldroyd-B for omega tau < 1 (shorter windows have less noise and
# more truncation error: at 12, 2%; at 10, 4.6%)
echo "mobility: solvent $mu, Oldroyd-B (steady) $mu0" | tee gser_ensemble_summary.txt
/usr/bin/python3 "$tools/brownian.py" --ensemble msd_seed*.txt --mobility "$mu" --eta-mobility $eta \
  --mobility0 "$mu0" --max-lag 15 --gser gser_ensemble.txt "${fdt[@]}" | tee -a gser_ensemble_summary.txt
if [[ $tdisorder != 0 ]]; then
  # active GSER: the same analysis of the response of the sampled states (by fluctuation-
  # dissipation the passive ensemble's expectation, without its statistical error)
  echo "active: the response of $(ls response_seed*.txt | wc -l) sampled states" | tee -a gser_ensemble_summary.txt
  /usr/bin/python3 "$tools/brownian.py" --ensemble response_seed*.txt --mobility "$mu" --eta-mobility $eta \
    --mobility0 "$mu0" --max-lag 15 --gser gser_active.txt | tee -a gser_ensemble_summary.txt
fi
