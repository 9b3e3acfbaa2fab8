#!/usr/bin/env python3
"""c_xy(t) of one particle in Kolmogorov start-up with conformation noise (the paper's Fig. 11).

    plot.py fluct_eigen_Np10.dat fluct_eigen_Np100.dat ... [--plot fluctuations.png]    (the extension picks the format: png, pdf or svg)

Prints, per file, the variance of c_xy about the mean profile C cos(ky), averaged over t > 2 tau,
times Np. For the tensor model the exact value in steady laminar flow is 1 + 3 C^2 / 2 (Wishart
about the local Oldroyd-B mean); the eigen model has no closed form in flow.
"""
import re
import sys

import numpy as np


def read(path):
    header = open(path).readline()
    tau = float(re.search(r"tau ([0-9.eE+-]+)", header).group(1))
    return tau, np.loadtxt(path, comments="#")


def main(argv):
    out = argv[argv.index("--plot") + 1] if "--plot" in argv else None
    paths = [a for a in argv if not a.startswith("--") and a != out]
    curves = []
    for path in paths:
        m = re.search(r"fluct_(eigen|tensor)_Np([0-9.]+)", path)
        model, np_ = m.group(1), float(m.group(2))
        tau, d = read(path)
        late = d[:, 0] > 2 * tau
        var, amp = d[late, 3].mean(), d[late, 2].mean()
        line = f"{path}: {model} Np={np_:g}: Np Var c_xy = {np_ * var:.4f}, C = {amp:.4f}"
        if model == "tensor":
            line += f" (Wishart: {1 + 1.5 * amp**2:.4f})"
        print(line)
        curves.append((model, np_, d))
    if out:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        models = sorted({c[0] for c in curves})
        fig, axes = plt.subplots(1, len(models), figsize=(6 * len(models), 4.5), squeeze=False)
        for ax, model in zip(axes[0], models):
            for mo, np_, d in sorted((c for c in curves if c[0] == model), key=lambda c: c[1]):
                ax.plot(d[:, 0], d[:, 4], lw=0.8, label=rf"one particle, $N_p$={np_:g}")
            mean = [c for c in curves if c[0] == model][0][2]
            ax.plot(mean[:, 0], mean[:, 2], "k--", lw=1.5, label=r"mean amplitude $C(t)$")
            ax.set_xlabel("t")
            ax.set_ylabel(r"$c_{xy}$")
            ax.set_title(f"Kolmogorov start-up, conformation noise '{model}'")
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
