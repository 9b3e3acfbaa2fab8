/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the sdpd-ve developers (SDPD-VE package: viscoelastic
   smoothed dissipative particle dynamics)
------------------------------------------------------------------------- */

// Pair friction and the momentum noise that balances it (Howto_sdpd_ve §4 and §5.1), in any
// dimension D. The friction force on i from j is -(F_ij/(d_i d_j)) [a v_ij + b e_ij (e_ij.v_ij)];
// the noise impulse is [A dWbar0 + B (tr dW / D) 1] . e_ij with a symmetric matrix of Wiener
// increments. Fluctuation-dissipation: the impulse covariance is
// 2 kB T (F_ij/(d_i d_j)) (a 1 + b e e^T) dt, which fixes A^2 and B^2 below.

#ifndef SDPD_VE_FRICTION_H
#define SDPD_VE_FRICTION_H

#include <cmath>

namespace SDPDVE {

struct Friction {
  double a = 0.0, b = 0.0;
};

// Howto_sdpd_ve §4: a = (D+2) eta / D - zeta, b = (D+2) (zeta + (D-2) eta / D).
// (3D, zeta = 0: a = b = 5 eta / 3; 2D, zeta = 0: a = 2 eta, b = 0.)
inline Friction friction_coefficients(int dimension, double eta, double zeta)
{
  const double dim = dimension;
  return {(dim + 2.0) * eta / dim - zeta, (dim + 2.0) * (zeta + (dim - 2.0) * eta / dim)};
}

// The central friction of the same shear viscosity (pair_style ... friction central,
// Howto_sdpd_ve §4, §14): a = 0, b = 2 (D+2) eta. Its mean stress is
// (b / (2 (D+2))) (G + G^T + 1 tr G) (Howto_sdpd_ve §12): shear viscosity eta and bulk viscosity
// (D+2) eta / D. Its pair forces lie along e_ij, so they conserve angular momentum, and rigid
// rotation (v_ij = Omega x r_ij, perpendicular to e_ij) is free of friction.
inline Friction central_friction_coefficients(int dimension, double eta)
{
  return {0.0, 2.0 * (dimension + 2.0) * eta};
}

// Noise amplitudes without the pair factor: A_ij = amplitude.a * sqrt(kB T_ij F_ij / (d_i d_j)),
// likewise B. Howto_sdpd_ve §5.1: A^2 = 4 kB T a F/(d_i d_j),
// B^2 = 4 kB T F/(d_i d_j) (D/2) [b - a (D-2)/D].
inline Friction noise_amplitudes(int dimension, const Friction &fr)
{
  const double dim = dimension;
  const double trace_part = 0.5 * dim * (fr.b - fr.a * (dim - 2.0) / dim);
  return {std::sqrt(4.0 * fr.a), std::sqrt(4.0 * (trace_part > 0.0 ? trace_part : 0.0))};
}

// Number of standard normals one pair uses for its momentum noise: the independent entries of the
// symmetric matrix dWbar = sym(dW): D diagonal, D(D-1)/2 off-diagonal.
constexpr int pair_noise_draws(int dimension)
{
  return dimension * (dimension + 1) / 2;
}

// The noise matrix per unit sqrt(kB T_ij F_ij / (d_i d_j) / dt): M = A Wbar0 + B (tr W / D) 1,
// symmetric; the impulse on i from j is M . e_ij (zero z entries in 2D). The pair's numbers
// (zero mean, unit variance) are the diagonal of sym(W), then its off-diagonal: x0, x1, x2
// (xx, yy, zz), x3, x4, x5 (xy, xz, yz) in 3D; x0, x1 (xx, yy), x2 (xy) in 2D. The diagonal of
// sym(W) has variance 1 and its off-diagonal 1/2, hence the 1/sqrt(2). By value and per
// dimension, so that the vectorised pair loop computes it in its lanes.
struct SymmetricMatrix {
  double xx, yy, zz, xy, xz, yz;
};

// a vector by value (a force, a velocity), for the pair functions' lanes
struct Vector3 {
  double x, y, z;
};

template <int D>
inline SymmetricMatrix noise_matrix(double amp_a, double amp_b, double x0, double x1, double x2,
                                    double x3 = 0.0, double x4 = 0.0, double x5 = 0.0)
{
  constexpr double inv_sqrt2 = 0.70710678118654752440;
  if constexpr (D == 3) {
    const double mean = (x0 + x1 + x2) * (1.0 / 3.0);    // tr W / D
    return {amp_a * (x0 - mean) + amp_b * mean,
            amp_a * (x1 - mean) + amp_b * mean,
            amp_a * (x2 - mean) + amp_b * mean,
            amp_a * inv_sqrt2 * x3,
            amp_a * inv_sqrt2 * x4,
            amp_a * inv_sqrt2 * x5};
  } else {
    const double mean = 0.5 * (x0 + x1);
    return {amp_a * (x0 - mean) + amp_b * mean,
            amp_a * (x1 - mean) + amp_b * mean,
            0.0,
            amp_a * inv_sqrt2 * x2,
            0.0,
            0.0};
  }
}

}    // namespace SDPDVE

#endif
