/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// Pair friction and the momentum noise that balances it (model.md sections 4 and 5), in any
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

// model.md section 4: a = (D+2) eta / D - zeta, b = (D+2) (zeta + (D-2) eta / D).
// (3D, zeta = 0: a = b = 5 eta / 3; 2D, zeta = 0: a = 2 eta, b = 0.)
inline Friction friction_coefficients(int dimension, double eta, double zeta)
{
  const double d = dimension;
  return {(d + 2.0) * eta / d - zeta, (d + 2.0) * (zeta + (d - 2.0) * eta / d)};
}

// Noise amplitudes without the pair factor: A_ij = amplitude.a * sqrt(kB T_ij F_ij / (d_i d_j)),
// likewise B. model.md section 5: A^2 = 4 kB T a F/(d_i d_j),
// B^2 = 4 kB T F/(d_i d_j) (D/2) [b - a (D-2)/D].
inline Friction noise_amplitudes(int dimension, const Friction &fr)
{
  const double d = dimension;
  const double trace_part = 0.5 * d * (fr.b - fr.a * (d - 2.0) / d);
  return {std::sqrt(4.0 * fr.a), std::sqrt(4.0 * (trace_part > 0.0 ? trace_part : 0.0))};
}

// Number of standard normals one pair uses for its momentum noise: the independent entries of the
// symmetric matrix dWbar = sym(dW): D diagonal, D(D-1)/2 off-diagonal.
inline int pair_noise_draws(int dimension)
{
  return dimension * (dimension + 1) / 2;
}

// Noise impulse on i from j per unit sqrt(dt): [A Wbar0 + B (tr W / D) 1] . e with e = e_ij.
// xi holds pair_noise_draws(D) standard normals: the diagonal (xx, yy[, zz]) then xy[, xz, yz].
// The diagonal of sym(W) has variance 1 and its off-diagonal 1/2, hence the 1/sqrt(2).
inline void pair_noise_impulse(int dimension, double amp_a, double amp_b, const double *e,
                               const double *xi, double *impulse)
{
  const double inv_sqrt2 = 0.70710678118654752440;
  double w[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double trace = 0.0;
  for (int m = 0; m < dimension; ++m) {
    w[m][m] = xi[m];
    trace += xi[m];
  }
  int k = dimension;
  for (int m = 0; m < dimension; ++m)
    for (int n = m + 1; n < dimension; ++n) w[m][n] = w[n][m] = inv_sqrt2 * xi[k++];
  const double mean = trace / dimension;
  for (int m = 0; m < dimension; ++m) w[m][m] -= mean;    // traceless part Wbar0
  for (int m = 0; m < 3; ++m) impulse[m] = 0.0;
  for (int m = 0; m < dimension; ++m) {
    double s = amp_b * mean * e[m];
    for (int n = 0; n < dimension; ++n) s += amp_a * w[m][n] * e[n];
    impulse[m] = s;
  }
}

}    // namespace SDPDVE

#endif
