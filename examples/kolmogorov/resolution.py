#!/usr/bin/python3
"""Error of Newtonian Kolmogorov flow against resolution (Howto_sdpd_ve §6.4 with N_p = 0, §8).

Runs in.kolmogorov with G = 0 (Newtonian), eta = 0.1, cs = 1, v0 = 0.01 (the parameters of the
reference of Howto_sdpd_ve §8 and of the ctest), from the closed-form profile for `--viscous`
viscous times 1/(nu k^2), for several resolutions, h/dr and solvent equations of state, and prints
the steady amplitude ratio v0_measured / (rho g0 / (eta k^2)) with the lattice-sum prediction 1/p
(compare.lattice_factors) as a markdown table.
  resolution.py [--lmp build/lmp] [--quick] [--viscous 2] [--out table.md]
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import compare  # noqa: E402

CASES_2D = [(20, 1.0), (30, 1.0), (60, 1.0), (20, 1.5), (30, 1.5), (60, 1.5), (30, 2.0)]
CASES_3D = [(20, 1.5), (30, 1.5), (40, 1.5)]


def run(lmp, dim, n, hfac, eos, tend, workdir):
    series = os.path.join(workdir, f"res_{dim}d_{n}_{hfac}_{eos}.dat")
    cmd = ["nice", lmp, "-in", os.path.join(here, "in.kolmogorov"), "-log", "none", "-screen", "none",
           "-var", "dim", str(dim), "-var", "N", str(n), "-var", "Nz", "4", "-var", "hfac", str(hfac),
           "-var", "G", "0", "-var", "tau", "1", "-var", "nu", "0.1", "-var", "v0", "0.01",
           "-var", "zeta", "0.0", "-var", "eos", eos, "-var", "start", "steady",
           "-var", "tend", f"{tend:.6g}", "-var", "series", series,
           "-var", "profile", os.path.join(workdir, "profile.dat")]
    subprocess.run(cmd, check=True, cwd=workdir)
    _, d = compare.read_series(series)
    return d[-1, 1] / 0.01


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(here, "..", "..", "build", "lmp"))
    ap.add_argument("--viscous", type=float, default=2.0, help="run length in viscous times")
    ap.add_argument("--quick", action="store_true", help="2D only")
    ap.add_argument("--out", help="also write the table to this file")
    args = ap.parse_args()
    tend = args.viscous / (0.1 * (2 * np.pi) ** 2)
    rows = []
    cases = [(2, n, hf) for n, hf in CASES_2D] + ([] if args.quick else [(3, n, hf) for n, hf in CASES_3D])
    with tempfile.TemporaryDirectory() as wd:
        for dim, n, hfac in cases:
            ideal = run(args.lmp, dim, n, hfac, "ideal", tend, wd)
            tait = run(args.lmp, dim, n, hfac, "tait", tend, wd)
            q, p = compare.lattice_factors(n, hfac, dim)
            rows.append(f"| {dim}D | {n} | {hfac} | {ideal:.4f} | {tait:.4f} | {1 / p:.4f} |")
            print(rows[-1], flush=True)
    table = [f"Newtonian Kolmogorov flow, eta = 0.1, cs = 1, v0 = 0.01, run {args.viscous:g} viscous "
             f"times from the closed-form profile; v0 measured / (rho g0 / (eta k^2)):", "",
             "| D | particles across | h/dr | ideal gas (P = cs^2 rho) | Tait (P = 0 at rho = 1) "
             "| lattice sums 1/p |", "|---|---|---|---|---|---|"] + rows
    print("\n".join(table))
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(table) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
