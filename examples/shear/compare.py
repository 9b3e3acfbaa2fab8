#!/usr/bin/python3
"""Compare a steady-shear sweep (in.shear, run.sh) with Howto_sdpd_ve §6.1; plot Figs. 2-3.

Steady simple shear of an Oldroyd-B fluid at Wi = tau gamma_dot:
  c_xy = Wi,  c_xx - c_yy = 2 Wi^2,  c_yy = 1.
  compare.py sweep.dat [--plot PREFIX]   writes PREFIX2_cxy.png and PREFIX3_n1.png
Prints the relative errors; exits with status 1 if one exceeds --tol (default 5%).
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep", help="sweep.dat: Wi t cxx cyy cxy per line")
    ap.add_argument("--plot", help="prefix of the figures (e.g. fig: fig2_cxy.png, fig3_n1.png)")
    ap.add_argument("--format", default="png", choices=["png", "pdf", "svg"],
                    help="figure format (pdf and svg are vector output)")
    ap.add_argument("--tol", type=float, default=0.05, help="largest acceptable relative error")
    args = ap.parse_args()
    with open(args.sweep) as f:
        head = f.readline().lstrip("# ").strip()
    d = np.loadtxt(args.sweep, comments="#", ndmin=2)
    d = d[np.argsort(d[:, 0])]
    wi, cxx, cyy, cxy = d[:, 0], d[:, 2], d[:, 3], d[:, 4]
    n1 = cxx - cyy
    e_xy = cxy / wi - 1
    e_n1 = n1 / (2 * wi**2) - 1
    print(f"{head}")
    print(f"{'Wi':>7} {'c_xy':>12} {'rel.err':>9} {'cxx-cyy':>12} {'rel.err':>9} {'c_yy-1':>10}")
    for row in zip(wi, cxy, e_xy, n1, e_n1, cyy - 1):
        print(f"{row[0]:7.3f} {row[1]:12.6g} {row[2]:9.1e} {row[3]:12.6g} {row[4]:9.1e} {row[5]:10.1e}")
    worst = max(np.max(np.abs(e_xy)), np.max(np.abs(e_n1)))
    print(f"max |c_xy/Wi - 1| = {np.max(np.abs(e_xy)):.1e}, max |N1/(2 Wi^2) - 1| = "
          f"{np.max(np.abs(e_n1)):.1e}, max |c_yy - 1| = {np.max(np.abs(cyy - 1)):.1e}")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        w = np.logspace(np.log10(wi.min()) - 0.2, np.log10(wi.max()) + 0.2, 100)
        for name, sim, exact, ylabel, fig_no in [
                ("cxy", cxy, w, "c_xy", 2),
                ("n1", n1, 2 * w**2, "c_xx - c_yy", 3)]:
            fig, ax = plt.subplots(figsize=(5, 4))
            ax.loglog(w, exact, "k:", lw=2, label="Oldroyd-B closed form")
            ax.loglog(wi, sim, "o", mfc="none", ms=7, label="SDPD")
            ax.set_xlabel("Wi = tau gamma_dot")
            ax.set_ylabel(ylabel)
            ax.set_title(f"Fig. {fig_no}: steady {ylabel}", fontsize=10)
            ax.legend()
            fig.text(0.01, 0.01, head, fontsize=6)
            fig.tight_layout()
            fig.savefig(f"{args.plot}{fig_no}_{name}.{args.format}", dpi=110)
    return 0 if worst <= args.tol else 1


if __name__ == "__main__":
    sys.exit(main())
