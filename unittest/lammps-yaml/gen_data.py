#!/usr/bin/env python3
"""Write the data files of the LAMMPS force-style tests of sdpd/ve (README.md in this folder).

Small periodic lattices of atom style sdpd/ve, every atom displaced, moving and (fluid atoms)
stretched: positions off the lattice by up to 0.15 spacings (no force vanishes by symmetry),
velocities up to 0.1 per component, conformation tensors with eigenvalues in [0.7, 1.6] along a
random orthonormal basis (in 2D: in the xy plane, lambda3 = 1). Solid atoms (type 2) sit on the
lattice, move with one wall velocity and carry c = 1. Deterministic (fixed seeds): running it
again writes the same files, digit for digit.

    python3 gen_data.py    # writes data.sdpd_ve_3d, data.sdpd_ve_3d_64, data.sdpd_ve_2d,
                           # data.sdpd_ve_solid here
"""
import math
import os
import random


def normalized(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def basis(rng, dim):
    """Two orthonormal vectors u1, u2 (Gram-Schmidt of random directions)."""
    if dim == 2:
        t = rng.uniform(0.0, math.pi)
        return [math.cos(t), math.sin(t), 0.0], [-math.sin(t), math.cos(t), 0.0]
    u1 = normalized([rng.gauss(0.0, 1.0) for _ in range(3)])
    w = [rng.gauss(0.0, 1.0) for _ in range(3)]
    p = sum(a * b for a, b in zip(u1, w))
    u2 = normalized([b - p * a for a, b in zip(u1, w)])
    return u1, u2


def write(name, dim, n, seed, solid_rows=0, wall_velocity=(0.0, 0.0, 0.0)):
    rng = random.Random(seed)
    atoms, vels = [], []
    sites = [(i, j, k) for k in range(n if dim == 3 else 1) for j in range(n) for i in range(n)]
    for tag, (i, j, k) in enumerate(sites, start=1):
        solid = j < solid_rows
        if solid:
            x = [i + 0.5, j + 0.5, (k + 0.5) if dim == 3 else 0.0]
            v = list(wall_velocity)
            lam = [1.0, 1.0, 1.0]
            u1, u2 = [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]
        else:
            x = [i + 0.5 + rng.uniform(-0.15, 0.15), j + 0.5 + rng.uniform(-0.15, 0.15),
                 (k + 0.5 + rng.uniform(-0.15, 0.15)) if dim == 3 else 0.0]
            v = [rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1),
                 rng.uniform(-0.1, 0.1) if dim == 3 else 0.0]
            lam = [rng.uniform(0.7, 1.6), rng.uniform(0.7, 1.6),
                   rng.uniform(0.7, 1.6) if dim == 3 else 1.0]
            u1, u2 = basis(rng, dim)
        energy = 1.0
        atoms.append(f"{tag} {2 if solid else 1} {energy!r} {lam[0]!r} {lam[1]!r} {lam[2]!r} "
                     f"{x[0]!r} {x[1]!r} {x[2]!r}")
        vels.append(f"{tag} {v[0]!r} {v[1]!r} {v[2]!r} "
                    + " ".join(repr(c) for c in u1 + u2))
    ntypes = 2 if solid_rows else 1
    zbox = f"0 {n} zlo zhi" if dim == 3 else "-0.5 0.5 zlo zhi"
    masses = "\n".join(f"{t} 1.0" for t in range(1, ntypes + 1))
    text = (f"LAMMPS data file for the sdpd/ve force-style tests (gen_data.py, seed {seed})\n\n"
            f"{len(sites)} atoms\n{ntypes} atom types\n\n"
            f"0 {n} xlo xhi\n0 {n} ylo yhi\n{zbox}\n\n"
            f"Masses\n\n{masses}\n\n"
            f"Atoms # sdpd/ve\n\n" + "\n".join(atoms) + "\n\n"
            f"Velocities\n\n" + "\n".join(vels) + "\n")
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), name), "w") as f:
        f.write(text)


write("data.sdpd_ve_3d", 3, 3, 2901)        # 27 atoms
write("data.sdpd_ve_3d_64", 3, 4, 2902)     # 64 atoms (room for the noise: box > 2 cutoffs)
write("data.sdpd_ve_2d", 2, 6, 2903)        # 36 atoms
write("data.sdpd_ve_solid", 2, 6, 2904, solid_rows=2, wall_velocity=(0.05, 0.0, 0.0))
