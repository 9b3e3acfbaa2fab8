#!/usr/bin/env bash
# Passive microrheology to the precision that G' by GSER needs below omega tau = 0.5 (Howto_sdpd_ve
# section 15): independent realisations (seeds) of the Brownian sphere of run_brownian.sh in
# Oldroyd-B (8 across, a = 2 dr, eta_s = 0.1, eta_p = 0.3, tau = 6, tensor noise, Np = 10^4),
# each reduced to its MSD table (msd_seed<S>.txt, kept), then G', G'' from the mean MSD with
# errors from the spread between realisations (jackknife over seeds):
#   ./run_gser_ensemble.sh                 (LMP=path/to/lmp, OUT=dir, TSEG = time units per
#                                           realisation, SEEDS = "s1 s2 ...", KEEP=yes keeps the
#                                           raw runs)
# Each realisation of TSEG = 5000 takes about 6 minutes on one core; a realisation whose table is
# already there is skipped, so the ensemble grows over several invocations (and several machines:
# the tables are small and independent). gser_ensemble.txt and gser_ensemble_summary.txt are
# rewritten from all tables present at the end.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools/rheology
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
tseg=${TSEG:-5000}
seeds=${SEEDS:-$(seq 20000 2 20198)}
mkdir -p "$out" && cd "$out"
# the mobilities of run_brownian.sh (mobility.txt): the solvent alone and the steady Oldroyd-B
mu=${MU:-1.09565}
mu0=${MU0:-0.361826}
eta=0.1 etap=0.3 tau=6
for seed in $seeds; do
  table=msd_seed$seed.txt
  [[ -s $table ]] && continue
  raw=brownian_ob_seed$seed.dat
  if [[ ! -s $raw ]]; then
    nice "$lmp" -in "$here/in.brownian" -var N 8 -var aL 0.21 -var dtfac 0.5 -log none -screen none \
      -var out "$raw.part" -var trun "$tseg" -var nout 10 -var tequil 12 -var model oldroydb \
      -var G "$(awk "BEGIN {print $etap / $tau}")" -var tau $tau -var Np 10000 -var seed "$seed"
    mv "$raw.part" "$raw"
  fi
  # the first 4 tau after the 2 tau of equilibration are left out: the conformation starts at 1
  /usr/bin/python3 "$tools/brownian.py" "$raw" --skip 24 --fit 15 30 --msd-out "$table.part" > /dev/null
  mv "$table.part" "$table"
  [[ ${KEEP:-no} == yes ]] || rm -f "$raw"
done
/usr/bin/python3 "$tools/brownian.py" --ensemble msd_seed*.txt --mobility "$mu" --eta-mobility $eta \
  --mobility0 "$mu0" --gser gser_ensemble.txt | tee gser_ensemble_summary.txt
