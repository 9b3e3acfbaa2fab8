#!/usr/bin/python3
"""Compare a Kolmogorov start-up run (in.kolmogorov) with the closed form of model.md 6.4.

U(t): rho tau U'' + (rho + tau eta k^2) U' + k^2 (eta + G tau) U = rho g0, U(0) = 0, U'(0) = g0
(Eqs. 67-68), C(t) = (rho g0 - eta k^2 U - rho U') / (G k).
Prints the errors relative to the steady amplitudes; --plot writes a PNG like the paper's Figs. 7-9.
"""
import argparse
import sys

import numpy as np


def read_run(path):
    with open(path) as f:
        head = f.readline().split()
    params = {head[i]: float(head[i + 1]) for i in range(3, len(head) - 1, 2)}
    data = np.loadtxt(path, comments="#")
    return params, data


def analytic(t, rho, eta, G, tau, k, g0):
    """U(t), C(t) of model.md 6.4 (complex arithmetic covers the underdamped case)."""
    v0 = rho * g0 / (k**2 * (eta + G * tau))
    gam = tau * eta * k**2 + rho
    delta = complex(gam**2 - 4 * rho * tau * k**2 * (eta + G * tau))
    sq = np.sqrt(delta)
    a1, a2 = (-gam + sq) / (2 * tau * rho), (-gam - sq) / (2 * tau * rho)
    c1 = (2 * tau * rho * g0 - v0 * (gam + sq)) / (2 * sq)
    c2 = -c1 - v0
    u = (c1 * np.exp(a1 * t) + c2 * np.exp(a2 * t)).real + v0
    du = (c1 * a1 * np.exp(a1 * t) + c2 * a2 * np.exp(a2 * t)).real
    c = (rho * g0 - eta * k**2 * u - rho * du) / (G * k)
    return u, c, v0


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("run", help="startup.dat written by in.kolmogorov")
    ap.add_argument("--plot", help="write a PNG of U(t) and C(t)")
    args = ap.parse_args()
    p, d = read_run(args.run)
    t, u_sim, c_sim = d[:, 0], d[:, 1], d[:, 2]
    u, c, v0 = analytic(t, p["rho"], p["eta"], p["G"], p["tau"], p["k"], p["g0"])
    c_steady = p["tau"] * v0 * p["k"]
    err_u = np.max(np.abs(u_sim - u)) / v0
    err_c = np.max(np.abs(c_sim - c)) / c_steady
    print(f"Kolmogorov start-up, {int(p['N'])} particles across, h/dr = {p['hfac']}, "
          f"tau = {p['tau']}, eta_p/eta_s = {p['G'] * p['tau'] / p['eta']:.3g}")
    print(f"{'t':>8} {'U sim/v0':>10} {'U exact/v0':>11} {'C sim/Cs':>10} {'C exact/Cs':>11}")
    for i in np.linspace(0, len(t) - 1, 11).astype(int):
        print(f"{t[i]:8.3f} {u_sim[i] / v0:10.4f} {u[i] / v0:11.4f} "
              f"{c_sim[i] / c_steady:10.4f} {c[i] / c_steady:11.4f}")
    print(f"max |U - U_exact| / v0 = {err_u:.4f}; max |C - C_exact| / (tau v0 k) = {err_c:.4f}")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        ax[0].plot(t, u / v0, "k-", label="Eqs. (67)-(68)")
        ax[0].plot(t[::4], u_sim[::4] / v0, "o", ms=3, label="SDPD")
        ax[0].set_xlabel("t")
        ax[0].set_ylabel("U(t) / v0")
        ax[1].plot(t, c / c_steady, "k-", label="closed form")
        ax[1].plot(t[::4], c_sim[::4] / c_steady, "o", ms=3, label="SDPD")
        ax[1].set_xlabel("t")
        ax[1].set_ylabel("C(t) / (tau v0 k)")
        for a in ax:
            a.legend()
        fig.suptitle(f"Kolmogorov start-up, tau = {p['tau']}, N = {int(p['N'])}")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
