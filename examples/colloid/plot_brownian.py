#!/usr/bin/python3
"""The figure of examples/colloid/run_brownian.sh: (a) the MSD of the Brownian sphere in the
Newtonian solvent over 2 kB T mu t (the Einstein relation: 1 at long lags) and the bead's
closed form (Ornstein-Uhlenbeck with the measured mobility); (b) its MSD in Oldroyd-B against
the closed form of Howto_sdpd_ve section 6.12 with the measured drags (and with the nominal
polymer viscosity); (c) creep and recoil under a step force against the same closed form.
Reads mobility.txt, msd_newtonian.txt, msd_oldroydb.txt, brownian_oldroydb.dat and creep.dat in
the current directory; writes OUT.png and OUT.pdf.
"""
import argparse
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "rheology"))
import brownian  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="fig_brownian")
    ap.add_argument("--eta", type=float, default=0.1, help="solvent viscosity of the pulls")
    a = ap.parse_args()
    words = open("mobility.txt").read().replace(",", " ").split()
    mu, mu0 = float(words[2]), float(words[-1])
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))

    head_n, _ = brownian.read("brownian_newtonian.dat")
    m = np.loadtxt("msd_newtonian.txt")
    lag, msd = m[1:, 0], m[1:, 1:4].mean(axis=1)
    kT = head_n["kT"]
    ax = axes[0]
    ax.semilogx(lag, msd / (2 * kT * mu * lag), "C0-", label="MSD / (2 kT mu t), measured")
    ax.semilogx(lag, m[1:, 4] / (2 * kT * mu * lag), "k--", lw=1, label="bead with the measured mobility")
    ax.axhline(1.0, color="gray", lw=0.5)
    ax.set_xlabel("t")
    ax.set_title("(a) Newtonian: Einstein relation", fontsize=10)
    ax.legend(fontsize=8)

    head, _ = brownian.read("brownian_oldroydb.dat")
    m = np.loadtxt("msd_oldroydb.txt")
    lag, msd = m[1:, 0], m[1:, 1:4].mean(axis=1)
    eta_s, eta0, tau, M = head["eta"], head["eta0"], head["tau"], head["M"]
    scale = 1.0 / (a.eta * mu)
    eta0_eff = a.eta * mu / mu0
    nominal = brownian.oldroyd_b_msd(lag, head["kT"], M, scale * eta_s, scale * eta0, tau)
    effective = brownian.oldroyd_b_msd(lag, head["kT"], M, scale * eta_s, scale * eta0_eff, tau)
    ax = axes[1]
    ax.loglog(lag / tau, msd, "C0-", label="measured")
    ax.loglog(lag / tau, effective, "k--", lw=1, label="closed form, measured drags")
    ax.loglog(lag / tau, nominal, "k:", lw=1, label=r"closed form, nominal $\eta_p$")
    ax.set_xlabel(r"$t/\tau$")
    ax.set_ylabel(r"$\langle\Delta x^2\rangle$")
    ax.set_title("(b) Oldroyd-B: passive microrheology", fontsize=10)
    ax.legend(fontsize=8)

    hc, d = brownian.read("creep.dat")
    t, x = d[:, 0], d[:, 1] - d[0, 1]
    ax = axes[2]
    ax.plot(t / tau, x, "C0-", label="measured")
    for e0, style, lab in ((eta0_eff, "k--", "closed form, measured drags"),
                           (hc["eta0"], "k:", r"closed form, nominal $\eta_p$")):
        ax.plot(t / tau, brownian.creep_recoil(t, hc["F"] / scale, hc["eta"], e0, hc["tau"], hc["trelease"]),
                style, lw=1, label=lab)
    ax.set_xlabel(r"$t/\tau$")
    ax.set_ylabel("x")
    ax.set_title("(c) Oldroyd-B: creep and recoil", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{a.out}.{ext}")


if __name__ == "__main__":
    main()
