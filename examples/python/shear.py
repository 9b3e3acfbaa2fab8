#!/usr/bin/python3
"""Drive the sdpd/ve styles through LAMMPS' Python module: a small Lees-Edwards shear of the
polymer solution of examples/units (units micro, 2D, 10 x 10 particles, Oldroyd-B), set up from
the physical inputs with tools/sdpd_ve_units.py, then per-atom conformation and density read
back into numpy arrays.

    /usr/bin/python3 examples/python/shear.py [--Wi 1.0] [--tau-run 10]

Finding the module and the library (LAMMPS' documented way, doc/Python_install): the package
`lammps` is put on sys.path (PYTHONPATH) from the LAMMPS source tree, and the shared library is
loaded by name, `liblammps.so`, from the package folder or else through the dynamic loader,
i.e. LD_LIBRARY_PATH. This script sets LD_LIBRARY_PATH to build/ and re-executes itself when it
is missing (the loader reads LD_LIBRARY_PATH only at process start). Environment variables
LAMMPS_PYTHON (the folder holding the `lammps` package) and SDPD_VE_BUILD (the build folder) override
the defaults below.

Per-atom fields of atom_style sdpd/ve are read here two ways: through compute property/atom
(the conformation tensor cxx, cyy, cxy, which the style stores as eigenpairs) and in place through
lammps.numpy.extract_atom() under their custom-property names d_density, d_energy, d2_lambda,
d2_evec, d2_kappa.
"""

import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUILD = os.environ.get("SDPD_VE_BUILD", os.path.join(ROOT, "build"))
LAMMPS_PYTHON = os.environ.get(
    "LAMMPS_PYTHON", os.path.expanduser("~/.cache/sdpd-ve/lammps-4Feb2025/python"))

# the loader must see build/ from the start of the process
if BUILD not in os.environ.get("LD_LIBRARY_PATH", "").split(":"):
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = ":".join(p for p in (BUILD, env.get("LD_LIBRARY_PATH")) if p)
    os.execve(sys.executable, [sys.executable] + sys.argv, env)

sys.path.insert(0, LAMMPS_PYTHON)
sys.path.insert(0, os.path.join(ROOT, "tools"))

import numpy as np                                            # noqa: E402
from lammps import lammps, LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, LMP_TYPE_VECTOR  # noqa: E402
import sdpd_ve_units as su                                    # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--Wi", type=float, default=1.0, help="Weissenberg number")
    ap.add_argument("--tau-run", type=float, default=10.0, help="run length in units of tau")
    a = ap.parse_args()

    # physical inputs (SI) -> units micro, through the tool
    p = dict(eta_s=1e-3, eta_p=1e-3, tau=0.01, T=300.0, rho=1000.0, dr=None, L=100e-6, N=10,
             hfac=1.5, dim=2, cs=None, mach=0.1, Wi=a.Wi, rate=None, Np=None, thickness=None,
             relax_frac=0.1, eos="ideal", tend=a.tau_run * 0.01)
    r = su.compute(p)
    lines = su.lammps_lines(p, r, "micro")
    rate = su.convert(r["rate"], su.dims(2)["rate"], "micro")      # 1/us
    nstep = r["nstep"]

    # the start-up from c = 1 (Howto_sdpd_ve §6.2): c_xy(t) = Wi (1 - e^{-t/tau}), and the shear
    # stress eta_s + eta_p (1 - e^{-t/tau}) times the rate (the solvent's from the first step: the
    # fluid starts in the linear velocity profile)
    grow = 1.0 - math.exp(-nstep * r["dt"] / p["tau"])
    cxy_exact = r["Wi"] * grow
    eta_exact = p["eta_s"] + p["eta_p"] * grow

    lmp = lammps(cmdargs=["-screen", "none", "-log", "none"])
    print("LAMMPS", lmp.version(), "from", lmp.lib._name)
    # the tool's input without its thermo and run lines (this script sets its own)
    for line in lines:
        if not line.startswith(("run", "thermo")):
            lmp.command(line.split("#")[0])
    lmp.commands_string(f"""
        velocity    all ramp vx 0.0 {rate * su.convert(r['L'], (0, 1, 0), 'micro')} y 0.0 \
                    {su.convert(r['L'], (0, 1, 0), 'micro')} units box
        compute     p all pressure NULL virial
        compute     c all property/atom cxx cyy cxy density
        compute     d all property/atom density
        compute     cav all reduce ave c_c[1] c_c[2] c_c[3]
        thermo_style custom step time c_p[4] c_cav[3]
        thermo      {nstep // 5}
    """)
    lmp.command(f"run {nstep}")

    # Per-atom values: the compute's array, one row per owned atom (local order, not by ID).
    # The numpy arrays are views into LAMMPS memory, valid only until the next run or close:
    # copy what is kept. Read them after the run itself, not after a "run 0": fix deform sets
    # its box rate to zero in a run of 0 steps, the Lees-Edwards velocity shift of the ghosts
    # vanishes, and the solvent viscous stress drops out of the pressure (and the velocity
    # gradient) of that step.
    nlocal = lmp.extract_global("nlocal")
    c = np.array(lmp.numpy.extract_compute("c", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)[:nlocal])
    ids = np.array(lmp.numpy.extract_atom("id")[:nlocal])
    x = np.array(lmp.numpy.extract_atom("x")[:nlocal])
    cxx, cyy, cxy, dens = c[:, 0], c[:, 1], c[:, 2], c[:, 3]
    order = np.argsort(ids)
    # a per-atom compute with a single keyword is a vector instead
    d_vec = np.array(lmp.numpy.extract_compute("d", LMP_STYLE_ATOM, LMP_TYPE_VECTOR)[:nlocal])
    pxy = lmp.numpy.extract_compute("p", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)[3]
    # the fields in place: custom-property names (owned atoms first, then ghosts)
    d_field = np.array(lmp.numpy.extract_atom("d_density")[:nlocal])
    lam = np.array(lmp.numpy.extract_atom("d2_lambda")[:nlocal])
    cav = np.array(lmp.numpy.extract_compute("cav", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR))

    dr = su.convert(r["dr"], (0, 1, 0), "micro")
    t2d = dr                                                   # slab thickness, um
    eta_si = -pxy / rate / t2d * 1e-3                          # pg/us -> Pa s
    print(f"atoms {nlocal}, steps {nstep}, dt {su.convert(r['dt'], (0, 0, 1), 'micro'):.6g} us, "
          f"Wi {r['Wi']:.6g}, N_p {r['Np']:.6g}")
    print(f"per-atom c_xy: mean {cxy.mean():.6f} min {cxy.min():.6f} max {cxy.max():.6f} "
          f"(Oldroyd-B start-up: Wi (1 - e^(-t/tau)) = {cxy_exact:.6f})")
    print(f"per-atom c_xx: mean {cxx.mean():.6f} (1 + 2 Wi^2 = {1 + 2 * r['Wi'] ** 2:.6f}), "
          f"c_yy mean {cyy.mean():.6f}")
    print(f"number density d: mean {dens.mean():.6g} um^-2 (1/dr^2 = {1 / dr ** 2:.6g}), "
          f"spread {dens.std() / dens.mean():.2e}; single-keyword vector agrees: "
          f"{np.allclose(d_vec, dens)}")
    print(f"first atoms by ID: " + ", ".join(f"{int(ids[i])}: y={x[i, 1]:.3f} cxy={cxy[i]:.5f}"
                                             for i in order[:3]))
    print(f"-pxy/gamma_dot = {eta_si:.6g} Pa s (last step; eta_s + eta_p (1 - e^(-t/tau)) = "
          f"{eta_exact:.6g}),"
          f" <c_xy> (compute reduce) = {cav[2]:.6f}")
    # trace of c from the eigenvalues in place against the compute's cxx + cyy (+ czz = 1 in 2D)
    trace_ok = np.allclose(lam.sum(axis=1), cxx + cyy + 1.0, rtol=1e-12)
    print(f"extract_atom('d_density') equals the compute's density: {np.array_equal(d_field, dens)};"
          f" trace of c from extract_atom('d2_lambda') equals cxx + cyy + 1: {trace_ok}")
    lmp.close()
    ok = (abs(cxy.mean() / cxy_exact - 1) < 0.02 and abs(eta_si / eta_exact - 1) < 0.02
          and np.array_equal(d_field, dens) and trace_ok)
    print("shear.py:", "ok" if ok else "MISMATCH")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
