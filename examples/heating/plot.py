#!/usr/bin/env python3
"""Mean temperature in sheared Oldroyd-B flow against the closed-form heating (examples/heating).

    plot.py heating.dat [--plot heating.png]    (the extension picks the format: png, pdf or svg)

Energy balance per unit area (V = 1): N C_v dT/dt = (eta + eta_p(T)) rate^2 with
eta_p = eta_p0 T / T0 (polymer stress Np d kB T (c - 1) at the steady conformation), so
dT/dt = alpha + beta T, alpha = eta rate^2 / (N C_v), beta = eta_p0 rate^2 / (N C_v T0), and
T(t) = (T0 + alpha/beta) exp(beta t) - alpha/beta.
"""
import re
import sys

import numpy as np


def main(argv):
    path = argv[0]
    out = argv[argv.index("--plot") + 1] if "--plot" in argv else None
    header = open(path).readline()
    par = dict(re.findall(r"(\w+) ([0-9.eE+-]+)", header))
    rate, eta, etap0, t0, cv, n = (float(par[k]) for k in ("rate", "eta", "etap0", "T0", "Cv", "N"))
    d = np.loadtxt(path, comments="#")
    t, temp, e_tot, s_tot = d[:, 0], d[:, 1], d[:, 2], d[:, 3]
    alpha = eta * rate**2 / (n * cv)
    beta = etap0 * rate**2 / (n * cv * t0)
    exact = (t0 + alpha / beta) * np.exp(beta * t) - alpha / beta
    err = np.max(np.abs(temp - exact) / exact)
    print(f"max |T - T_exact| / T_exact = {err:.4f}; T(end)/T0 = {temp[-1] / t0:.3f} "
          f"(exact {exact[-1] / t0:.3f})")
    # the sheared boundary does work: the total energy grows by the dissipated power
    de = (e_tot[-1] - e_tot[0]) / (n * cv * (temp[-1] - temp[0]))
    print(f"total energy gain / internal energy gain = {de:.4f} (kinetic energy constant: 1); "
          f"entropy non-decreasing: {bool(np.all(np.diff(s_tot) >= 0))}")
    if out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.5))
        ax.plot(t, temp / t0, "o", ms=3, label="SDPD, mean T")
        ax.plot(t, exact / t0, "-", label="closed form")
        ax.set_xlabel("t")
        ax.set_ylabel(r"$T / T_0$")
        ax.set_title(f"Shear heating of an Oldroyd-B fluid, rate {rate:g}")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
