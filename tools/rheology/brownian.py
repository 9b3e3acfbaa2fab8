#!/usr/bin/python3
"""A Brownian or pulled colloid: equipartition, MSD, diffusion, mobility, and the generalized
Stokes-Einstein relation (doc/Howto_sdpd_ve.rst sections 6.11, 6.12 and 15).

Reads the file that examples/colloid/in.brownian writes: a header (kT, the body's mass M and
principal moments I, the total mass, eta0, F) and rows of time, unwrapped centre (xu yu zu),
velocity (vx vy vz), angular velocity (wx wy wz) and angular momentum (Lx Ly Lz).

    tools/rheology/brownian.py brownian.dat                      equipartition, MSD, D
    tools/rheology/brownian.py pulled.dat --skip 2               mobility V/F (a pulled run)
    tools/rheology/brownian.py creep.dat --mobility 1.05 --eta-mobility 0.1   creep and recoil
    tools/rheology/brownian.py brownian_ob.dat --mobility 2.1 --eta-mobility 0.1 --gser moduli.txt
    tools/rheology/brownian.py brownian_ob.dat --fdt creep.dat   passive against active (section 6.11)
    tools/rheology/brownian.py --ensemble msd_seed*.txt --mobility 1.1 --eta-mobility 0.1 --gser g.txt
                                      independent realisations (their --msd-out tables): GSER from
                                      the mean MSD, errors by the jackknife over realisations
    tools/rheology/brownian.py --response plus.dat minus.dat --skip 24 --msd-out response.txt
                                      a +-F pair of pulls from one state of a passive run: the
                                      response as the MSD that fluctuation-dissipation gives it
                                      (a table for --ensemble: active GSER) and its steady mobility
    tools/rheology/brownian.py --ensemble msd_seed*.txt --response-tables response*.txt
                                      passive (the realisations' mean MSD) against active (the
                                      mean response of states that they sampled)

Equipartition (section 6.7, with the box's momentum fixed at zero): <M V_mu^2> = kT (1 - M/M_total)
per component; <L_mu w_mu> = kT per component for a body with equal principal moments (the
lattice sphere). Errors are one standard error from block averages (--blocks).

Diffusion: D from the slope of the MSD over the lag window --fit (time units), and from the time
integral of the velocity autocorrelation up to the window's end (Green-Kubo). The Einstein relation
is D = (1 - M/M_total) kT mu with mu the mobility of the same body in the same box (a pulled run,
F on the body and -F on the fluid): with the box's momentum held at zero the fluid recoils, and
by fluctuation-dissipation the MSD is (1 - M/M_total) 2 kT x_F(t)/F, x_F the displacement under
the pull (Howto section 6.11). The closed forms below carry the same factor.

With --mobility mu (measured in a Newtonian fluid of viscosity --eta-mobility) the script also
prints the closed-form MSD of a bead in Oldroyd-B (section 6.12, with the bead's mass, fluid
inertia neglected) and its ratio to the measured one, using the drag coefficients
zeta = eta / (eta_mobility mu) (the correspondence principle: the box's mobility scales with the
viscosity). --gser FILE (which needs --mobility) writes G'(w), G''(w) from the measured MSD by Mason's local power-law form
of the generalized Stokes-Einstein relation, G*(w) = kT / (pi a i w <dr^2>^(w)), with
<dr^2> = 3 <dx^2> the 3D MSD, <dr^2>^ its one-sided Fourier transform by the piecewise-linear
method of Evans et al. (2009; the fitted long-time slope continues it beyond the last lag) and
a = 1/(6 pi eta_mobility mu) the hydrodynamic radius of the box (finite-box mobility included).
Beside it: Mason's local power-law form, |G*(w)| = kT / (pi a <dr^2(1/w)> Gamma(1 + alpha)),
G' = |G*| cos(pi alpha/2), G'' = |G*| sin(pi alpha/2), alpha = dln<dr^2>/dln t at t = 1/w; the
direct transform of the closed-form MSD (so that the error of GSER itself, bead inertia
included, is seen apart from that of the simulation); and Oldroyd-B.

At finite resolution the polymer stress exerts less drag on a body than a solvent of the same
viscosity (it acts through a wider stencil; Howto section 15): --mobility0 (the steady mobility
of the body in the viscoelastic fluid, from a pull with a short tau) replaces eta0 by the
effective eta0' = eta_mobility mu / mu0 in the closed forms.

Active microrheology (a pulled run in Oldroyd-B, section 6.12): the displacement under the step
force F from t = 0 against x(t) = F mu eta_mobility [t/eta0 + (tau eta_p/eta0^2)(1 - e^(-t/lambda_r))],
lambda_r = tau eta_s/eta0 (fluid and bead inertia neglected), and after the release at
trelease the recoil x(t) - x(t - trelease) of the same form (superposition).
"""
import argparse
import math
import sys

import numpy as np


def read(path):
    header, rows = {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                words = line[1:].split()
                for k in range(len(words) - 1):
                    try:
                        header.setdefault(words[k], float(words[k + 1]))
                    except ValueError:
                        pass
                continue
            if line.strip():
                rows.append([float(w) for w in line.split()])
    return header, np.array(rows)


def run_header(path):
    """The header lines of an in.brownian output (without '#'), which a table written from it
    carries first, so that --ensemble can read the table alone."""
    with open(path) as f:
        return [line[1:].strip() for line in f if line.startswith("# brownian") or line.startswith("# kT")]


def block_mean(values, blocks):
    """Mean of a time series and its standard error from `blocks` consecutive block means."""
    n = len(values) // blocks * blocks
    means = values[:n].reshape(blocks, -1).mean(axis=1)
    return means.mean(), means.std(ddof=1) / math.sqrt(blocks)


def fluctuation_dissipation(header, data, pulled_path, lags, blocks=10):
    """Passive against active microrheology (Howto section 6.11): the per-component MSD of this
    run at rest against (1 - M/M_total) 2 kT x_F(t)/F, x_F the displacement along x in the
    pulled run `pulled_path` (in.brownian with F, started at rest). Returns rows (t, ratio,
    standard error of the MSD from `blocks` block means)."""
    pulled_header, pulled = read(pulled_path)
    force = pulled_header["F"]
    factor = 1.0 - header["M"] / header["Mtotal"]
    dt = data[1, 0] - data[0, 0]
    x_f = pulled[:, 1] - pulled[0, 1]
    out = []
    for lag in lags:
        k = int(round(lag / dt))
        if k < 1 or k >= len(data):
            continue
        d = data[k:, 1:4] - data[:-k, 1:4]
        mean, err = block_mean((d * d).mean(axis=1), blocks)
        expected = factor * 2.0 * header["kT"] * np.interp(k * dt, pulled[:, 0], x_f) / force
        out.append((k * dt, mean / expected, err / expected))
    return out


def response(plus_path, minus_path, skip):
    """A +-F pair of pulled runs from the same state (in.brownian -var state): the response
    x_F(t)/F = ((x_+(t) - x_+(0)) - (x_-(t) - x_-(0)))/(2F) along the pull (the pair cancels what
    the fluid does from that state at rest), and the steady mobility, the mean of
    (v_+ - v_-)/(2F) from t = skip. Returns the header, t, x_F/F and the mobility."""
    header, plus = read(plus_path)
    minus_header, minus = read(minus_path)
    force = header["F"]
    if not (force > 0.0 and math.isclose(minus_header["F"], -force) and len(plus) == len(minus)):
        raise SystemExit(f"brownian.py --response: {plus_path} and {minus_path} are not runs pulled by +F and -F")
    x = 0.5 * ((plus[:, 1] - plus[0, 1]) - (minus[:, 1] - minus[0, 1])) / force
    late = plus[:, 0] >= skip
    mobility = 0.5 * (plus[late, 4] - minus[late, 4]).mean() / force
    return header, plus[:, 0] - plus[0, 0], x, mobility


def equipartition(header, data, blocks):
    """<M V_mu^2> / (kT (1 - M/M_total)) and <L_mu w_mu> / kT per component, with errors."""
    kT, M, Mtot = header["kT"], header["M"], header["Mtotal"]
    trans = [block_mean(M * data[:, 4 + mu] ** 2 / (kT * (1.0 - M / Mtot)), blocks) for mu in range(3)]
    rot = [block_mean(data[:, 10 + mu] * data[:, 7 + mu] / kT, blocks) for mu in range(3)]
    return trans, rot


def msd(x, maxlag):
    """Time-origin averaged mean squared displacement of a 1D series at lags 0 ... maxlag-1."""
    n = len(x)
    out = np.empty(maxlag)
    for lag in range(maxlag):
        d = x[lag:] - x[:n - lag]
        out[lag] = np.mean(d * d)
    return out


def autocorrelation(v, maxlag):
    n = len(v)
    return np.array([np.mean(v[lag:] * v[:n - lag]) for lag in range(maxlag)])


def diffusion(data, fit):
    """D from the MSD slope over the lag window fit = (t1, t2) and from the VACF integral to t2;
    per component and their mean. Returns (lags, msd per component, D_msd, D_vacf)."""
    t = data[:, 0]
    dt = t[1] - t[0]
    maxlag = int(round(fit[1] / dt)) + 1
    lags = np.arange(maxlag) * dt
    m = np.array([msd(data[:, 1 + mu], maxlag) for mu in range(3)])
    window = (lags >= fit[0]) & (lags <= fit[1])
    d_msd = [np.polyfit(lags[window], m[mu, window], 1)[0] / 2.0 for mu in range(3)]
    c = np.array([autocorrelation(data[:, 4 + mu], maxlag) for mu in range(3)])
    d_vacf = [dt * (c[mu].sum() - 0.5 * c[mu][0] - 0.5 * c[mu][-1]) for mu in range(3)]
    return lags, m, d_msd, d_vacf


def oldroyd_b_msd(t, kT, M, zeta_s, zeta0, tau):
    """Per-component MSD of a bead of mass M in Oldroyd-B (Howto section 6.12): the inverse
    Laplace transform of 2 kT (1 + tau s) / (s^2 [M tau s^2 + (M + zeta_s tau) s + zeta0]) by its
    residues (a double pole at 0 and the two roots of the quadratic, complex when underdamped)."""
    t = np.asarray(t, dtype=float)
    q = np.array([M * tau, M + zeta_s * tau, zeta0])
    roots = np.roots(q).astype(complex)

    def g(s):
        return 2.0 * kT * (1.0 + tau * s) / np.polyval(q, s)

    g0 = g(0.0)
    dg0 = 2.0 * kT * (tau * zeta0 - (M + zeta_s * tau)) / zeta0 ** 2
    out = g0 * t + dg0
    dq = np.polyder(q)
    for s in roots:
        out = out + (2.0 * kT * (1.0 + tau * s) / (s * s * np.polyval(dq, s)) * np.exp(s * t)).real
    return np.real(out)


def newtonian_msd(t, kT, M, zeta):
    """Per-component MSD of a bead of mass M with Stokes drag zeta (Ornstein-Uhlenbeck)."""
    t = np.asarray(t, dtype=float)
    tm = M / zeta
    return 2.0 * kT / zeta * (t - tm * (1.0 - np.exp(-t / tm)))


def creep_recoil(t, f_mu_eta, eta_s, eta0, tau, trelease=1e300):
    """Displacement of a bead pulled from t = 0 and released at trelease, Oldroyd-B, inertia
    neglected: f_mu_eta [J(t) - J(t - trelease)], J(t) = t/eta0 + (tau eta_p/eta0^2)(1 - e^(-t/lambda_r))."""
    t = np.asarray(t, dtype=float)
    eta_p, lam = eta0 - eta_s, tau * eta_s / eta0

    def J(u):
        u = np.maximum(u, 0.0)
        return u / eta0 + tau * eta_p / eta0 ** 2 * (1.0 - np.exp(-u / lam))

    return f_mu_eta * (J(t) - J(t - trelease))


def fourier_of_growing(t, f, slope_inf):
    """One-sided Fourier transform f^(w) = int_0^inf f(t) e^(-iwt) dt of a function with f(0) = 0
    sampled at t[1:] (t[0] = 0) and growing with slope slope_inf beyond the last sample, by the
    piecewise-linear interpolation of Evans, Tassieri, Auhl and Waigh (PRE 80, 012501, 2009):
    -w^2 f^ = (1 - e^(-iw t1)) f1/t1 + slope_inf e^(-iw tN) + sum_k (df/dt)_k (e^(-iw t_(k-1)) - e^(-iw t_k))."""
    t, f = np.asarray(t, dtype=float), np.asarray(f, dtype=float)
    # the first interval (from f(0) = 0) is the k = 1 term of the sum
    slopes = np.diff(f) / np.diff(t)

    def at(w):
        e = np.exp(-1j * w * t)
        total = np.sum(slopes * (e[:-1] - e[1:])) + slope_inf * e[-1]
        return total / (-w * w)

    return at


def direct_gser(lags, msd3, kT, a, omegas, slope_inf):
    """G*(w) = kB T / (pi a i w <dr^2>^(w)) (the generalized Stokes-Einstein relation at s = i w, 3D
    MSD), with the Fourier transform of the MSD by fourier_of_growing: no power-law assumption."""
    transform = fourier_of_growing(lags, msd3, slope_inf)
    out = []
    for w in omegas:
        g = kT / (math.pi * a * 1j * w * transform(w))
        out.append((w, g.real, g.imag))
    return out


def mason_gser(lags, msd3, kT, a, omegas):
    """Mason's local power-law GSER: G', G'' at each omega from the 3D MSD on a lag grid."""
    good = (lags > 0) & (msd3 > 0)
    lt, lm = np.log(lags[good]), np.log(msd3[good])
    slope = np.gradient(lm, lt)
    out = []
    for w in omegas:
        x = math.log(1.0 / w)
        if x < lt[0] or x > lt[-1]:
            out.append((w, float("nan"), float("nan"), float("nan")))
            continue
        m = math.exp(np.interp(x, lt, lm))
        alpha = float(np.interp(x, lt, slope))
        gabs = kT / (math.pi * a * m * math.gamma(1.0 + alpha))
        out.append((w, gabs * math.cos(math.pi * alpha / 2), gabs * math.sin(math.pi * alpha / 2), alpha))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file", nargs="?")
    p.add_argument("--ensemble", nargs="+", default=None, metavar="TABLE",
                   help="MSD tables (--msd-out) of independent realisations: GSER from their mean, "
                        "errors from the jackknife over them")
    p.add_argument("--skip", type=float, default=0.0, help="discard rows before this time")
    p.add_argument("--blocks", type=int, default=20)
    p.add_argument("--fit", type=float, nargs=2, default=None, help="lag window of the MSD slope")
    p.add_argument("--mobility", type=float, default=None, help="mobility V/F of the body in this box")
    p.add_argument("--eta-mobility", type=float, default=None, help="viscosity at which it was measured")
    p.add_argument("--mobility0", type=float, default=None,
                   help="steady mobility in the viscoelastic fluid (a pull with a short tau, or a creep's steady velocity): sets the "
                        "polymer's effective viscosity eta_p' = eta_mobility mu / mu0 - eta_s")
    p.add_argument("--mobility-only", action="store_true",
                   help="a pulled run: print its mobility V/F alone (for scripts)")
    p.add_argument("--max-lag", type=float, default=None,
                   help="--ensemble: use the tables' lags up to this one (the long-time slope from its second half)")
    p.add_argument("--gser", default=None, help="write G', G'' by GSER to this file")
    p.add_argument("--msd-out", default=None, help="write lag, MSD per component (and closed form)")
    p.add_argument("--fdt", default=None, metavar="PULLED",
                   help="passive against active: the MSD over (1 - M/M_total) 2 kT x_F/F from this pulled run")
    p.add_argument("--fdt-lags", type=float, nargs="+", default=[0.5, 1, 1.5, 3, 6, 12])
    p.add_argument("--response", nargs=2, default=None, metavar=("PLUS", "MINUS"),
                   help="a +-F pair of pulls from one state: its steady mobility (from --skip), and "
                        "with --msd-out its response as a table for --ensemble")
    p.add_argument("--response-tables", nargs="+", default=None, metavar="TABLE",
                   help="with --ensemble: the MSD against the mean response of these --response tables")
    args = p.parse_args()
    if args.gser and args.mobility is None:
        # GSER needs the hydrodynamic radius a = 1/(6 pi eta mu) of the body in this box
        p.error("--gser needs --mobility (and --eta-mobility if it was measured at another viscosity): the body's mobility V/F in this box, "
                "from a pulled run (brownian.py PULLED.dat --mobility-only), sets the hydrodynamic "
                "radius a = 1/(6 pi eta mu) that GSER uses")
    if args.ensemble:
        return ensemble(args)
    if args.response:
        return response_out(args)
    if args.file is None:
        p.error("a run's output file, or --ensemble TABLE...")

    header, data = read(args.file)
    data = data[data[:, 0] >= args.skip]
    kT, M = header["kT"], header["M"]
    momentum_factor = 1.0 - M / header["Mtotal"]    # the fluid's recoil with the box's momentum at zero
    if not args.mobility_only:
        print(f"# {args.file}: {len(data)} rows, t = {data[0, 0]:g} ... {data[-1, 0]:g}, kT {kT:g}, "
              f"M {M:g}, M/Mtotal {M / header['Mtotal']:.4f}")
    oldroyd = header.get("eta0", header["eta"]) != header["eta"]
    if oldroyd and args.mobility is not None and args.mobility0 is not None:
        nominal = use_mobility0(header, args)
        print(f"# polymer drag / solvent drag per unit viscosity c_p/c_s = "
              f"{(header['eta0'] - header['eta']) / (nominal - header['eta']):.4f}: eta0' = {header['eta0']:.6g}")
    if header.get("F", 0.0) != 0.0:
        F = header["F"]
        if not oldroyd or args.mobility is None:
            mean, err = block_mean(data[:, 4], args.blocks)
            if args.mobility_only:
                print(f"{mean / F:.6g}")
                return
            print(f"pulled: F {F:g}  <vx> {mean:.6g} +- {err:.2g}  mobility {mean / F:.6g} +- {err / F:.2g}"
                  f"  hydrodynamic radius 1/(6 pi eta mu) {1.0 / (6 * math.pi * header['eta'] * mean / F):.5g}")
            return
        t = data[:, 0]
        x = data[:, 1] - data[0, 1]
        exact = creep_recoil(t, F * args.mobility * viscosity_of_mobility(header, args), header["eta"],
                             header["eta0"], header["tau"], header.get("trelease", 1e300))
        print("# t x x_closed_form ratio")
        for k in np.linspace(0, len(t) - 1, 25).astype(int):
            print(f"{t[k]:9.4g} {x[k]:.6g} {exact[k]:.6g} {x[k] / exact[k] if exact[k] else float('nan'):.4f}")
        scale = np.abs(exact).max()
        print(f"max |x - x_closed_form| / max x_closed_form = {np.abs(x - exact).max() / scale:.4f}")
        release = header.get("trelease", 1e300)
        if release < t[-1]:
            # the recoverable part: how far the body comes back after the release, by the end
            k = int(np.argmin(np.abs(t - release)))
            back, back_exact = x[k] - x[-1], exact[k] - exact[-1]
            print(f"recoil from t = {t[k]:.4g} to {t[-1]:.4g}: {back:.6g}, closed form {back_exact:.6g}, "
                  f"ratio {back / back_exact:.4f}")
        return
    if args.fdt:
        print(f"# MSD / ((1 - M/M_total) 2 kT x_F/F) against {args.fdt} (standard errors from 10 blocks)")
        for t, ratio, err in fluctuation_dissipation(header, data, args.fdt, args.fdt_lags):
            print(f"  t {t:8.4g}  {ratio:.4f} +- {err:.4f}")
    trans, rot = equipartition(header, data, args.blocks)
    print("<M V^2>/(kT (1-M/Mtot)): " + "  ".join(f"{m:.4f} +- {e:.4f}" for m, e in trans))
    print("<L w>/kT:                " + "  ".join(f"{m:.4f} +- {e:.4f}" for m, e in rot))
    if args.fit is None:
        return
    lags, m, d_msd, d_vacf = diffusion(data, args.fit)
    print("D from the MSD slope:    " + "  ".join(f"{d:.5g}" for d in d_msd) + f"   mean {np.mean(d_msd):.5g}")
    print("D from the VACF:         " + "  ".join(f"{d:.5g}" for d in d_vacf) + f"   mean {np.mean(d_vacf):.5g}")
    closed = None
    if args.mobility is not None:
        einstein = momentum_factor * kT * args.mobility
        print(f"Einstein (1 - M/Mtot) kT mu: {einstein:.5g}  D_msd / that = {np.mean(d_msd) / einstein:.4f}"
              f"  D_vacf / that = {np.mean(d_vacf) / einstein:.4f}")
        closed = closed_form_msd(header, lags, args)
        mean_msd = m.mean(axis=0)
        for frac in (0.05, 0.1, 0.2, 0.5, 1.0):
            k = int(frac * (len(lags) - 1))
            print(f"  lag {lags[k]:8.4g}  MSD {mean_msd[k]:.5g}  closed form {closed[k]:.5g}  ratio {mean_msd[k] / closed[k]:.4f}")
    if args.msd_out:
        cols = [lags, m[0], m[1], m[2]] + ([closed] if closed is not None else [])
        np.savetxt(args.msd_out, np.column_stack(cols), fmt="%.10g",
                   header="\n".join(run_header(args.file) + [f"rows {len(data)} span {data[-1, 0] - data[0, 0]:.8g}",
                                                   "lag msd_x msd_y msd_z" + (" closed_form" if closed is not None else "")]))
    if args.gser and args.mobility is not None:
        table = gser_table(lags, m.mean(axis=0), closed, header, args)
        write_gser(args.gser, f"GSER from {args.file}", table, None, header, args)


def response_out(args):
    """--response: prints the pair's steady mobility; with --msd-out writes its response as the
    per-component MSD that fluctuation-dissipation gives it, (1 - M/M_total) 2 kT x_F(t)/F (one
    column: the pull's direction), for --ensemble (active GSER) and --response-tables."""
    header, t, x, mobility = response(args.response[0], args.response[1], args.skip)
    print(f"{mobility:.6g}")
    if args.msd_out:
        msd1 = (1.0 - header["M"] / header["Mtotal"]) * 2.0 * header["kT"] * x
        rows = slice(None, None, -(-len(t) // 200))    # at most 200 rows: a table to keep
        t, msd1 = t[rows], msd1[rows]
        np.savetxt(args.msd_out, np.column_stack([t, msd1]), fmt="%.10g",
                   header="\n".join(run_header(args.response[0]) + [f"rows {len(t)} span {t[-1]:.8g} mobility {mobility:.8g}",
                                                   "lag msd (along the pull: (1 - M/M_total) 2 kT x_F/F)"]))


def viscosity_of_mobility(header, args):
    """The viscosity at which --mobility was measured (--eta-mobility, else the run's solvent)."""
    return args.eta_mobility if args.eta_mobility is not None else header["eta"]


def hydrodynamic_radius(header, args):
    """a = 1/(6 pi eta mu): the box's hydrodynamic radius from the measured mobility."""
    return 1.0 / (6.0 * math.pi * viscosity_of_mobility(header, args) * args.mobility)


def effective_modulus(header):
    """G = (eta0 - eta_s)/tau of Oldroyd-B, with eta0 the effective one after use_mobility0."""
    return (header["eta0"] - header["eta"]) / header.get("tau", 1.0)


def use_mobility0(header, args):
    """With --mobility0, eta0 becomes the effective eta0' = eta_mobility mu / mu0 (the polymer's
    drag per unit viscosity differs from the solvent's at finite resolution); returns the nominal
    eta0."""
    nominal = header["eta0"]
    if args.mobility is not None and args.mobility0 is not None:
        header["eta0"] = viscosity_of_mobility(header, args) * args.mobility / args.mobility0
    return nominal


def closed_form_msd(header, lags, args):
    """The per-component closed-form MSD (Oldroyd-B or Newtonian, section 6.12) with the drag
    coefficients of this box, zeta = eta / (eta_mobility mu), and the box's momentum factor."""
    scale = 1.0 / (viscosity_of_mobility(header, args) * args.mobility)    # zeta per unit viscosity
    factor = 1.0 - header["M"] / header["Mtotal"]
    if header.get("eta0", header["eta"]) != header["eta"]:
        return factor * oldroyd_b_msd(lags, header["kT"], header["M"], scale * header["eta"],
                                      scale * header["eta0"], header["tau"])
    return factor * newtonian_msd(lags, header["kT"], header["M"], scale * header["eta"])


def gser_table(lags, msd1, closed1, header, args):
    """Rows (omega, G'_direct, G''_direct, G'_mason, G''_mason, G'_direct of the closed-form MSD,
    G''_direct of it, G'_oldroyd_b, G''_oldroyd_b) at omega tau = 0.1 ... 10 from the mean
    per-component MSD msd1 and its closed form closed1 on the lag grid."""
    a = hydrodynamic_radius(header, args)
    tau = header.get("tau", 1.0)
    omegas = np.logspace(-1, 1, 9) / tau
    msd3, closed3 = 3.0 * msd1, 3.0 * closed1
    tail = lags >= 0.5 * lags[-1]
    slope = np.polyfit(lags[tail], msd3[tail], 1)[0]
    slope_closed = np.polyfit(lags[tail], closed3[tail], 1)[0]
    # GSER holds for the body's MSD with the box's momentum free: kT (1 - M/M_total) in its place
    kT = (1.0 - header["M"] / header["Mtotal"]) * header["kT"]
    direct = direct_gser(lags, msd3, kT, a, omegas, slope)
    direct_closed = direct_gser(lags, closed3, kT, a, omegas, slope_closed)
    mason = mason_gser(lags, msd3, kT, a, omegas)
    g_eff = effective_modulus(header)
    rows = []
    for (w, g1, g2), (_, m1, m2, _), (_, c1, c2) in zip(direct, mason, direct_closed):
        wt = w * tau
        rows.append((w, g1, g2, m1, m2, c1, c2, g_eff * wt * wt / (1 + wt * wt),
                     header["eta"] * w + g_eff * wt / (1 + wt * wt)))
    return np.array(rows)


def write_gser(path, source, table, errors, header, args):
    """Writes the GSER table (with one standard error after each measured column when errors is
    given) and prints the largest deviation of the direct form from Oldroyd-B for omega tau <= 1."""
    a = hydrodynamic_radius(header, args)
    tau = header.get("tau", 1.0)
    g_eff = effective_modulus(header)
    names = ["G'_direct", "G''_direct", "G'_mason", "G''_mason"]
    measured = " ".join(f"{n} {n}_err" for n in names) if errors is not None else " ".join(names)
    with open(path, "w") as f:
        f.write(f"# {source}: a {a:.6g} (hydrodynamic, from the mobility); "
                f"Oldroyd-B of eta_s {header['eta']:.6g}, G {g_eff:.6g}, tau {tau:.6g}\n")
        f.write(f"# omega {measured} G'_direct_closed_form_msd G''_direct_closed_form_msd G'_oldroyd_b "
                "G''_oldroyd_b (direct: the Fourier transform of the MSD; mason: the local power law)\n")
        for k, row in enumerate(table):
            cols = [row[0]]
            for c in range(1, 5):
                cols += [row[c]] + ([errors[k, c]] if errors is not None else [])
            cols += list(row[5:])
            f.write(" ".join(f"{v:.6g}" for v in cols) + "\n")
    inside = table[:, 0] * tau <= 1.0 + 1e-9
    dev1 = table[inside, 1] / table[inside, 7] - 1
    dev2 = table[inside, 2] / table[inside, 8] - 1
    print(f"GSER against Oldroyd-B (G = {g_eff:.4g}) for omega tau <= 1: largest deviation "
          f"{max(np.abs(dev1).max(), np.abs(dev2).max()):.3f}")
    if errors is not None:
        print("# omega tau   G'/G'_OB            G''/G''_OB          (direct form, one standard error)")
        for k in np.flatnonzero(inside):
            o1, o2 = table[k, 7], table[k, 8]
            print(f"  {table[k, 0] * tau:8.4g}   {table[k, 1] / o1:.4f} +- {errors[k, 1] / o1:.4f}"
                  f"   {table[k, 2] / o2:.4f} +- {errors[k, 2] / o2:.4f}")
    print(f"wrote {path}")


def ensemble(args):
    """Several independent realisations, each an MSD table of --msd-out: their MSDs averaged
    (weighted by the length of each run), the closed form and GSER from the mean, and one
    standard error for each from the jackknife over realisations (leave one out)."""
    headers, tables = zip(*(read(path) for path in args.ensemble))
    header = dict(headers[0])
    for path, h in zip(args.ensemble, headers):
        for key in ("kT", "M", "Mtotal", "eta", "eta0", "tau", "N", "dt"):
            if key in header and not math.isclose(h.get(key, float("nan")), header[key], rel_tol=1e-9):
                raise SystemExit(f"brownian.py --ensemble: {path} has {key} {h.get(key)}, not {header[key]}")
    nlag = min(len(t) for t in tables)
    if args.max_lag is not None:
        nlag = min(nlag, int(np.searchsorted(tables[0][:, 0], args.max_lag * (1 + 1e-9), side="right")))
    lags = tables[0][:nlag, 0]
    msds = np.array([t[:nlag, 1:4].mean(axis=1) for t in tables])
    weights = np.array([h["span"] for h in headers])
    n = len(tables)
    if n < 2:
        raise SystemExit("brownian.py --ensemble: needs at least two realisations (the errors come from their spread)")
    use_mobility0(header, args)
    print(f"# {n} realisations, {weights.sum():.6g} time units in all; the MSD, its closed form and GSER "
          f"from their mean, errors from the jackknife over realisations")
    closed = closed_form_msd(header, lags, args)

    def estimate(w):
        mean = (w[:, None] * msds).sum(axis=0) / w.sum()
        return mean, gser_table(lags, mean, closed, header, args)

    mean, table = estimate(weights)
    loo = [estimate(np.where(np.arange(n) == k, 0.0, weights)) for k in range(n)]
    jack = lambda values: np.sqrt((n - 1) / n * ((values - values.mean(axis=0)) ** 2).sum(axis=0))
    msd_err = jack(np.array([m for m, _ in loo]))
    errors = jack(np.array([t for _, t in loo]))
    for k in sorted({min(int(round(t / (lags[1] - lags[0]))), nlag - 1) for t in (1.5, 3, 6, 15, 30)}):
        print(f"  lag {lags[k]:8.4g}  MSD / closed form {mean[k] / closed[k]:.4f} +- {msd_err[k] / closed[k]:.4f}")
    if args.response_tables:
        # fluctuation-dissipation: the realisations' mean MSD against the mean response of states
        # that they sampled; the response's error from its spread over the states
        responses = [read(path)[1] for path in args.response_tables]
        grid = responses[0][:, 0]
        values = np.array([np.interp(grid, r[:, 0], r[:, 1:4].mean(axis=1)) for r in responses])
        r_mean = values.mean(axis=0)
        r_err = values.std(axis=0, ddof=1) / math.sqrt(len(values)) if len(values) > 1 else np.zeros_like(r_mean)
        print(f"# passive / active: the mean MSD over the mean response of {len(values)} states")
        for t in args.fdt_lags:
            if not lags[0] < t <= min(lags[-1], grid[-1]):
                continue
            m, e = np.interp(t, lags, mean), np.interp(t, lags, msd_err)
            r, re = np.interp(t, grid, r_mean), np.interp(t, grid, r_err)
            print(f"  t {t:8.4g}  MSD / response {m / r:.4f} +- {m / r * math.hypot(e / m, re / r):.4f}")
    if args.gser and args.mobility is not None:
        write_gser(args.gser, f"GSER from the mean MSD of {n} realisations ({weights.sum():.6g} time units)",
                   table, errors, header, args)

if __name__ == "__main__":
    sys.exit(main())
