#!/usr/bin/env bash
# G'(omega) and G''(omega) of an Oldroyd-B fluid (beta = eta_s / eta0 = 1/11) three ways:
# oscillatory shear (in.saos, 3D, a sweep of omega tau from 0.1 to 10), Green-Kubo at rest
# (in.greenkubo, 3D, tensor conformation noise) and passive microrheology of a Brownian sphere
# (examples/colloid/run_gser_ensemble.sh: GSER from the mean MSD of independent realisations), over
# the closed forms; then fig_moduli.png/.pdf.
#   ./run.sh            (LMP=path/to/lmp, OUT=dir, NSAOS=particles across for SAOS, TGK=tau of GK)
# About 25 minutes on one core at the defaults with the committed passive ensemble (FRESH=yes:
# about 2.5 hours more).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tools=$here/../../tools/rheology
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
nsaos=${NSAOS:-12}
tgk=${TGK:-4000}
mkdir -p "$out" && cd "$out"
for wt in 0.1 0.2 0.5 1 2 5 10; do
  [[ -s saos3d_wt$wt.dat ]] && continue
  nice "$lmp" -in "$here/in.saos" -var dim 3 -var N "$nsaos" -var wt $wt -var ncycle 2 \
    -var out saos3d_wt$wt.dat -log none -screen none
done
/usr/bin/python3 "$tools/saos.py" saos3d_wt*.dat --oldroyd-b 1 1 0.1 | tee saos3d.txt
# Green-Kubo: the same beta and G with tau = 0.25 (shorter runs in units of tau), Np = 100
if [[ ! -s gk_tensor.dat ]]; then
  nice "$lmp" -in "$here/in.greenkubo" -var model tensor -var N 8 -var Np 100 -var tau 0.25 \
    -var eta 0.025 -var trun "$tgk" -var tcorr 1.5 -log log.greenkubo -screen none
fi
/usr/bin/python3 "$tools/greenkubo.py" gk_tensor.dat --fit 0.075 0.75 --moduli --plot fig_gt.png | tee greenkubo.txt
# passive microrheology: GSER of a Brownian sphere in Oldroyd-B (8 across, a = 2 dr) from the mean
# MSD of independent realisations (../colloid/run_gser_ensemble.sh). By default the ensemble's
# result committed in ../colloid/gser_ensemble/gser_ensemble.txt (33 realisations); FRESH=yes runs
# the script's own realisations in passive/ (about 8 minutes each on one core, 17 by default)
if [[ ${FRESH:-no} == yes ]]; then
  mkdir -p passive
  OUT="$out/passive" LMP="$lmp" "$here/../colloid/run_gser_ensemble.sh"
  gser=passive/gser_ensemble.txt
else
  gser=$here/../colloid/gser_ensemble/gser_ensemble.txt
fi
/usr/bin/python3 "$here/plot.py" saos3d.txt greenkubo.txt --beta 0.0909090909 --tau-gk 0.25 \
  --gser "$gser" --out fig_moduli
