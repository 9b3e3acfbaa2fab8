#!/usr/bin/python3
"""Compare Kolmogorov runs (in.kolmogorov) with the closed forms of Howto_sdpd_ve §6.4.

Start-up (Figs. 7-9): U(t) solves
  rho tau U'' + (rho + tau eta k^2) U' + k^2 (eta + G tau) U = rho g0, U(0) = 0, U'(0) = g0
(Eqs. 67-68) and C(t) = (rho g0 - eta k^2 U - rho U') / (G k).
Steady state (Figs. 4-6): v_x = v0 sin ky, c_xy = tau v0 k cos ky, c_xx = 1 + 2 (tau v0 k cos ky)^2,
c_yy = 1 (Eqs. 65-66).

  compare.py startup.dat [--plot startup.png]              time series U(t), C(t)
  compare.py startup.dat --profile profile.dat [--plot p]  steady profiles at the end of the run
Prints the errors; --plot writes PNGs in the manner of the paper's figures.
"""
import argparse
import sys

import numpy as np


def read_series(path):
    """Parameters from the header line and the columns t U C A B."""
    with open(path) as f:
        head = f.readline().split(":", 1)[1].split()
    params = {}
    for key, val in zip(head[0::2], head[1::2]):
        try:
            params[key] = float(val)
        except ValueError:
            params[key] = val
    return params, np.loadtxt(path, comments="#", ndmin=2)


def read_profile(path):
    """Last block of a fix ave/chunk file: columns chunk, y, count, vx, cxx, cyy, cxy."""
    blocks, cur = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            w = line.split()
            if len(w) == 3:
                cur = []
                blocks.append(cur)
            else:
                cur.append([float(x) for x in w])
    return np.array(blocks[-1])


def analytic(t, rho, eta, G, tau, k, g0):
    """U(t), C(t) of Howto_sdpd_ve §6.4 (complex arithmetic covers the underdamped case)."""
    v0 = rho * g0 / (k**2 * (eta + G * tau))
    gam = tau * eta * k**2 + rho
    delta = complex(gam**2 - 4 * rho * tau * k**2 * (eta + G * tau))
    sq = np.sqrt(delta)
    a1, a2 = (-gam + sq) / (2 * tau * rho), (-gam - sq) / (2 * tau * rho)
    c1 = (2 * tau * rho * g0 - v0 * (gam + sq)) / (2 * sq)
    c2 = -c1 - v0
    u = (c1 * np.exp(a1 * t) + c2 * np.exp(a2 * t)).real + v0
    du = (c1 * a1 * np.exp(a1 * t) + c2 * a2 * np.exp(a2 * t)).real
    c = (rho * g0 - eta * k**2 * u - rho * du) / (G * k) if G > 0 else 0 * u
    return u, c, v0, delta.real


def quintic(r, h, dim):
    """Quintic spline W(r) and W'(r), support 3h (Howto_sdpd_ve §1)."""
    s = r / h
    w0 = 7 / (478 * np.pi * h**2) if dim == 2 else 1 / (120 * np.pi * h**3)
    w = sum(c * np.where(s < a, a - s, 0.0) ** 5 for a, c in ((3, 1), (2, -6), (1, 15)))
    dw = sum(-5 * c * np.where(s < a, a - s, 0.0) ** 4 for a, c in ((3, 1), (2, -6), (1, 15)))
    return w0 * w, w0 * dw / h


def lattice_factors(n, hfac, dim, k=2 * np.pi):
    """Transfer factors of the SPH operators for the mode sin(ky) on the undistorted lattice (n
    across, h = hfac dr, zeta = 0): velocity gradient and stress divergence q k, viscous term
    p eta k^2. The discrete steady state and start-up are the closed forms with eta -> p eta,
    G -> q^2 G, C -> q C (exact without background pressure, i.e. with eos tait)."""
    dr, m = 1.0 / n, int(np.ceil(3 * hfac))
    g = np.arange(-m, m + 1) * dr
    grids = np.meshgrid(g, g, g if dim == 3 else [0.0], indexing="ij")
    x, y, z = (a.ravel() for a in grids)
    r = np.sqrt(x**2 + y**2 + z**2)
    w, dw = quintic(r, hfac * dr, dim)
    d = w.sum()
    nz = r > 0
    f = -dw[nz] / r[nz]
    a, b = (dim + 2) / dim, (dim + 2) * (dim - 2) / dim      # friction coefficients per unit eta
    q = np.sum(f * y[nz] * np.sin(k * y[nz])) / (k * d)
    p = np.sum(f * (1 - np.cos(k * y[nz])) * (a + b * x[nz] ** 2 / r[nz] ** 2)) / (k * k * d)
    return q, p


def fourier(y, f, k):
    """Least-squares amplitudes of f = a0 + a1 sin ky + b1 cos ky + b2 cos 2ky, and the rms residual."""
    m = np.column_stack([np.ones_like(y), np.sin(k * y), np.cos(k * y), np.cos(2 * k * y)])
    coef, *_ = np.linalg.lstsq(m, f, rcond=None)
    return coef, np.sqrt(np.mean((f - m @ coef) ** 2))


def title(p):
    dim = int(p.get("dim", 2))
    return (f"{dim}D, {int(p['N'])} across, h/dr = {p['hfac']}, tau = {p['tau']:g}, "
            f"n kB T = {p['G']:g}, eos {p.get('eos', 'ideal')}")


def startup(p, d, plot):
    t, u_sim, c_sim = d[:, 0], d[:, 1], d[:, 2]
    u, c, v0, delta = analytic(t, p["rho"], p["eta"], p["G"], p["tau"], p["k"], p["g0"])
    c_steady = p["tau"] * v0 * p["k"]
    regime = "underdamped" if delta < 0 else "overdamped"
    err_u = np.max(np.abs(u_sim - u)) / np.max(np.abs(u))
    print(f"Kolmogorov start-up ({regime}), {title(p)}, We = tau v0 / L = {p['tau'] * v0:.3g}")
    print(f"{'t':>8} {'U sim/v0':>10} {'U exact/v0':>11} {'C sim/Cs':>10} {'C exact/Cs':>11}")
    for i in np.linspace(0, len(t) - 1, 11).astype(int):
        print(f"{t[i]:8.3f} {u_sim[i] / v0:10.4f} {u[i] / v0:11.4f} "
              f"{c_sim[i] / c_steady:10.4f} {c[i] / c_steady:11.4f}")
    print(f"max |U - U_exact| / max |U_exact| = {err_u:.4f}")
    if p["G"] > 0:
        err_c = np.max(np.abs(c_sim - c)) / np.max(np.abs(c))
        print(f"max |C - C_exact| / max |C_exact| = {err_c:.4f}")
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        ncol = 2 if p["G"] > 0 else 1
        fig, ax = plt.subplots(1, ncol, figsize=(5 * ncol, 4), squeeze=False)
        ax = ax[0]
        step = max(1, len(t) // 50)
        ax[0].plot(t, u / v0, "k-", label="Eqs. (67)-(68)")
        ax[0].plot(t[::step], u_sim[::step] / v0, "o", ms=4, mfc="none", label="SDPD")
        ax[0].set_xlabel("t")
        ax[0].set_ylabel("U(t) / v0")
        if ncol == 2:
            ax[1].plot(t, c / c_steady, "k-", label="Eq. (68)")
            ax[1].plot(t[::step], c_sim[::step] / c_steady, "o", ms=4, mfc="none", label="SDPD")
            ax[1].set_xlabel("t")
            ax[1].set_ylabel("C(t) / (tau v0 k)")
        for a in ax:
            a.legend()
        fig.suptitle(f"Kolmogorov start-up, {regime}: {title(p)}", fontsize=10)
        fig.tight_layout()
        fig.savefig(plot, dpi=110)


def profiles(p, prof, plot):
    k, tau = p["k"], p["tau"]
    v0 = p["rho"] * p["g0"] / (k**2 * (p["eta"] + p["G"] * tau))
    wk = tau * v0 * k
    y, vx, cxx, cyy, cxy = prof[:, 1], prof[:, 3], prof[:, 4], prof[:, 5], prof[:, 6]
    cv, rv = fourier(y, vx, k)
    print(f"Kolmogorov steady profiles, {title(p)}, We = {tau * v0:.3g}")
    print(f"v_x:  sin amplitude / v0 = {cv[1] / v0:.4f} (closed form 1), "
          f"other modes / v0 = {np.max(np.abs(cv[[0, 2, 3]])) / v0:.1e}, rms residual / v0 = {rv / v0:.1e}")
    if p["G"] > 0:
        cc, rc = fourier(y, cxy, k)
        cx, rx = fourier(y, cxx - 1, k)
        print(f"c_xy: cos amplitude / (tau v0 k) = {cc[2] / wk:.4f} (closed form 1), "
              f"rms residual / (tau v0 k) = {rc / wk:.1e}")
        print(f"c_xx - 1: mean / (tau v0 k)^2 = {cx[0] / wk**2:.4f}, cos 2ky amplitude / (tau v0 k)^2 "
              f"= {cx[3] / wk**2:.4f} (closed form 1, 1), rms residual / (tau v0 k)^2 = {rx / wk**2:.1e}")
        print(f"c_yy: max |c_yy - 1| / (tau v0 k)^2 = {np.max(np.abs(cyy - 1)) / wk**2:.1e}")
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        yy = np.linspace(0, p["L"] if "L" in p else 1.0, 400)
        panels = [("v_x", vx, v0 * np.sin(k * yy), "Fig. 4")]
        if p["G"] > 0:
            panels += [("c_xx", cxx, 1 + 2 * (wk * np.cos(k * yy)) ** 2, "Fig. 5"),
                       ("c_xy", cxy, wk * np.cos(k * yy), "Fig. 6")]
        fig, ax = plt.subplots(1, len(panels), figsize=(4.5 * len(panels), 4), squeeze=False)
        for a, (name, sim, exact, fig_no) in zip(ax[0], panels):
            a.plot(yy, exact, "k:", lw=2, label="theory (Eqs. 65-66)")
            a.plot(y, sim, "-", label="SDPD")
            a.set_xlabel("y")
            a.set_ylabel(name)
            a.set_title(f"{fig_no}: steady {name}(y)", fontsize=10)
            a.legend(fontsize=8)
        fig.suptitle(f"Kolmogorov steady state: {title(p)}, We = {tau * v0:.3g}", fontsize=10)
        fig.tight_layout()
        fig.savefig(plot, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("series", help="time series written by in.kolmogorov (startup.dat)")
    ap.add_argument("--profile", help="profile file written by in.kolmogorov: compare steady profiles")
    ap.add_argument("--plot", help="write a figure (the extension picks the format: png, or pdf/svg for vector output)")
    args = ap.parse_args()
    p, d = read_series(args.series)
    if args.profile:
        profiles(p, read_profile(args.profile), args.plot)
    else:
        startup(p, d, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
