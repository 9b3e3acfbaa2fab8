#!/usr/bin/env python3
"""Histograms of the conformation at rest against the exact laws (Howto_sdpd_ve §5.5-5.6; Fig. 10).

    plot.py dump.eigen_Np10 dump.eigen_Np100 ... [--plot equilibrium.png]    (the extension picks the format: png, pdf or svg)

eigen:  eigenvalues against Gamma(Np/2 + 1, rate Np/2) (Eq. 94), mean 1 + 2/Np
tensor: c_xx against Gamma(Np/2, rate Np/2) (the diagonal of a Wishart(Np, 1/Np)),
        Var c_xy = 1/Np, Var c_xx = 2/Np
"""
import math
import re
import sys

import numpy as np


def read_dump(path):
    rows, reading = [], False
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: ATOMS"):
                reading = True
                continue
            if line.startswith("ITEM:"):
                reading = False
                continue
            if reading:
                rows.append([float(v) for v in line.split()])
    return np.array(rows)


def gamma_pdf(x, shape, rate):
    return np.exp(shape * math.log(rate) + (shape - 1) * np.log(x) - rate * x - math.lgamma(shape))


def main(argv):
    paths = [a for a in argv if not a.startswith("--")]
    out = argv[argv.index("--plot") + 1] if "--plot" in argv else None
    if out:
        paths.remove(out)
    results = []
    for path in paths:
        m = re.search(r"(eigen|tensor)_Np([0-9.]+)", path)
        model, np_ = m.group(1), float(m.group(2))
        d = read_dump(path)
        if model == "eigen":
            x = np.concatenate([d[:, 1], d[:, 2]])
            shape, rate = np_ / 2 + 1, np_ / 2
            print(f"{path}: eigen Np={np_:g}: mean lambda {x.mean():.4f} (exact {1 + 2 / np_:.4f}), "
                  f"var {x.var():.5f} (exact {2 * (np_ + 2) / np_**2:.5f}), "
                  f"Np var c_xy {np_ * d[:, 4].var():.4f} (0 for kappa = 0 exactly)")
            label = rf"eigen $\lambda$, $N_p$={np_:g}"
        else:
            x = d[:, 3]
            shape, rate = np_ / 2, np_ / 2
            print(f"{path}: tensor Np={np_:g}: mean c_xx {x.mean():.4f} (exact 1), "
                  f"Np var c_xx {np_ * x.var():.4f} (exact 2), "
                  f"Np var c_xy {np_ * d[:, 4].var():.4f} (exact 1)")
            label = rf"tensor $c_{{xx}}$, $N_p$={np_:g}"
        results.append((x, shape, rate, label))
    if out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for x, shape, rate, label in results:
            hist, edges = np.histogram(x, bins=60, density=True)
            centres = 0.5 * (edges[1:] + edges[:-1])
            line, = ax.plot(centres, hist, "o", ms=3, label=label + " (SDPD)")
            grid = np.linspace(max(edges[0], 1e-6), edges[-1], 400)
            ax.plot(grid, gamma_pdf(grid, shape, rate), "-", color=line.get_color(),
                    label=f"Gamma({shape:g}, {rate:g})")
        ax.set_xlabel(r"$\lambda$ or $c_{xx}$")
        ax.set_ylabel("probability density")
        ax.set_title("Conformation at rest with thermal noise")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
