#!/usr/bin/python3
"""The figure of examples/microrheology: G'/G and G''/G against omega tau from oscillatory shear
(tools/rheology/saos.py output) and Green-Kubo (tools/rheology/greenkubo.py --moduli output),
over the closed forms of Oldroyd-B, G' = (wt)^2/(1+(wt)^2), G'' = beta/(1-beta) wt + wt/(1+(wt)^2)
in units of G (Howto_sdpd_ve §6.5); with --gser also passive microrheology (tools/rheology/
brownian.py --gser output, with error bars from --ensemble), in units of its own G and tau, over its own Oldroyd-B curves (its
fluid has another beta: dashed). Writes OUT.png and OUT.pdf.

    plot.py saos3d.txt greenkubo.txt --beta 0.0909 --tau-gk 0.25 --tau-saos 1 [--gser gser.txt] --out fig_moduli
"""
import argparse

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def table(path, after=None):
    """Rows of numbers of a text output, from the line after the one starting with `after`."""
    rows, on = [], after is None
    with open(path) as f:
        for line in f:
            if after is not None and line.startswith(after):
                on = True
                continue
            if not on or line.startswith("#"):
                continue
            words = line.split()
            try:
                rows.append([float(w) for w in words[:3]])
            except ValueError:
                continue
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("saos")
    ap.add_argument("greenkubo")
    ap.add_argument("--beta", type=float, required=True, help="eta_s / eta0")
    ap.add_argument("--tau-saos", type=float, default=1.0)
    ap.add_argument("--tau-gk", type=float, default=1.0)
    ap.add_argument("--modulus", type=float, default=1.0, help="G")
    ap.add_argument("--gser", default=None, help="passive microrheology: brownian.py --gser output")
    ap.add_argument("--out", default="fig_moduli")
    a = ap.parse_args()
    s = table(a.saos)
    gk = table(a.greenkubo, after="# omega G' G''")
    wt = np.logspace(-1.3, 1.3, 200)
    ratio = a.beta / (1.0 - a.beta)    # eta_s / (G tau)
    fig, ax = plt.subplots(figsize=(5.2, 4.2))
    ax.loglog(wt, wt**2 / (1 + wt**2), "C0-", lw=1, label=r"$G'/G$ Oldroyd-B")
    ax.loglog(wt, ratio * wt + wt / (1 + wt**2), "C1-", lw=1, label=r"$G''/G$ Oldroyd-B")
    ax.loglog(s[:, 0] * a.tau_saos, s[:, 1] / a.modulus, "C0o", mfc="none", label="SAOS")
    ax.loglog(s[:, 0] * a.tau_saos, s[:, 2] / a.modulus, "C1o", mfc="none")
    ax.loglog(gk[:, 0] * a.tau_gk, gk[:, 1] / a.modulus, "C0^", label="Green-Kubo")
    ax.loglog(gk[:, 0] * a.tau_gk, gk[:, 2] / a.modulus, "C1^")
    if a.gser:
        with open(a.gser) as f:
            words = f.readline().replace(",", " ").split()
            columns = f.readline()[1:].split()    # brownian.py --ensemble adds *_err columns
        eta_s, g, tau = (float(words[words.index(k) + 1]) for k in ("eta_s", "G", "tau"))
        p = np.loadtxt(a.gser)
        col = {name: k for k, name in enumerate(columns) if k < p.shape[1]}
        ratio_p = eta_s / (g * tau)
        ax.loglog(wt, wt**2 / (1 + wt**2), "C0--", lw=0.8)
        ax.loglog(wt, ratio_p * wt + wt / (1 + wt**2), "C1--", lw=0.8,
                  label=rf"Oldroyd-B, $\beta$ = {ratio_p / (1 + ratio_p):.2f} (passive)")
        for name, colour, label in (("G'_direct", "C0", "passive microrheology (GSER)"), ("G''_direct", "C1", None)):
            values = p[:, col[name]] / g
            err = p[:, col[name + "_err"]] / g if name + "_err" in col else None
            ax.errorbar(p[:, 0] * tau, values, yerr=err, fmt=colour + "s", ms=4, capsize=2, label=label)
    ax.set_xlabel(r"$\omega\tau$")
    ax.set_ylabel(r"$G'/G$, $G''/G$")
    ax.set_title(rf"Oldroyd-B, 3D, $\beta = \eta_s/\eta_0$ = {a.beta:.3g}", fontsize=10)
    ax.legend(fontsize=8)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{a.out}.{ext}")


if __name__ == "__main__":
    main()
