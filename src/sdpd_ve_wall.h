/* -*- c++ -*- ----------------------------------------------------------
   sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS
------------------------------------------------------------------------- */

// The velocity boundary condition at solid atoms and its thermal noise (Howto_sdpd_ve §14).
//
// The friction force on a fluid atom f from a solid atom w is -A_fw (v_f - v_w + s_w), A_fw =
// (F_fw / (d_f d_w)) (a 1 + b e e^T) the pair's friction tensor (sdpd_ve_friction.h) and
// s_w = Gamma_w^-1 sum_f A_fw (v_f - v_w - L_w r_fw) the fluid's mean velocity relative to the
// body's rigid motion, averaged with the friction tensors as weights, Gamma_w = sum_f A_fw: the
// solid atom is seen moving at v_w - s_w, the mirror image of the fluid (Adami, Hu & Adams 2012),
// so that the velocity vanishes on the surface.
//
// Fluctuation-dissipation. The mirror term makes the friction matrix of the velocities
// non-symmetric; the Maxwell-Boltzmann distribution stays stationary when the noise covariance is
// kB T times its symmetric part (Lyapunov). With the friction-tensor weights that symmetric part is,
// as a quadratic form in the velocities,
//     2 sum_pairs (v_f - v_w)^T A_fw (v_f - v_w) + 2 s_w^T Gamma_w s_w
// (exact for friction central, where A_fw L_w r_fw = 0, and for bodies that only translate),
// positive semi-definite: the pair noise provides the first term, and the second is a random
// velocity y_w of covariance (2 kB T / dt) Gamma_w^-1 added to what the fluid sees of w in the
// friction alone: the fluid atom f gets A_fw y_w and w gets -A_fw y_w (the momentum exchanged
// is exact, and w receives -Gamma_w y_w in all, of covariance 2 kB T Gamma_w / dt). Weighting
// the mirror by the kernel W instead, as Adami et al. do, leaves a rigid body in a thermal fluid
// at about 2/3 of kB T.

#ifndef SDPD_VE_WALL_H
#define SDPD_VE_WALL_H

#include "sdpd_ve_friction.h"
#include "sdpd_ve_lanes_linalg.h"

#include <cmath>

namespace SDPDVE {

// A_fw = fric (a 1 + b e e^T) with fric = F_fw / (d_f d_w) and e the pair's unit vector; in 2D
// without its z row and column
inline SymmetricMatrix friction_tensor(int dimension, double fric, double a, double b,
                                       const double *e)
{
  const double ez = dimension == 3 ? e[2] : 0.0, az = dimension == 3 ? a : 0.0;
  return {fric * (a + b * e[0] * e[0]), fric * (a + b * e[1] * e[1]), fric * (az + b * ez * ez),
          fric * b * e[0] * e[1],       fric * b * e[0] * ez,         fric * b * e[1] * ez};
}

inline void symmetric_times(const SymmetricMatrix &m, const double *u, double *out)
{
  out[0] = m.xx * u[0] + m.xy * u[1] + m.xz * u[2];
  out[1] = m.xy * u[0] + m.yy * u[1] + m.yz * u[2];
  out[2] = m.xz * u[0] + m.yz * u[1] + m.zz * u[2];
}

// From Gamma_w (xx yy zz xy xz yz) and flux = sum_f A_fw (v_f - v_w - L_w r_fw): the slip
// v_w - v_seen = -s_w = -Gamma^+ flux, and, given three numbers xi of zero mean and unit variance,
// the noise velocity y = sqrt(2 kB T / dt) (Gamma^+)^(1/2) xi (covariance (2 kB T / dt) Gamma^+),
// with the symmetric square root sum_k q_k q_k^T / sqrt(lambda_k): it does not depend on the signs
// or the basis the eigensolver picks for the eigenvectors, which round-off can flip (Gamma is
// summed in a different order with newton on and off, or on other ranks), so that the noise is a
// function of the numbers xi alone. Gamma^+ is the pseudo-inverse: directions in which no fluid
// neighbour exerts friction (eigenvalues below 1e-12 of the largest, e.g. z in 2D, or a single
// central pair) get neither. Up to LANES solid atoms at once (atom l: gamma[l], flux[l], xi[l] or
// no xi at all, slip[l], noise[l]): the eigen-decompositions by the conformation step's cyclic
// Jacobi rotations in SIMD lanes (sdpd_ve_conformation.h; Eigen's solver, one atom at a time,
// cost five times as much); each atom gets the result it would get alone.
inline void wall_slip_and_noise(int count, const double *const *gamma, const double *const *flux,
                                double two_kT_over_dt, const double *const *xi,
                                double *const *slip, double *const *noise)
{
  LaneMatrices m, q;
  double fl[3][LANES], x[3][LANES];
  for (int l = 0; l < LANES; ++l) {
    // idle lanes are zero and give zero
    for (int k = 0; k < MATRIX_ELEMENTS; ++k) m.e[k][l] = 0.0;
    for (int c = 0; c < 3; ++c) fl[c][l] = x[c][l] = 0.0;
    if (l >= count) continue;
    const double *g = gamma[l];
    const double full[MATRIX_ELEMENTS] = {g[0], g[3], g[4], g[3], g[1], g[5], g[4], g[5], g[2]};
    for (int k = 0; k < MATRIX_ELEMENTS; ++k) m.e[k][l] = full[k];
    for (int c = 0; c < 3; ++c) {
      fl[c][l] = flux[l][c];
      x[c][l] = xi ? xi[l][c] : 0.0;
    }
  }
  jacobi_eigen(m, 3, q);    // m = q diag q^T: the eigenvalues on the diagonal of m
  double s[3][LANES] = {}, y[3][LANES] = {};
#pragma omp simd
  for (int l = 0; l < LANES; ++l) {
    const double l0 = m.e[diagonal_element(0)][l], l1 = m.e[diagonal_element(1)][l],
                 l2 = m.e[diagonal_element(2)][l];
    const double floor = 1e-12 * std::fmax(std::fmax(l0, l1), l2);
    for (int k = 0; k < 3; ++k) {
      const double lambda = m.e[diagonal_element(k)][l];
      const bool kept = lambda > floor;
      const double safe = kept ? lambda : 1.0;
      const double q0 = q.e[element(0, k)][l], q1 = q.e[element(1, k)][l],
                   q2 = q.e[element(2, k)][l];
      const double along = kept ? (q0 * fl[0][l] + q1 * fl[1][l] + q2 * fl[2][l]) / safe : 0.0;
      const double random =
          kept ? std::sqrt(two_kT_over_dt / safe) * (q0 * x[0][l] + q1 * x[1][l] + q2 * x[2][l])
               : 0.0;
      s[0][l] += q0 * along;
      s[1][l] += q1 * along;
      s[2][l] += q2 * along;
      y[0][l] += q0 * random;
      y[1][l] += q1 * random;
      y[2][l] += q2 * random;
    }
  }
  for (int l = 0; l < count; ++l)
    for (int c = 0; c < 3; ++c) {
      slip[l][c] = -s[c][l];
      noise[l][c] = y[c][l];
    }
}

// one solid atom (xi may be null: no noise)
inline void wall_slip_and_noise(const double *gamma, const double *flux, double two_kT_over_dt,
                                const double *xi, double *slip, double *noise)
{
  wall_slip_and_noise(1, &gamma, &flux, two_kT_over_dt, xi ? &xi : nullptr, &slip, &noise);
}

// Adami, Hu & Adams' hydrostatic term of the wall pressure (Howto_sdpd_ve §14): a fluid particle f
// at r_fw = x_f - x_w from the solid particle w, of mass density rho_f, contributes
// p_f + rho_f (g - a_w) . (x_w - x_f) to the Shepard average of the pressure at w, the hydrostatic
// pressure carried from x_f to x_w in the frame of the solid; exact for a linear pressure field
// grad p = rho (g - a_w). g is the acceleration of the fluid by body forces (pair_style ...
// gravity gx gy gz), a_w the solid particle's (wall_acceleration yes). With r_fw the sum
// sum_f W_wf rho_f r_fw and rho_f = 1 this is the term of the whole sum.
inline double hydrostatic_offset(const double *g, const double *r_fw, double rho_f)
{
  return -rho_f * (g[0] * r_fw[0] + g[1] * r_fw[1] + g[2] * r_fw[2]);
}

// The acceleration a_w of a solid particle from its velocities at two successive force
// evaluations, (v_n - v_{n-1}) / dt: exact for a wall moved by fix move with a velocity of its
// own (the velocity at the time of the positions), one step late for a rigid body (its atoms
// carry the half-step velocities of velocity Verlet). state holds v (3), a (3), the step and the
// atom ID of the last evaluation: a second evaluation in the same step (the setup of the next
// run) keeps a, and a particle without the previous step's velocity (the first step, an atom
// created since, values of another atom) gets a_w = 0 for one step.
constexpr int WALL_ACCELERATION_COLUMNS = 8;
inline void update_wall_acceleration(double *state, const double *v, double step, double tag,
                                     double dt)
{
  if (state[6] == step && state[7] == tag) return;
  const bool previous = state[6] == step - 1.0 && state[7] == tag;
  for (int c = 0; c < 3; c++) {
    state[3 + c] = previous ? (v[c] - state[c]) / dt : 0.0;
    state[c] = v[c];
  }
  state[6] = step;
  state[7] = tag;
}

}    // namespace SDPDVE

#endif
