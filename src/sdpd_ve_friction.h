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

// The noise matrix per unit sqrt(kB T_ij F_ij / (d_i d_j) / dt): M = A Wbar0 + B (tr W / D) 1,
// symmetric, as (xx, yy, zz, xy, xz, yz); the impulse on i from j is M . e_ij (zero z entries in
// 2D). xi holds pair_noise_draws(D) numbers of zero mean and unit variance: the diagonal
// (xx, yy[, zz]) then xy[, xz, yz]. The diagonal of sym(W) has variance 1 and its off-diagonal
// 1/2, hence the 1/sqrt(2).
inline void pair_noise_matrix(int dimension, double amp_a, double amp_b, const double *xi,
                              double *m)
{
  const double inv_sqrt2 = 0.70710678118654752440;
  double trace = 0.0;
  for (int k = 0; k < dimension; ++k) trace += xi[k];
  const double mean = trace * (1.0 / dimension);    // a constant when D is one (inlined)
  for (int k = 0; k < 6; ++k) m[k] = 0.0;
  // diagonal: A (W_kk - tr W / D) + B tr W / D
  for (int k = 0; k < dimension; ++k) m[k] = amp_a * (xi[k] - mean) + amp_b * mean;
  if (dimension == 2) m[3] = amp_a * inv_sqrt2 * xi[2];
  if (dimension == 3)
    for (int k = 0; k < 3; ++k) m[3 + k] = amp_a * inv_sqrt2 * xi[3 + k];
}

// Noise impulse on i from j per unit sqrt(kB T_ij F_ij / (d_i d_j) / dt): M . e with e = e_ij.
inline void pair_noise_impulse(int dimension, double amp_a, double amp_b, const double *e,
                               const double *xi, double *impulse)
{
  double m[6];
  pair_noise_matrix(dimension, amp_a, amp_b, xi, m);
  const double ez = dimension == 3 ? e[2] : 0.0;
  impulse[0] = m[0] * e[0] + m[3] * e[1] + m[4] * ez;
  impulse[1] = m[3] * e[0] + m[1] * e[1] + m[5] * ez;
  impulse[2] = m[4] * e[0] + m[5] * e[1] + m[2] * ez;
}

}    // namespace SDPDVE

#endif
