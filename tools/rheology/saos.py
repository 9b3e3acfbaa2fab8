#!/usr/bin/python3
"""G'(omega) and G''(omega) from small-amplitude oscillatory shear (doc/Howto_sdpd_ve.rst §15).

Reads the files that examples/microrheology/in.saos writes (header lines "# omega W gamma0 A
transient_periods K ...", then rows "t strain sigma_xy"), or any file with those three columns
given --omega and --gamma0. The strain is gamma0 sin(omega t) (fix deform ... wiggle: t = 0 at
the first step of the run). Over the whole periods after the first K, sigma_xy is fitted by least
squares to

    sigma_xy(t) = gamma0 [G' sin(omega t) + G'' cos(omega t)] + s0,

so G' is the in-phase (elastic) and G'' the out-of-phase (viscous) modulus. Also reported: the
third harmonic relative to the first (a measure of nonlinearity; small in linear response), the
rms residual of the fit, and (from in.saos's fourth column) the largest rms deviation of the
velocity from homogeneous shear over the window, in units of gamma0 omega L: the shear waves of
the fluid's inertia (the box average stays G* gamma(t) in linear response all the same).

    tools/rheology/saos.py saos_wt*.dat [--oldroyd-b G tau eta_s] [--plot saos.png]

With --oldroyd-b the closed form G' = G (wt)^2/(1+(wt)^2), G'' = eta_s w + G wt/(1+(wt)^2) is
printed beside the measurement (and drawn, with --plot).
"""
import argparse
import sys

import numpy as np


def read_series(path):
    """Header values (omega, gamma0, transient_periods), the (t, strain, sigma) columns and the
    fourth column (in.saos: the rms deviation from homogeneous shear) or None."""
    head = {}
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                continue
            words = line[1:].split()
            for key in ("omega", "gamma0", "transient_periods"):
                if key in words:
                    k = words.index(key)
                    if k + 1 < len(words):
                        head[key] = float(words[k + 1])
    data = np.loadtxt(path, comments="#", ndmin=2)
    extra = data[:, 3] if data.shape[1] > 3 else None
    return head, data[:, 0], data[:, 1], data[:, 2], extra


def measurement_window(t, omega, transient_periods):
    """The samples of the whole periods after the transient: [start, start + n T), the end point
    excluded so that no phase counts twice."""
    period = 2.0 * np.pi / omega
    start = transient_periods * period
    n_periods = np.floor((t[-1] - start) / period + 1e-9)
    if n_periods < 1:
        raise ValueError(f"less than one whole period after the transient ({start:g}) in the data")
    return (t >= start - 1e-9 * period) & (t < start + n_periods * period - 1e-9 * period), int(n_periods)


def moduli(t, sigma, omega, gamma0, transient_periods):
    """G', G'', third-harmonic ratio, rms residual over the whole periods after the transient."""
    window, n_periods = measurement_window(t, omega, transient_periods)
    tw, sw = t[window], sigma[window]
    phase = omega * tw
    basis = np.column_stack([np.sin(phase), np.cos(phase), np.ones_like(phase),
                             np.sin(3 * phase), np.cos(3 * phase)])
    coef, *_ = np.linalg.lstsq(basis, sw, rcond=None)
    residual = np.sqrt(np.mean((sw - basis @ coef) ** 2))
    first = np.hypot(coef[0], coef[1])
    third = np.hypot(coef[3], coef[4]) / first if first > 0 else np.nan
    return coef[0] / gamma0, coef[1] / gamma0, third, residual / first if first > 0 else np.nan, n_periods


def oldroyd_b(omega, g, tau, eta_s):
    wt = omega * tau
    return g * wt**2 / (1 + wt**2), eta_s * omega + g * wt / (1 + wt**2)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+")
    ap.add_argument("--omega", type=float, help="angular frequency (if not in the file's header)")
    ap.add_argument("--gamma0", type=float, help="strain amplitude (if not in the file's header)")
    ap.add_argument("--transient", type=float, help="periods to discard (default: the header's, else 2)")
    ap.add_argument("--oldroyd-b", nargs=3, type=float, metavar=("G", "TAU", "ETA_S"))
    ap.add_argument("--plot", help="figure file (png, pdf, svg) of G', G'' against omega")
    args = ap.parse_args(argv)

    rows = []
    for path in args.files:
        head, t, strain, sigma, deviation = read_series(path)
        omega = args.omega if args.omega is not None else head.get("omega")
        gamma0 = args.gamma0 if args.gamma0 is not None else head.get("gamma0")
        if omega is None or gamma0 is None:
            sys.exit(f"saos.py: {path}: no omega/gamma0 in the header; give --omega and --gamma0")
        transient = args.transient if args.transient is not None else head.get("transient_periods", 2)
        g1, g2, third, resid, n = moduli(t, sigma, omega, gamma0, transient)
        nonaffine = np.nan
        if deviation is not None:
            nonaffine = deviation[measurement_window(t, omega, transient)[0]].max()
        rows.append((omega, g1, g2, third, resid, nonaffine, n, path))
    rows.sort()

    print("# omega G' G'' third_harmonic rms_residual nonaffine periods"
          + (" G'_oldroyd_b G''_oldroyd_b" if args.oldroyd_b else "") + " file")
    for omega, g1, g2, third, resid, nonaffine, n, path in rows:
        extra = ""
        if args.oldroyd_b:
            e1, e2 = oldroyd_b(omega, *args.oldroyd_b)
            extra = f" {e1:.6g} {e2:.6g}"
        print(f"{omega:.6g} {g1:.6g} {g2:.6g} {third:.3g} {resid:.3g} {nonaffine:.3g} {n}{extra} {path}")

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        w = np.array([r[0] for r in rows])
        fig, ax = plt.subplots(figsize=(5, 4))
        if args.oldroyd_b:
            g, tau, eta_s = args.oldroyd_b
            ws = np.logspace(np.log10(w.min()) - 0.3, np.log10(w.max()) + 0.3, 200)
            e1, e2 = oldroyd_b(ws, g, tau, eta_s)
            ax.loglog(ws, e1, "C0-", label=r"$G'$ Oldroyd-B")
            ax.loglog(ws, e2, "C1-", label=r"$G''$ Oldroyd-B")
        ax.loglog(w, [r[1] for r in rows], "C0o", label=r"$G'$ SAOS")
        ax.loglog(w, [r[2] for r in rows], "C1s", label=r"$G''$ SAOS")
        ax.set_xlabel(r"$\omega$")
        ax.set_ylabel(r"$G'$, $G''$")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot)


if __name__ == "__main__":
    main()
