#!/usr/bin/python3
"""Write synthetic outputs of in.poiseuille and in.couette, in the files' LAMMPS formats (fix print
and fix ave/chunk), from the closed forms of closed_forms.py: a test of compare.py without LAMMPS.

  synthetic.py [--N 20] [--dir DIR] [--shift S] [--scale F]

--shift S moves the no-slip planes of the synthetic flow S dr outwards (beyond y = 0 and
y = 2h), as a wall model with another effective wall position would: compare.py should then
fit (h_fit - h)/dr = S (Poiseuille) and planes at -S and +S (Couette). --scale F multiplies the
velocities: compare.py should report the centre-line error |F - 1|.
c_xx - c_yy comes from the finite-difference solution (it has no closed form in the start-up).
"""
import argparse
import os
import sys

import numpy as np

sys.dont_write_bytecode = True          # no __pycache__ beside the example
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import closed_forms as cf  # noqa: E402


def timestep(hk, cs, G, rho, etas, tau, dtout=0.02, dtau=0.02):
    """The inputs' rule: smallest of the three limits, shortened to divide the output interval."""
    dtmax = min(0.25 * hk / np.sqrt(cs**2 + G / rho), 0.125 * hk**2 * rho / etas, dtau * tau)
    nevery = int(np.ceil(dtout * tau / dtmax * (1 - 1e-12)))
    return dtout * tau / nevery, nevery


def write_profile(path, fixid, nstep, y, vx, cxy, n1, cxx, cyy, nx):
    with open(path, "w") as f:
        f.write(f"# Chunk-averaged data for fix {fixid} and group fluid\n")
        f.write("# Timestep Number-of-chunks Total-count\n")
        f.write("# Chunk Coord1 Ncount vx c_c[3] v_n1 c_c[1] c_c[2]\n")
        for step, arrs in ((0, None), (nstep, (vx, cxy, n1, cxx, cyy))):
            f.write(f"{step} {len(y)} {len(y) * nx}\n")
            for j, yy in enumerate(y):
                vals = [0, 0, 0, 1, 1] if arrs is None else [a[j] for a in arrs]
                f.write(f"  {j + 1} {yy:.12g} {nx} " + " ".join(f"{v:.12g}" for v in vals) + "\n")


def poiseuille(N, out, shift, scale, E=1.0, beta=1 / 9, tau=1.0, Ubar=1e-3, cs=0.1, hfac=1.5,
               tend=5.0, Np=10, nwall=4):
    rho, h = 1.0, 0.5
    dr = 2 * h / N
    eta0 = E * rho * h**2 / tau
    G = (1 - beta) * eta0 / tau
    g = 3 * (eta0 / rho) * Ubar / h**2
    dt, nevery = timestep(hfac * dr, cs, G, rho, beta * eta0, tau)
    nstep = int(round(tend / 0.02)) * nevery
    # the synthetic flow: the closed form with the planes shift*dr further out
    hs = h + shift * dr
    m = cf.Poiseuille(rho, eta0, beta, tau, hs, g)
    rows = (np.arange(N) + 0.5) * dr
    mid = rows[np.abs(rows - h) < 0.7 * dr]
    t = np.arange(int(round(tend / 0.02)) + 1) * 0.02 * tau
    uc = scale * np.mean([m.u(y - h, t) for y in mid], axis=0)
    path = os.path.join(out, "centreline.dat")
    with open(path, "w") as f:
        f.write(f"# poiseuille: rho 1 eta0 {eta0:.15g} beta {beta:.15g} tau {tau:g} h {h:g} g {g:.15g} "
                f"Ubar {Ubar:g} E {E:g} G {G:.15g} N {N} Nx {N} hfac {hfac:g} nwall {nwall} cs {cs:g} "
                f"dt {dt:.15g} ycentre {h:g} ywall_lo 0 ywall_hi {2 * h:g} yc_lo {mid.min():.12g} "
                f"yc_hi {mid.max():.12g} nc {len(mid) * N}\n# t U_c\n# Fix print output for fix series\n")
        for a, b in zip(t, uc):
            f.write(f"{a:.15g} {b:.15g}\n")
    te = nstep * dt
    vx = scale * m.u(rows - h, te)
    cxy = scale * m.cxy(rows - h, te)
    fd = cf.fd_startup("poiseuille", m.E, beta, [te / tau], M=200)
    n1 = scale**2 * np.interp((rows - h) / hs, fd["mids"], fd["X"][-1]) * (tau * m.Ubar / hs) ** 2
    write_profile(os.path.join(out, "profile.dat"), "profile", nstep, rows, vx, cxy, n1, 1 + n1,
                  np.ones_like(n1), N)
    print(f"wrote {path}, {os.path.join(out, 'profile.dat')} (N = {N}, shift {shift} dr, scale {scale})")


def couette(N, out, shift, scale, E=0.25, beta=1 / 9, tau=1.0, U=0.01, cs=0.1, hfac=1.5, tend=10.0,
            Np=10, nwall=4):
    rho, H = 1.0, 1.0
    dr = H / N
    eta0 = E * rho * H**2 / tau
    G = (1 - beta) * eta0 / tau
    dt, nevery = timestep(hfac * dr, cs, G, rho, beta * eta0, tau)
    nstep = int(round(tend / 0.02)) * nevery
    Hs = H + 2 * shift * dr
    m = cf.Couette(rho, eta0, beta, tau, Hs, U)
    rows = (np.arange(N) + 0.5) * dr
    ys = rows + shift * dr                   # distance from the synthetic fixed plane
    probes = [rows[np.abs(rows - f * H) < 0.7 * dr] for f in (0.25, 0.5, 0.75)]
    t = np.arange(int(round(tend / 0.02)) + 1) * 0.02 * tau
    cols = [scale * np.mean([m.u(y + shift * dr, t) for y in pr], axis=0) for pr in probes]
    cm = np.array([np.mean(m.cxy(ys, tt)) for tt in t]) * scale
    fd = cf.fd_startup("couette", m.E, beta, t[1:] / tau, M=200, dt=2e-3)
    xm = np.concatenate([[0.0], np.array([np.mean(np.interp(ys / Hs, fd["mids"], x)) for x in fd["X"]])])
    n1m = scale**2 * xm * m.Wi**2
    path = os.path.join(out, "couette.dat")
    with open(path, "w") as f:
        f.write(f"# couette: rho 1 eta0 {eta0:.15g} beta {beta:.15g} tau {tau:g} H {H:g} U {U:g} "
                f"Wi {tau * U / H:g} E {E:g} G {G:.15g} N {N} Nx {N} hfac {hfac:g} nwall {nwall} cs {cs:g} "
                f"dt {dt:.15g} ywall_lo 0 ywall_hi {H:g} "
                + " ".join(f"y{k + 1}_lo {pr.min():.12g} y{k + 1}_hi {pr.max():.12g}"
                           for k, pr in enumerate(probes))
                + "\n# t u(H/4) u(H/2) u(3H/4) <c_xy> <c_xx-c_yy>\n# Fix print output for fix series\n")
        for i, a in enumerate(t):
            f.write(f"{a:.15g} " + " ".join(f"{c[i]:.15g}" for c in cols) + f" {cm[i]:.15g} {n1m[i]:.15g}\n")
    te = nstep * dt
    vx = scale * m.u(ys, te)
    cxy = scale * m.cxy(ys, te)
    fd = cf.fd_startup("couette", m.E, beta, [te / tau], M=200)
    n1 = scale**2 * np.interp(ys / Hs, fd["mids"], fd["X"][-1]) * m.Wi**2
    write_profile(os.path.join(out, "couette_profile.dat"), "profile", nstep, rows, vx, cxy, n1, 1 + n1,
                  np.ones_like(n1), N)
    print(f"wrote {path}, {os.path.join(out, 'couette_profile.dat')} (N = {N}, shift {shift} dr, "
          f"scale {scale})")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--N", type=int, default=20)
    ap.add_argument("--dir", default=".")
    ap.add_argument("--shift", type=float, default=0.0, help="no-slip planes moved outwards, in dr")
    ap.add_argument("--scale", type=float, default=1.0, help="factor on the velocities")
    args = ap.parse_args()
    os.makedirs(args.dir, exist_ok=True)
    poiseuille(args.N, args.dir, args.shift, args.scale)
    couette(args.N, args.dir, args.shift, args.scale)
    return 0


if __name__ == "__main__":
    sys.exit(main())
