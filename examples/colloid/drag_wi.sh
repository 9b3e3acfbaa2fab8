#!/usr/bin/env bash
# Active microrheology at finite Weissenberg number: the steady drag on the sphere of
# in.brownian pulled through Oldroyd-B (eta_s = 0.1, eta_p = 0.3, tau = 6; noise off) by forces
# F from the linear regime up, against the linear (small-F) drag: prints F, V, Wi = tau V / a_h
# (a_h = 1/(6 pi eta0' mu0), the hydrodynamic radius of the linear pull) and zeta/zeta_linear.
#   ./drag_wi.sh              (LMP=path/to/lmp, OUT=dir); about 2 minutes on one core
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
lmp=${LMP:-$here/../../build/lmp}
out=${OUT:-$PWD}
mkdir -p "$out" && cd "$out"
for F in 0.002 0.02 0.05 0.1 0.2; do
  [[ -s drag_F$F.dat ]] || nice "$lmp" -in "$here/in.brownian" -var N 8 -var aL 0.21 -var dtfac 0.5 \
    -var noise no -var model oldroydb -var G 0.05 -var tau 6 -var F $F -var trun 48 -var tequil 0 \
    -var nout 20 -var out drag_F$F.dat -log none -screen none
done
/usr/bin/python3 - <<'PY' | tee drag_wi.txt
import numpy as np
rows = []
for F in (0.002, 0.02, 0.05, 0.1, 0.2):
    d = np.loadtxt(f"drag_F{F}.dat")
    late = d[d[:, 0] >= 36.0]          # the last quarter: 6 tau after the start, e^-6 of the transient
    rows.append((F, late[:, 4].mean(), np.ptp(late[:, 4]) / late[:, 4].mean()))
F0, V0, _ = rows[0]
print("# F  V  Wi = tau V / (a = 0.246)  zeta/zeta_linear  (V spread over the last quarter / V)")
for F, V, spread in rows:
    print(f"{F:6.3f} {V:.6g} {6.0 * V / 0.246:.3f} {(F / V) / (F0 / V0):.4f} ({spread:.1e})")
PY
