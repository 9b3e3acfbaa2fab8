#!/usr/bin/python3
"""Closed forms for the start-up of plane Poiseuille and plane Couette flow of an Oldroyd-B fluid
(Howto_sdpd_ve §6.8, §6.9), an independent finite-difference solution of the same problem, and a
self-check.

Notation (both flows): tau relaxation time, eta_s solvent and eta_p polymer viscosity,
eta0 = eta_s + eta_p, beta = eta_s / eta0, nu0 = eta0 / rho, G = eta_p / tau, T = t / tau.
The flows are rectilinear, u = u(y, t) x; the inertial term u.grad u vanishes identically and the
Oldroyd-B shear-stress equation is linear (c_yy = 1), so the series below hold at any Reynolds
number:
    rho du/dt = eta_s d2u/dy2 + d tau_p/dy + rho g,   tau d tau_p/dt + tau_p = eta_p du/dy,
with c_xy = tau_p / G and tau dc_xx/dt + c_xx - 1 = 2 tau (du/dy) c_xy, c_yy = 1.

Poiseuille (§6.8): walls at y = +-h (y from the centre line), body force g from rest,
    Y = y/h, E = tau eta0 / (rho h^2), Ubar = g h^2 / (3 nu0),
    U/Ubar = 3/2 (1 - Y^2) - 48 sum_k (-1)^(k+1)/n^3 cos(nY/2) M_k(T),  n = (2k-1) pi,
    M = exp(-alpha T/2) [cosh(bT/2) + (gamma/b) sinh(bT/2)],
    alpha = 1 + beta E n^2/4, b = sqrt(alpha^2 - E n^2), gamma = 1 - (2-beta) E n^2/4.
Couette (§6.9): wall y = 0 fixed, wall y = H moving at U from t = 0,
    eta = y/H, E = tau eta0 / (rho H^2),
    u/U = eta - sum_m 2(-1)^(m+1)/(m pi) sin(m pi eta) M_m(T),  k = m pi,
    alpha = 1 + beta E k^2, b = sqrt(alpha^2 - 4 E k^2), gamma = 1 - beta E k^2.
Each mode amplitude obeys A'' + alpha A' + K A = 0 (K = E n^2/4, resp. E k^2), A(0) = -a and
A'(0) = a (alpha - gamma)/2: the initial slope is g (uniform) for Poiseuille and the solvent's
response to the impulsive wall for Couette (see derive() below).

Polymer shear stress (derived here, not in the Howto): with S = tau_p / (eta_p V/L) (V/L = Ubar/h,
resp. U/H), c_xy = (tau V/L) S and (d/dT + 1) S = dw/dY. Writing I(T) = int_0^T e^{T'-T} M(T') dT',
    Poiseuille  S = -3 Y (1 - e^{-T}) + sum_k (n/2) a_k sin(nY/2) I_k(T),  a_k = 48 (-1)^(k+1)/n^3,
    Couette     S = 1 - e^{-T}        - sum_m k c_m cos(k eta) I_m(T),    c_m = 2 (-1)^(m+1)/(m pi),
and I = [(alpha-1) M + M' - (alpha - 1 + (gamma-alpha)/2) e^{-T}] / (alpha - 1 - K) (from
(D+1) I = M and M'' + alpha M' + K M = 0), with alpha - 1 - K = -(1-beta) K.

Steady rectilinear shear at the local rate gdot = du/dy (Howto §6.1): c_xy = tau gdot,
c_xx = 1 + 2 (tau gdot)^2, c_yy = 1; polymer shear stress G tau gdot = eta_p gdot, N1 = 2 G (tau gdot)^2.
Steady Poiseuille: u = (g / 2 nu0)(h^2 - y^2), gdot = -g y / nu0 = -3 Ubar y / h^2 (wall: 3 Ubar/h).
Steady Couette: gdot = U/H everywhere.

  closed_forms.py --check      compares both series with finite differences and checks the
                               numbers quoted in §6.8 (E = 1, beta = 1/9); exit status 1 on failure
"""
import argparse
import sys

import numpy as np

NTERMS = 2000          # default number of modes of the series


# ------------------------------------------------------------------------------------------------
# damped modes

def _damped(alpha, disc, pqs, t):
    """exp(-alpha t/2) [p cosh(b t/2) + q sinh(b t/2)/b], b = sqrt(disc), for each (p, q) of pqs,
    in real arithmetic: cos/sin (= cosh/sinh of imaginary arguments) where disc <= 0, two real
    exponentials where b > 1e-3 (no overflow of cosh/sinh at large b t), the direct form near
    b = 0. alpha, disc, p, q: shape (K, 1) (one row per mode); t: shape (1, P)."""
    nk = alpha.shape[0]
    pqs = [(np.broadcast_to(p, (nk, 1)), np.broadcast_to(q, (nk, 1))) for p, q in pqs]
    outs = [np.empty((nk, t.shape[1])) for _ in pqs]
    d = disc[:, 0]
    under, near = d <= 0, (d > 0) & (d < 1e-6)
    over = d >= 1e-6
    if under.any():
        a, w = alpha[under], np.sqrt(-disc[under])
        e = np.exp(-a * t / 2)
        c, sn = e * np.cos(w * t / 2), e * (t / 2) * np.sinc(w * t / (2 * np.pi))  # sin(wt/2)/w
        for (p, q), out in zip(pqs, outs):
            out[under] = p[under] * c + q[under] * sn
    if near.any():
        a, b = alpha[near], np.sqrt(disc[near])
        z = b * t / 2
        e = np.exp(-a * t / 2)
        shc = np.where(z == 0, 1.0, np.sinh(z) / np.where(z == 0, 1.0, z))
        c, sn = e * np.cosh(z), e * (t / 2) * shc
        for (p, q), out in zip(pqs, outs):
            out[near] = p[near] * c + q[near] * sn
    if over.any():
        a, b = alpha[over], np.sqrt(disc[over])
        slow = np.exp(-(a**2 - b**2) / (2 * (a + b)) * t)     # exp((-a + b) t/2) without cancellation
        fast = np.exp(-(a + b) / 2 * t)
        for (p, q), out in zip(pqs, outs):
            pp, qq = p[over], q[over]
            out[over] = 0.5 * (pp + qq / b) * slow + 0.5 * (pp - qq / b) * fast
    return outs


def _modes(alpha, kk, gamma, t, need_i=True):
    """M(T), M'(T) and I(T) = int_0^T exp(T'-T) M(T') dT' of the modes (see the module doc).
    alpha, kk (= K), gamma: shape (K, 1); t: shape (1, P)."""
    disc = alpha**2 - 4 * kk
    if not need_i:
        (m,) = _damped(alpha, disc, [(1.0, gamma)], t)
        return m, None, None
    m, dm = _damped(alpha, disc, [(1.0, gamma), ((gamma - alpha) / 2, (disc - alpha * gamma) / 2)], t)
    den = alpha - 1 - kk
    i = ((alpha - 1) * m + dm - (alpha - 1 + (gamma - alpha) / 2) * np.exp(-t)) / den
    return m, dm, i


def _grid(x, t):
    x, t = np.broadcast_arrays(np.asarray(x, float), np.asarray(t, float))
    return x.ravel()[None, :], t.ravel()[None, :], x.shape


def _chunked(fn, y, t, nterms, chunk=1 << 21):
    """Evaluate fn(y, t) (shapes (1, P)) over chunks of points so that modes x points stays small."""
    p = y.shape[1]
    step = max(1, chunk // max(1, nterms))
    out = np.empty(p)
    for i in range(0, p, step):
        out[i:i + step] = fn(y[:, i:i + step], t[:, i:i + step])
    return out


# ------------------------------------------------------------------------------------------------
# plane Poiseuille flow (Howto §6.8)

def poiseuille_coeffs(E, beta, nterms=NTERMS):
    k = np.arange(1, nterms + 1)[:, None]
    n = (2 * k - 1) * np.pi
    a = 48.0 * (-1.0) ** (k + 1) / n**3
    alpha = 1 + beta * E * n**2 / 4
    gamma = 1 - (2 - beta) * E * n**2 / 4
    kk = E * n**2 / 4
    return n, a, alpha, kk, gamma


def poiseuille_u(Y, T, E, beta, nterms=NTERMS):
    """U / Ubar at Y = y/h (y from the centre line) and T = t/tau (broadcast)."""
    y, t, shape = _grid(Y, T)
    n, a, alpha, kk, gamma = poiseuille_coeffs(E, beta, nterms)

    def f(y, t):
        m, _, _ = _modes(alpha, kk, gamma, t, need_i=False)
        return 1.5 * (1 - y[0]**2) - np.sum(a * np.cos(n * y / 2) * m, axis=0)
    return _chunked(f, y, t, nterms).reshape(shape)


def poiseuille_stress(Y, T, E, beta, nterms=NTERMS):
    """S = tau_p / (eta_p Ubar/h): c_xy = (tau Ubar / h) S. Steady: S = -3Y."""
    y, t, shape = _grid(Y, T)
    n, a, alpha, kk, gamma = poiseuille_coeffs(E, beta, nterms)
    if beta >= 1:
        return np.zeros(shape)

    def f(y, t):
        _, _, i = _modes(alpha, kk, gamma, t)
        return (-3 * y[0] * (1 - np.exp(-t[0]))
                + np.sum((n / 2) * a * np.sin(n * y / 2) * i, axis=0))
    return _chunked(f, y, t, nterms).reshape(shape)


def poiseuille_steady_u(Y):
    return 1.5 * (1 - np.asarray(Y, float) ** 2)


# ------------------------------------------------------------------------------------------------
# plane Couette flow (Howto §6.9)

def couette_coeffs(E, beta, nterms=NTERMS):
    m = np.arange(1, nterms + 1)[:, None]
    k = m * np.pi
    c = 2.0 * (-1.0) ** (m + 1) / k
    alpha = 1 + beta * E * k**2
    gamma = 1 - beta * E * k**2
    kk = E * k**2
    return k, c, alpha, kk, gamma


def couette_u(eta, T, E, beta, nterms=NTERMS):
    """u / U at eta = y/H (fixed wall at 0, moving wall at 1) and T = t/tau (broadcast)."""
    y, t, shape = _grid(eta, T)
    k, c, alpha, kk, gamma = couette_coeffs(E, beta, nterms)

    def f(y, t):
        m, _, _ = _modes(alpha, kk, gamma, t, need_i=False)
        return y[0] - np.sum(c * np.sin(k * y) * m, axis=0)
    return _chunked(f, y, t, nterms).reshape(shape)


def couette_stress(eta, T, E, beta, nterms=NTERMS):
    """S = tau_p / (eta_p U/H): c_xy = (tau U / H) S. Steady: S = 1."""
    y, t, shape = _grid(eta, T)
    k, c, alpha, kk, gamma = couette_coeffs(E, beta, nterms)
    if beta >= 1:
        return np.zeros(shape)

    def f(y, t):
        _, _, i = _modes(alpha, kk, gamma, t)
        return (1 - np.exp(-t[0])) - np.sum(k * c * np.cos(k * y) * i, axis=0)
    return _chunked(f, y, t, nterms).reshape(shape)


# ------------------------------------------------------------------------------------------------
# steady conformation (Howto §6.1 at the local shear rate)

def steady_conformation(gdot, tau, G=1.0):
    """Oldroyd-B in steady rectilinear shear at the local rate gdot."""
    wi = tau * np.asarray(gdot, float)
    return {"cxy": wi, "cxx": 1 + 2 * wi**2, "cyy": np.ones_like(wi),
            "shear_stress": G * wi, "N1": 2 * G * wi**2}


# ------------------------------------------------------------------------------------------------
# dimensional wrappers (lengths from the channel's own origin, as in the LAMMPS inputs)

class Poiseuille:
    """rho, eta0, beta, tau, h (half width), g; y measured from the centre line."""

    def __init__(self, rho, eta0, beta, tau, h, g):
        self.rho, self.eta0, self.beta, self.tau, self.h, self.g = rho, eta0, beta, tau, h, g
        self.E = tau * eta0 / (rho * h**2)
        self.Ubar = g * h**2 / (3 * eta0 / rho)
        self.G = (1 - beta) * eta0 / tau

    def u(self, y, t, nterms=NTERMS):
        return self.Ubar * poiseuille_u(np.asarray(y) / self.h, np.asarray(t) / self.tau,
                                        self.E, self.beta, nterms)

    def cxy(self, y, t, nterms=NTERMS):
        return (self.tau * self.Ubar / self.h) * poiseuille_stress(
            np.asarray(y) / self.h, np.asarray(t) / self.tau, self.E, self.beta, nterms)

    def gdot_steady(self, y):
        return -3 * self.Ubar * np.asarray(y, float) / self.h**2


class Couette:
    """rho, eta0, beta, tau, H (gap), U (speed of the wall at y = H); y from the fixed wall."""

    def __init__(self, rho, eta0, beta, tau, H, U):
        self.rho, self.eta0, self.beta, self.tau, self.H, self.U = rho, eta0, beta, tau, H, U
        self.E = tau * eta0 / (rho * H**2)
        self.G = (1 - beta) * eta0 / tau
        self.Wi = tau * U / H

    def u(self, y, t, nterms=NTERMS):
        return self.U * couette_u(np.asarray(y) / self.H, np.asarray(t) / self.tau,
                                  self.E, self.beta, nterms)

    def cxy(self, y, t, nterms=NTERMS):
        return self.Wi * couette_stress(np.asarray(y) / self.H, np.asarray(t) / self.tau,
                                        self.E, self.beta, nterms)


# ------------------------------------------------------------------------------------------------
# independent finite-difference solution of the start-up PDEs

def fd_startup(flow, E, beta, times, M=200, dt=2e-3):
    """Solve the dimensionless start-up problem by finite differences: second-order staggered
    grid in space (velocity w at the nodes, polymer stress S at the mid points), BDF2 in time
    (one backward-Euler step first), fully implicit, and the normal-stress equation
    (d/dT + 1) X = 2 (dw/dY) S for X = (c_xx - 1)/Wi_ref^2 alongside.
    flow 'poiseuille': Y in [-1, 1], w = U/Ubar, dw/dT = E beta w_YY + E (1-beta) S_Y + 3E,
                       w(+-1) = 0; Wi_ref = tau Ubar/h.
    flow 'couette':    Y = eta in [0, 1], w = u/U, no body force, w(0) = 0, w(1) = 1 (T > 0);
                       Wi_ref = tau U/H.
    (d/dT + 1) S = w_Y in both. Returns the nodes, the mid points and, at each of the requested
    times, w (nodes), S and X (mid points)."""
    if flow == "poiseuille":
        y0, y1, wlo, whi, force = -1.0, 1.0, 0.0, 0.0, 3 * E
    elif flow == "couette":
        y0, y1, wlo, whi, force = 0.0, 1.0, 0.0, 1.0, 0.0
    else:
        raise ValueError(flow)
    dy = (y1 - y0) / M
    nodes = y0 + dy * np.arange(M + 1)
    mids = y0 + dy * (np.arange(M) + 0.5)
    nw, ns = M - 1, M                       # unknowns: interior nodes, all mid points
    L = np.zeros((nw + ns, nw + ns))
    f = np.zeros(nw + ns)
    ds, dp = E * beta / dy**2, E * (1 - beta) / dy
    for j in range(nw):                     # node j+1
        L[j, j] = -2 * ds
        if j > 0:
            L[j, j - 1] = ds
        if j < nw - 1:
            L[j, j + 1] = ds
        L[j, nw + j + 1] = dp               # S at (j+1)+1/2
        L[j, nw + j] = -dp                  # S at (j+1)-1/2
        f[j] = force
    f[0] += ds * wlo
    f[nw - 1] += ds * whi
    for i in range(ns):                     # mid point i+1/2, between nodes i and i+1
        r = nw + i
        L[r, r] = -1.0
        if i + 1 <= nw:
            L[r, i] += 1 / dy               # w at node i+1 (interior index i)
        if i >= 1:
            L[r, i - 1] -= 1 / dy           # w at node i (interior index i-1)
    f[nw] -= wlo / dy
    f[nw + ns - 1] += whi / dy
    times = np.atleast_1d(np.asarray(times, float))
    nstep = int(np.ceil(times.max() / dt - 1e-9))
    dt = times.max() / nstep if nstep > 0 else dt
    ident = np.eye(nw + ns)
    a_be = np.linalg.inv(ident - dt * L)
    a_bdf = np.linalg.inv(3 * ident - 2 * dt * L)

    def unpack(x, xs):
        w = np.concatenate([[wlo], x[:nw], [whi]])
        return w, x[nw:], xs

    def source(x):
        w, s, _ = unpack(x, None)
        return 2 * np.diff(w) / dy * s

    x_prev = np.zeros(nw + ns)
    xs_prev = np.zeros(ns)
    out_t = np.arange(nstep + 1) * dt
    want = {int(round(t / dt)): t for t in times}
    res = {}
    if 0 in want:
        res[0] = (np.concatenate([[0.0], np.zeros(nw), [0.0]]), np.zeros(ns), np.zeros(ns))
    x = a_be @ (x_prev + dt * f)
    xs = (xs_prev + dt * source(x)) / (1 + dt)
    for n in range(1, nstep + 1):
        if n > 1:
            x_new = a_bdf @ (4 * x - x_prev + 2 * dt * f)
            xs_new = (4 * xs - xs_prev + 2 * dt * source(x_new)) / (3 + 2 * dt)
            x_prev, xs_prev, x, xs = x, xs, x_new, xs_new
        else:
            x_prev, xs_prev = np.zeros(nw + ns), np.zeros(ns)
        if n in want:
            res[n] = unpack(x, xs)
    keys = sorted(res)
    return {"t": out_t[keys], "nodes": nodes, "mids": mids,
            "w": np.array([res[k][0] for k in keys]),
            "S": np.array([res[k][1] for k in keys]),
            "X": np.array([res[k][2] for k in keys])}


# ------------------------------------------------------------------------------------------------
# self-check

def centreline_peak(E, beta, tmax=5.0):
    """Largest U_c/Ubar and where it is (fine grid, then a parabola through the best three)."""
    t = np.linspace(0, tmax, 5001)
    u = poiseuille_u(0.0, t, E, beta)
    i = int(np.argmax(u))
    if 0 < i < len(t) - 1:
        ya, yb, yc = u[i - 1], u[i], u[i + 1]
        d = 0.5 * (ya - yc) / (ya - 2 * yb + yc)
        h = t[1] - t[0]
        return yb - 0.25 * (ya - yc) * d, t[i] + d * h
    return u[i], t[i]


def check(verbose=True):
    ok = True
    E, beta = 1.0, 1.0 / 9.0
    say = print if verbose else (lambda *a, **k: None)
    say("Poiseuille start-up (Howto §6.8), E = 1, beta = 1/9")
    peak, tpeak = centreline_peak(E, beta)
    u1 = float(poiseuille_u(0.0, 1.0, E, beta))
    u_late = float(poiseuille_u(0.0, 60.0, E, beta))
    u5 = float(poiseuille_u(0.0, 5.0, E, beta))
    say(f"  centreline peak U_c/Ubar = {peak:.4f} at T = {tpeak:.4f}   (stated: 2.551 at T = 1.22)")
    say(f"  U_c/Ubar at T = 1       = {u1:.4f}                (stated: 2.466)")
    say(f"  U_c/Ubar at T = 60      = {u_late:.6f}              (stated steady: 1.5); at T = 5: {u5:.4f}")
    for name, got, want, tol in [("peak", peak, 2.551, 5e-4), ("T_peak", tpeak, 1.22, 5e-3),
                                 ("U_c(1)", u1, 2.466, 5e-4), ("steady", u_late, 1.5, 1e-6)]:
        if abs(got - want) > tol:
            say(f"  MISMATCH {name}: {got:.5f} against the stated {want}")
            ok = False
    # series convergence: the truncation error of the default number of modes
    tt = np.array([0.01, 0.1, 1.0])
    for name, fn, yy in [("Poiseuille", poiseuille_u, np.linspace(-1, 1, 41)),
                         ("Couette", couette_u, np.linspace(0, 1, 41))]:
        d = np.max(np.abs(fn(yy[:, None], tt[None, :], E if name == "Poiseuille" else 0.25, beta)
                          - fn(yy[:, None], tt[None, :], E if name == "Poiseuille" else 0.25, beta,
                               nterms=4 * NTERMS)))
        say(f"  {name} series: {NTERMS} against {4 * NTERMS} modes, max difference {d:.1e} (T >= 0.01)")
        ok &= d < 1e-5
    say("Series against finite differences (max over the grid and over T = 0.1 ... 5 every 0.1,"
        " Couette from T = 0.1):")
    cases = [("poiseuille", 1.0, beta), ("poiseuille", 0.1, 0.5), ("couette", 0.25, beta),
             ("couette", 2.0, 0.3)]
    times = np.round(np.arange(1, 51) * 0.1, 10)
    for flow, e, b in cases:
        errs = []
        for M, dt in [(100, 4e-3), (200, 2e-3)]:
            fd = fd_startup(flow, e, b, times, M=M, dt=dt)
            t = fd["t"][:, None]
            if flow == "poiseuille":
                w = poiseuille_u(fd["nodes"][None, :], t, e, b)
                s = poiseuille_stress(fd["mids"][None, :], t, e, b)
            else:
                w = couette_u(fd["nodes"][None, :], t, e, b)
                s = couette_stress(fd["mids"][None, :], t, e, b)
            sel = fd["t"] >= (0.1 if flow == "couette" else 0.0)
            errs.append((np.max(np.abs(fd["w"] - w)[sel]), np.max(np.abs(fd["S"] - s)[sel])))
        (ew1, es1), (ew2, es2) = errs
        say(f"  {flow:10s} E = {e:<5g} beta = {b:<6.4g}  max|w_series - w_FD| = {ew1:.2e} (M = 100),"
            f" {ew2:.2e} (M = 200, ratio {ew1 / ew2:.2f});  max|S_series - S_FD| = {es1:.2e}, {es2:.2e}")
        scale = 1.0 if flow == "couette" else 1.5
        ok &= ew2 < 2e-3 * scale and es2 < 3e-3 * scale and ew1 / ew2 > 3.0
    # FD centreline peak, independent of the series
    fd = fd_startup("poiseuille", E, beta, np.round(np.arange(1, 2501) * 0.002, 10), M=200, dt=1e-3)
    ic = 100
    i = int(np.argmax(fd["w"][:, ic]))
    say(f"  finite differences (M = 200, dt = 1e-3): centreline peak {fd['w'][i, ic]:.4f} at "
        f"T = {fd['t'][i]:.3f}, U_c(T = 1) = {fd['w'][499, ic]:.4f}")
    # steady conformation: long finite-difference runs against steady_conformation
    say("Steady conformation (finite differences at T = 40, against c_xy = tau gdot,"
        " c_xx - 1 = 2 (tau gdot)^2):")
    for flow, e in [("couette", 0.25), ("poiseuille", 1.0)]:
        fd = fd_startup(flow, e, beta, [40.0], M=100, dt=1e-2)
        y = fd["mids"]
        gdot = np.ones_like(y) if flow == "couette" else -3 * y      # in units of V/L
        st = steady_conformation(gdot, 1.0)
        e_s = np.max(np.abs(fd["S"][-1] - st["cxy"]))
        e_x = np.max(np.abs(fd["X"][-1] - (st["cxx"] - 1)))
        say(f"  {flow:10s} max|c_xy/Wi - steady| = {e_s:.1e}, max|(c_xx-1)/Wi^2 - steady| = {e_x:.1e}"
            f"  (Wi = tau V/L; steady values up to {np.max(np.abs(st['cxx'] - 1)):.3g})")
        ok &= e_s < 1e-3 and e_x < 2e-2
    say("check " + ("passed" if ok else "FAILED"))
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="run the self-check")
    args = ap.parse_args()
    if args.check:
        return 0 if check() else 1
    ap.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
