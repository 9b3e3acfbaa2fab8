#!/usr/bin/python3
"""Compare the wall runs (in.poiseuille, in.couette) with the closed forms of Howto_sdpd_ve
§6.8-6.9 (closed_forms.py).

  compare.py poiseuille centreline.dat [--profile profile.dat] [--plot poiseuille.png]
  compare.py couette couette.dat [--profile couette_profile.dat] [--plot couette.png]
  compare.py resolution centreline_N10.dat centreline_N20.dat ... [--plot resolution.png]

Wall position: the walls are rows of solid particles on the fluid's lattice, so the no-slip plane
of the generalized wall boundary condition lies half a particle spacing beyond the last fluid
row, midway between it and the first solid row. The inputs put the fluid rows at y = (j + 1/2) dr,
so the planes are y = 0 and y = 2h = H = 1 (the header's ywall_lo, ywall_hi); Poiseuille uses
y measured from the channel centre and h = half the distance between the two planes, Couette y
measured from the fixed plane and H = the distance between them. The closed forms are evaluated
at the probe rows themselves (the centre-line "velocity" of an even N is the mean of the two rows
at +-dr/2, U(Y = +-1/N)). The polymer shear stress c_xy is compared with its closed form
(closed_forms.py), c_xx - c_yy, which has none in the start-up, with the finite-difference
solution of closed_forms.fd_startup at the same time (in steady state both tend to
c_xy = tau gdot, c_xx - c_yy = 2 (tau gdot)^2). The measured no-slip planes are fitted too.

--plot writes the figure in the format of its extension (.png, .pdf, .svg).
Exit status 1 if the centre-line (Poiseuille) or probe (Couette) error exceeds --tol.
"""
import argparse
import os
import sys

import numpy as np

sys.dont_write_bytecode = True          # no __pycache__ beside the example
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import closed_forms as cf  # noqa: E402


# ------------------------------------------------------------------------------------------------
# reading

def read_series(path):
    """Parameters of the header line ('# name: key value ...') and the numeric columns."""
    with open(path) as f:
        kind, rest = f.readline().lstrip("# ").split(":", 1)
    w = rest.split()
    params = {"kind": kind.strip()}
    for key, val in zip(w[0::2], w[1::2]):
        try:
            params[key] = float(val)
        except ValueError:
            params[key] = val
    return params, np.loadtxt(path, comments="#", ndmin=2)


def read_profile(path):
    """Last block of a fix ave/chunk file: chunk, y, count, vx, cxy, cxx - cyy, cxx, cyy."""
    blocks, cur = [], None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            w = line.split()
            if len(w) == 3:
                cur = {"step": int(w[0]), "rows": []}
                blocks.append(cur)
            elif w:
                cur["rows"].append([float(x) for x in w])
    last = blocks[-1]
    return last["step"], np.array(last["rows"])


def probe_rows(p, name):
    lo, hi = p[f"{name}_lo"], p[f"{name}_hi"]
    return np.array([lo]) if abs(hi - lo) < 1e-9 else np.array([lo, hi])


def save(fig, path):
    ext = os.path.splitext(path)[1].lower()
    fig.savefig(path, dpi=(None if ext in (".pdf", ".svg") else 130), bbox_inches="tight")
    print(f"wrote {path}")


def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def golden(f, a, b, tol=1e-6):
    """Minimum of a unimodal f on [a, b]."""
    r = (np.sqrt(5) - 1) / 2
    c, d = b - r * (b - a), a + r * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - r * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + r * (b - a)
            fd = f(d)
    return 0.5 * (a + b)


def fd_at(flow, model, t, y_nd, M=200):
    """Finite-difference reference (w, S, X at the dimensionless positions y_nd) at times t."""
    t = np.atleast_1d(t)
    T = t / model.tau
    dtout = np.min(np.diff(np.concatenate([[0.0], T]))) if len(T) > 1 else T[0]
    nsub = max(1, int(np.ceil(dtout / 2e-3 - 1e-9)))
    fd = cf.fd_startup(flow, model.E, model.beta, T, M=M, dt=dtout / nsub)
    w = np.array([np.interp(y_nd, fd["nodes"], row) for row in fd["w"]])
    s = np.array([np.interp(y_nd, fd["mids"], row) for row in fd["S"]])
    x = np.array([np.interp(y_nd, fd["mids"], row) for row in fd["X"]])
    return w, s, x


# ------------------------------------------------------------------------------------------------
# Poiseuille

def poiseuille_model(p):
    ylo, yhi = p.get("ywall_lo", 0.0), p.get("ywall_hi", 2 * p["h"])
    h = 0.5 * (yhi - ylo)
    if abs(h - p["h"]) > 1e-12:
        print(f"note: half width from the no-slip planes {h:g} differs from the input's h {p['h']:g}")
    return cf.Poiseuille(p["rho"], p["eta0"], p["beta"], p["tau"], h, p["g"]), 0.5 * (ylo + yhi)


def poiseuille_history(p, d, quiet=False):
    """Centre-line error of one run: returns (N, error, details)."""
    model, yc = poiseuille_model(p)
    t, u = d[:, 0], d[:, 1]
    rows = probe_rows(p, "yc") - yc
    ue = np.mean([model.u(r, t) for r in rows], axis=0)
    u0 = model.u(0.0, t)
    ub = model.Ubar
    err = np.max(np.abs(u - ue)) / np.max(ue)
    i, ie = int(np.argmax(u)), int(np.argmax(ue))
    out = {"t": t, "u": u, "ue": ue, "u0": u0, "err": err, "model": model, "yc": yc, "rows": rows}
    if quiet:
        return out
    print(f"Poiseuille start-up: N = {int(p['N'])}, h/dr = {p['hfac']:g}, {int(p['nwall'])} solid rows, "
          f"E = {model.E:.4g}, beta = {model.beta:.4g}, Ubar = {ub:.4g}, c_s = {p['cs']:g}, dt = {p['dt']:.4g}")
    print(f"no-slip planes y = {p.get('ywall_lo', 0):g}, {p.get('ywall_hi', 1):g} (half a spacing beyond "
          f"the last fluid rows), h = {model.h:g}; centre-line probe: rows at Y = "
          + ", ".join(f"{r / model.h:+.4f}" for r in rows))
    print(f"{'t/tau':>7} {'U_c/Ubar':>10} {'exact':>9} {'exact Y=0':>10}")
    for j in np.unique(np.concatenate([np.linspace(0, len(t) - 1, 11).astype(int), [i]])):
        print(f"{t[j] / model.tau:7.3f} {u[j] / ub:10.5f} {ue[j] / ub:9.5f} {u0[j] / ub:10.5f}")
    print(f"peak U_c/Ubar {u[i] / ub:.4f} at t/tau = {t[i] / model.tau:.3f} (exact at the probe rows "
          f"{ue[ie] / ub:.4f} at {t[ie] / model.tau:.3f}; at Y = 0: {np.max(u0) / ub:.4f})")
    print(f"centre-line history: max|U - U_exact| / max U_exact = {err:.4f}")
    return out


def poiseuille_profile(p, prof, step, hist):
    model, yc = hist["model"], hist["yc"]
    t_end = step * p["dt"]
    y, vx, cxy, n1 = prof[:, 1], prof[:, 3], prof[:, 4], prof[:, 5]
    Y = (y - yc) / model.h
    ue = model.u(y - yc, t_end)
    ce = model.cxy(y - yc, t_end)
    wi_ref = model.tau * model.Ubar / model.h
    _, _, x_fd = fd_at("poiseuille", model, t_end, Y)
    n1e = x_fd[0] * wi_ref**2
    gdot = model.gdot_steady(y - yc)
    st = cf.steady_conformation(gdot, model.tau, model.G)
    e_u = np.max(np.abs(vx - ue)) / np.max(ue)
    print(f"profile at t/tau = {t_end / model.tau:.4g}: max|u - u_exact| / max u_exact = {e_u:.4f}; "
          f"transient left: max|u_exact - u_steady| / max u_steady = "
          f"{np.max(np.abs(ue - model.Ubar * cf.poiseuille_steady_u(Y))) / (1.5 * model.Ubar):.4f}")
    e_c = np.max(np.abs(cxy - ce)) / np.max(np.abs(ce))
    print(f"c_xy: max|c_xy - exact| / max|exact| = {e_c:.4f}  (wall scale tau 3 Ubar/h = {3 * wi_ref:.4g})")
    print(f"{'row':>4} {'Y':>8} {'c_xy':>12} {'exact':>12} {'steady':>12} {'cxx-cyy':>12} {'FD':>12} {'steady':>12}")
    for j in (0, 1, len(y) - 2, len(y) - 1):
        print(f"{j:4d} {Y[j]:+8.4f} {cxy[j]:12.5g} {ce[j]:12.5g} {st['cxy'][j]:12.5g} {n1[j]:12.5g} "
              f"{n1e[j]:12.5g} {st['cxx'][j] - 1:12.5g}")
    for j, j2, side in ((0, 1, "lower"), (len(y) - 1, len(y) - 2, "upper")):
        print(f"  next to the {side} wall: first row c_xy / exact = {cxy[j] / ce[j]:.4f}, "
              f"(c_xx - c_yy) / FD = {n1[j] / n1e[j]:.4f}; mean of the first two rows "
              f"{(cxy[j] + cxy[j2]) / (ce[j] + ce[j2]):.4f}, {(n1[j] + n1[j2]) / (n1e[j] + n1e[j2]):.4f}")
    # effective half width: the closed form at the end time with h' in place of h
    dr = 1.0 / p["N"] * 2 * model.h

    def fit(hh):
        m2 = cf.Poiseuille(model.rho, model.eta0, model.beta, model.tau, hh, model.g)
        um = m2.u(y - yc, t_end, nterms=400)
        amp = np.dot(vx, um) / np.dot(um, um)
        return np.sum((vx - amp * um) ** 2), amp

    hfit = golden(lambda hh: fit(hh)[0], model.h - 2 * dr, model.h + 2 * dr, tol=1e-4 * dr)
    afit = fit(hfit)[1]
    if abs(abs(hfit - model.h) - 2 * dr) < 1e-3 * dr:
        print("note: the fit below stopped at the edge of its interval, h +- 2 dr")
    print(f"fitted no-slip planes (closed form with half width h_fit, times a factor A, at the end "
          f"time): (h_fit - h)/dr = {(hfit - model.h) / dr:+.3f}, A = {afit:.4f} "
          f"(0 and 1: the planes half a spacing beyond the last fluid rows)")
    return {"y": y, "Y": Y, "vx": vx, "ue": ue, "cxy": cxy, "ce": ce, "n1": n1, "n1e": n1e,
            "t_end": t_end, "e_u": e_u, "e_c": e_c, "wi_ref": wi_ref, "hfit": hfit}


def plot_poiseuille(p, hist, prof, path):
    plt = pyplot()
    model = hist["model"]
    ub, tau = model.Ubar, model.tau
    npan = 4 if prof else 1
    fig, axs = plt.subplots(1, npan, figsize=(4.2 * npan, 3.6), squeeze=False)
    ax = axs[0]
    tt = np.linspace(0, hist["t"].max(), 600)
    ax[0].plot(tt / tau, np.mean([model.u(r, tt) for r in hist["rows"]], axis=0) / ub, "k-",
               label="Waters & King (§6.8)")
    step = max(1, len(hist["t"]) // 60)
    ax[0].plot(hist["t"][::step] / tau, hist["u"][::step] / ub, "o", ms=3.5, mfc="none", label="SDPD")
    ax[0].axhline(1.5, color="0.6", ls=":", lw=1)
    ax[0].set_xlabel(r"$t/\tau$")
    ax[0].set_ylabel(r"$U_c/\bar U$")
    ax[0].legend(fontsize=8)
    ax[0].set_title(rf"centre line, $E = {model.E:.3g}$, $\beta = {model.beta:.3g}$", fontsize=9)
    if prof:
        Yf = np.linspace(-1, 1, 201)
        te = prof["t_end"]
        ax[1].plot(Yf, model.u(Yf * model.h, te) / ub, "k-", label=rf"exact, $t/\tau = {te / tau:.3g}$")
        ax[1].plot(Yf, cf.poiseuille_steady_u(Yf), "k:", label="steady")
        ax[1].plot(prof["Y"], prof["vx"] / ub, "o", ms=3.5, mfc="none", label="SDPD")
        ax[1].set_xlabel(r"$y/h$")
        ax[1].set_ylabel(r"$u/\bar U$")
        wr = prof["wi_ref"]
        ax[2].plot(Yf, model.cxy(Yf * model.h, te) / wr, "k-", label="exact")
        ax[2].plot(Yf, -3 * Yf, "k:", label="steady")
        ax[2].plot(prof["Y"], prof["cxy"] / wr, "o", ms=3.5, mfc="none", label="SDPD")
        ax[2].set_xlabel(r"$y/h$")
        ax[2].set_ylabel(r"$c_{xy}\,h/(\tau\bar U)$")
        _, _, xf = fd_at("poiseuille", model, te, Yf)
        ax[3].plot(Yf, xf[0], "k-", label="finite differences")
        ax[3].plot(Yf, 18 * Yf**2, "k:", label="steady")
        ax[3].plot(prof["Y"], prof["n1"] / wr**2, "o", ms=3.5, mfc="none", label="SDPD")
        ax[3].set_xlabel(r"$y/h$")
        ax[3].set_ylabel(r"$(c_{xx}-c_{yy})\,h^2/(\tau\bar U)^2$")
        for a in ax[1:]:
            for yw in (-1, 1):
                a.axvline(yw, color="0.6", lw=1)
            a.legend(fontsize=8)
    fig.suptitle(f"Poiseuille start-up between solid walls: N = {int(p['N'])}, h/dr = {p['hfac']:g}, "
                 f"no-slip planes at y/h = ±1", fontsize=9)
    fig.tight_layout()
    save(fig, path)


# ------------------------------------------------------------------------------------------------
# Couette

def couette(p, d, prof_file, plot, tol):
    ylo, yhi = p.get("ywall_lo", 0.0), p.get("ywall_hi", p["H"])
    H = yhi - ylo
    model = cf.Couette(p["rho"], p["eta0"], p["beta"], p["tau"], H, p["U"])
    U, wi, tau = model.U, model.Wi, model.tau
    t = d[:, 0]
    names = ["y1", "y2", "y3"]
    rows = [probe_rows(p, n) - ylo for n in names]
    print(f"Couette start-up: N = {int(p['N'])}, h/dr = {p['hfac']:g}, {int(p['nwall'])} solid rows, "
          f"E = {model.E:.4g}, beta = {model.beta:.4g}, U = {U:g}, Wi = tau U/H = {wi:.4g}, "
          f"c_s = {p['cs']:g}, dt = {p['dt']:.4g}")
    print(f"no-slip planes y = {ylo:g} (fixed), {yhi:g} (moving), half a spacing beyond the last fluid "
          f"rows; H = {H:g}")
    errs, exact = [], []
    for k, r in enumerate(rows):
        ue = np.mean([model.u(y, t) for y in r], axis=0)
        exact.append(ue)
        e = np.max(np.abs(d[:, 1 + k] - ue)) / U
        errs.append(e)
        print(f"probe at y/H = " + ", ".join(f"{y / H:.4f}" for y in r)
              + f": max|u - u_exact| / U = {e:.4f}, at the end u/U = {d[-1, 1 + k] / U:.5f} "
              f"(exact {ue[-1] / U:.5f})")
    # channel means of c_xy and c_xx - c_yy over the fluid rows
    N = int(p["N"])
    yrows = (np.arange(N) + 0.5) * H / N
    have_means = d.shape[1] >= 6
    if have_means:
        cm = np.array([np.mean(model.cxy(yrows, tt)) for tt in t])
        _, _, xfd = fd_at("couette", model, t[1:], yrows / H)
        n1m = np.concatenate([[0.0], xfd.mean(axis=1) * wi**2])
        e_cm = np.max(np.abs(d[:, 4] - cm)) / wi
        e_nm = np.max(np.abs(d[:, 5] - n1m)) / (2 * wi**2)
        print(f"channel mean c_xy: max|<c_xy> - exact| / Wi = {e_cm:.4f} (exact: Wi (1 - e^(-t/tau)) "
              f"to aliasing); <c_xx - c_yy>: max|. - FD| / (2 Wi^2) = {e_nm:.4f}")
    prof = None
    if prof_file:
        step, pr = read_profile(prof_file)
        t_end = step * p["dt"]
        y = pr[:, 1] - ylo
        vx, cxy, n1 = pr[:, 3], pr[:, 4], pr[:, 5]
        ue = model.u(y, t_end)
        ce = model.cxy(y, t_end)
        _, _, x_fd = fd_at("couette", model, t_end, y / H)
        n1e = x_fd[0] * wi**2
        trans = np.max(np.abs(ue - U * y / H)) / U
        e_u = np.max(np.abs(vx - ue)) / U
        print(f"profile at t/tau = {t_end / tau:.4g}: max|u - u_exact| / U = {e_u:.4f} "
              f"(transient left: max|u_exact - U y/H| / U = {trans:.1e})")
        print(f"c_xy: max|c_xy - exact| / Wi = {np.max(np.abs(cxy - ce)) / wi:.4f}; c_xx - c_yy: "
              f"max|. - FD| / (2 Wi^2) = {np.max(np.abs(n1 - n1e)) / (2 * wi**2):.4f}")
        print(f"{'row':>4} {'y/H':>8} {'c_xy/Wi':>10} {'exact':>10} {'(cxx-cyy)/2Wi^2':>16} {'FD':>10}")
        for j in (0, 1, 2, len(y) // 2, len(y) - 3, len(y) - 2, len(y) - 1):
            print(f"{j:4d} {y[j] / H:8.4f} {cxy[j] / wi:10.5f} {ce[j] / wi:10.5f} "
                  f"{n1[j] / (2 * wi**2):16.5f} {n1e[j] / (2 * wi**2):10.5f}")
        print(f"  steady: c_xy = Wi, c_xx - c_yy = 2 Wi^2 (polymer shear stress G Wi = {model.G * wi:.4g}, "
              f"N1 = 2 G Wi^2 = {2 * model.G * wi**2:.4g})")
        for j, j2, side in ((0, 1, "fixed"), (len(y) - 1, len(y) - 2, "moving")):
            print(f"  next to the {side} wall: first row c_xy / exact = {cxy[j] / ce[j]:.4f}, "
                  f"(c_xx - c_yy) / FD = {n1[j] / n1e[j]:.4f}; mean of the first two rows "
                  f"{(cxy[j] + cxy[j2]) / (ce[j] + ce[j2]):.4f}, {(n1[j] + n1[j2]) / (n1e[j] + n1e[j2]):.4f}")
        # effective no-slip planes from a straight line through the interior rows
        dr = H / N
        inner = (y > 3 * dr) & (y < H - 3 * dr)
        if trans < 0.02 and inner.sum() >= 2:
            slope, icpt = np.polyfit(y[inner], vx[inner], 1)
            y0, y1 = -icpt / slope, (U - icpt) / slope
            print(f"fitted no-slip planes (line through the rows more than 3 dr from the walls): "
                  f"(y0 - 0)/dr = {y0 / dr:+.3f}, (y1 - H)/dr = {(y1 - H) / dr:+.3f}")
        prof = {"y": y, "vx": vx, "cxy": cxy, "n1": n1, "t_end": t_end}
    if plot:
        plt = pyplot()
        npan = 4 if prof else 1
        fig, axs = plt.subplots(1, npan, figsize=(4.2 * npan, 3.6), squeeze=False)
        ax = axs[0]
        tt = np.linspace(0, t.max(), 600)
        step = max(1, len(t) // 60)
        for k, (r, lab) in enumerate(zip(rows, ["H/4", "H/2", "3H/4"])):
            line, = ax[0].plot(tt / tau, np.mean([model.u(y, tt) for y in r], axis=0) / U, "-")
            ax[0].plot(t[::step] / tau, d[::step, 1 + k] / U, "o", ms=3, mfc="none", color=line.get_color(),
                       label=f"$y = {lab}$")
        ax[0].plot([], [], "k-", label="§6.9")
        ax[0].set_xlabel(r"$t/\tau$")
        ax[0].set_ylabel(r"$u/U$")
        ax[0].legend(fontsize=8, loc="lower right")
        ax[0].set_title(rf"$E = {model.E:.3g}$, $\beta = {model.beta:.3g}$, $Wi = {wi:.3g}$", fontsize=9)
        if prof:
            yf = np.linspace(0, 1, 201)
            te = prof["t_end"]
            ax[1].plot(yf, model.u(yf * H, te) / U, "k-", label=rf"exact, $t/\tau = {te / tau:.3g}$")
            ax[1].plot(prof["y"] / H, prof["vx"] / U, "o", ms=3.5, mfc="none", label="SDPD")
            ax[1].set_ylabel(r"$u/U$")
            ax[2].plot(yf, model.cxy(yf * H, te) / wi, "k-", label="exact")
            ax[2].axhline(1, color="k", ls=":", label="steady")
            ax[2].plot(prof["y"] / H, prof["cxy"] / wi, "o", ms=3.5, mfc="none", label="SDPD")
            ax[2].set_ylabel(r"$c_{xy}/Wi$")
            _, _, xf = fd_at("couette", model, te, yf)
            ax[3].plot(yf, xf[0] / 2, "k-", label="finite differences")
            ax[3].axhline(1, color="k", ls=":", label="steady")
            ax[3].plot(prof["y"] / H, prof["n1"] / (2 * wi**2), "o", ms=3.5, mfc="none", label="SDPD")
            ax[3].set_ylabel(r"$(c_{xx}-c_{yy})/(2\,Wi^2)$")
            for a in ax[1:]:
                a.set_xlabel(r"$y/H$")
                for yw in (0, 1):
                    a.axvline(yw, color="0.6", lw=1)
                a.legend(fontsize=8)
        fig.suptitle(f"Couette start-up between solid walls: N = {N}, h/dr = {p['hfac']:g}, "
                     f"no-slip planes at y/H = 0, 1", fontsize=9)
        fig.tight_layout()
        save(fig, plot)
    worst = max(errs)
    return 0 if worst <= tol else 1


# ------------------------------------------------------------------------------------------------
# resolution table

def resolution(files, plot):
    rows = []
    for f in files:
        p, d = read_series(f)
        h = poiseuille_history(p, d, quiet=True)
        rows.append((int(p["N"]), p["hfac"], h["err"], f))
    rows.sort()
    print("Poiseuille start-up, centre-line error max|U - U_exact| / max U_exact against resolution")
    print(f"{'N':>5} {'h/dr':>6} {'error':>10} {'order':>7}  file")
    for i, (n, hf, e, f) in enumerate(rows):
        order = ""
        if i > 0:
            n0, _, e0, _ = rows[i - 1]
            order = f"{np.log(e0 / e) / np.log(n / n0):7.2f}" if e > 0 and e0 > 0 else ""
        print(f"{n:5d} {hf:6g} {e:10.4g} {order:>7}  {f}")
    if plot:
        plt = pyplot()
        fig, ax = plt.subplots(figsize=(4.2, 3.6))
        n = np.array([r[0] for r in rows], float)
        e = np.array([r[2] for r in rows])
        ax.loglog(n, e, "o-", label="SDPD")
        ax.loglog(n, e[0] * (n[0] / n) ** 2, "k:", label=r"$\propto N^{-2}$")
        ax.set_xlabel(r"$N$ (fluid rows across $2h$)")
        ax.set_ylabel(r"$\max|U_c - U_c^{exact}| / \max U_c^{exact}$")
        ax.legend(fontsize=8)
        fig.tight_layout()
        save(fig, plot)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("flow", choices=["poiseuille", "couette", "resolution"])
    ap.add_argument("series", nargs="+", help="centreline.dat / couette.dat (several for resolution)")
    ap.add_argument("--profile", help="profile file of the run (fix ave/chunk)")
    ap.add_argument("--plot", help="figure file (.png, .pdf or .svg)")
    ap.add_argument("--tol", type=float, default=0.1,
                    help="largest acceptable centre-line / probe error (default 0.1: catches a broken wall, e.g. no slip lost)")
    args = ap.parse_args()
    if args.flow == "resolution":
        return resolution(args.series, args.plot)
    if len(args.series) != 1:
        ap.error("one series file")
    p, d = read_series(args.series[0])
    if p["kind"] != args.flow:
        ap.error(f"{args.series[0]} holds a {p['kind']} run")
    if args.flow == "poiseuille":
        hist = poiseuille_history(p, d)
        prof = None
        if args.profile:
            step, pr = read_profile(args.profile)
            prof = poiseuille_profile(p, pr, step, hist)
        if args.plot:
            plot_poiseuille(p, hist, prof, args.plot)
        return 0 if hist["err"] <= args.tol else 1
    return couette(p, d, args.profile, args.plot, args.tol)


if __name__ == "__main__":
    sys.exit(main())
